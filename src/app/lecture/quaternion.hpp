#pragma once
// The quaternion slides: "Quaternion Composition" (order matters: q₂q₁ beside q₁q₂),
// "Quaternion Negation" (q and −q: the same rotation, reached the short and the long way),
// "Quaternion Inverse" (q⁻¹ = (w, −v)) in one 2 × 2 layout; "Rotating Vectors with Quaternions"
// (v' = q v q⁻¹, then v'' = p v' p⁻¹ = (p q) v (p q)⁻¹) and "Quaternion to Rotational Matrix" (R's
// entries as the slide's terms with the live numbers, R v beside q v q⁻¹) in layouts of their own
// (quaternion_vectors.cpp).
#include <string>
#include <vector>

#include "app/lecture/view.hpp"
#include "orient/types.hpp"
#include "render/frame.hpp"

namespace app::lecture {

// The composition-order figures the panel shows, computed once for the panel, the tiles and the
// tests: the products both ways, and the same two compositions through the matrix path
// (R₂R₁ and R₁R₂ built from the axis-angle matrices, converted back to quaternions).
struct CompositionFigures {
  orient::Quat<double> q1, q2, q2q1, q1q2;
  orient::Quat<double> q2q1_matrix, q1q2_matrix;  // quat_from_matrix(R₂R₁), quat_from_matrix(R₁R₂), sign as q2q1 / q1q2
  double difference_deg = 0;                      // the angle between the two results
  std::vector<std::string> lines;                 // the panel's text lines, in order
};
std::string quat_line(const char* name, const orient::Quat<double>& q);  // "q₁ = (+0.707, +0.707, +0.000, +0.000)"

// One entry of R as the slide "Quaternion to Rotational Matrix" writes it (row, col 0–2): its name
// ("R₂₁"), the formula ("2xy + 2wz"), the formula with q's numbers ("2·0.28·0.54 + 2·0.77·(−0.20)")
// and its value, computed from that formula (tests compare it with orient::matrix_from_quat).
struct EntryTerm {
  std::string symbol, formula, substituted;
  double value = 0;
};
EntryTerm r_entry_term(const orient::Quat<double>& q, int row, int col);

class QuaternionView : public View {
 public:
  const char* id() const override { return "quaternion"; }
  const char* title() const override { return "Quaternion algebra"; }
  void update(AppState& st) override;
  void panel(AppState& st) override;
  std::vector<KeyBinding> bindings() override;
  std::vector<Tile> tiles(const AppState& st, int width, int height) const override;
  void state(nlohmann::json& out) const override;

  // The two rotations (axis 0/1/2 = x/y/z, angle in degrees) and the vector to rotate.
  int axis1 = 0, axis2 = 2;
  double deg1 = 90, deg2 = 90;
  glm::dvec3 v{1.0, 0.0, 0.0};
  double s = 0.0;  // animation: 0 → 1 the first rotation, 1 → 2 the second, then a rest
  bool playing = true;
  // What the tiles show: the algebra (the two orders, q / −q, v'), the two-step rotation of a vector
  // (q then p, beside p q at once), or q → R (R's entries as the slide's terms, one column at a time).
  enum class Layout { algebra, two_step, to_matrix };
  Layout layout = Layout::algebra;
  int term_column = 0;  // to_matrix: the column of R whose terms are written out (C: the next)

  orient::Quat<double> q1() const;
  orient::Quat<double> q2() const;
  CompositionFigures composition() const;
  // The body after s of the sequence "first a, then b".
  static orient::Quat<double> partial(const orient::Quat<double>& a, const orient::Quat<double>& b, double s);

 private:
  std::vector<Tile> algebra_tiles(const AppState& st, int width, int height) const;
  std::vector<Tile> two_step_tiles(const AppState& st, int width, int height) const;  // quaternion_vectors.cpp
  std::vector<Tile> matrix_tiles(const AppState& st, int width, int height) const;    // quaternion_vectors.cpp
};

// The parts quaternion.cpp and quaternion_vectors.cpp share.
namespace quaternion_parts {
inline constexpr glm::vec4 kFirst{0.85f, 0.33f, 0.10f, 1.0f}, kSecond{0.10f, 0.35f, 0.85f, 1.0f},
    kNeg{0.55f, 0.20f, 0.70f, 1.0f}, kVec{0.15f, 0.55f, 0.20f, 1.0f};
// The camera to watch a rotation turn a vector from: near q's axis, tilted a quarter of the way to
// `usual` (the other tiles'), on the usual eye's side — the arc a vector sweeps is then seen open, not edge-on (from
// the usual camera v and v' can lie on one line on screen). Depends on q only: editing v keeps it.
render::Camera facing_axis(const render::Camera& usual, const orient::Quat<double>& q);
// The arc of rotations from the identity to q along slerp (shortest or not), applied to `p`.
std::vector<glm::dvec3> arc(const orient::Quat<double>& q, bool shortest, const glm::dvec3& p);
}  // namespace quaternion_parts

}  // namespace app::lecture

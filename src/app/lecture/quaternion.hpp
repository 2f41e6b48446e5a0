#pragma once
// The quaternion slides: "Quaternion Composition" (order matters: q₂q₁ beside q₁q₂),
// "Quaternion Negation" (q and −q: the same rotation, reached the short and the long way),
// "Quaternion Inverse" (q⁻¹ = (w, −v)), "Rotating Vectors with Quaternions" (v' = q v q⁻¹ step by
// step) and "Quaternion to Rotational Matrix" (the formula with live numbers).
#include <optional>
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

class QuaternionView : public View {
 public:
  const char* id() const override { return "quaternion"; }
  const char* title() const override { return "Quaternion algebra"; }
  void update(AppState& st) override;
  bool set_up(AppState& st, const ViewSetup& s) override;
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

  orient::Quat<double> q1() const;
  orient::Quat<double> q2() const;
  CompositionFigures composition() const;
  // The body after s of the sequence "first a, then b".
  static orient::Quat<double> partial(const orient::Quat<double>& a, const orient::Quat<double>& b, double s);

 private:
  struct VectorView {  // the v' tile's camera direction, and what it was chosen for (tiles())
    orient::Quat<double> q;
    render::Camera usual, camera;
  };
  mutable std::optional<VectorView> vector_view_;  // (a cache: tiles() is const)
};

}  // namespace app::lecture

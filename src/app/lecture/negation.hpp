#pragma once
// Slide "Quaternion Negation": one orientation shown twice. q = (cos θ/2, sin θ/2 r) turns θ about r;
// −q = (−cos θ/2, −sin θ/2 r) = (cos(2π − θ)/2, sin(2π − θ)/2 (−r)) turns 2π − θ about −r — the
// other way round, the long way, to the same airplane. Each tile animates its turn from the start's
// ghost along the nose's path, the axis drawn through the body; both end at the same pose.
#include <vector>

#include "app/lecture/view.hpp"
#include "orient/types.hpp"

namespace app::lecture {

// A quaternion read as the lecture writes it, q = (cos θ/2, sin θ/2 r): θ in [0, 2π], r a unit axis
// (any axis for θ = 0 or 2π: x).
struct AngleAbout {
  double theta = 0;
  glm::dvec3 r{1, 0, 0};
};
AngleAbout angle_about(const orient::Quat<double>& q);

class NegationView : public View {
 public:
  const char* id() const override { return "negation"; }
  const char* title() const override { return "Quaternion negation"; }
  void update(AppState& st) override;
  void panel(AppState& st) override;
  std::vector<KeyBinding> bindings() override;
  std::vector<std::string> mouse_hints() const override;
  std::vector<Tile> tiles(const AppState& st, int width, int height) const override;
  void state(nlohmann::json& out) const override;

  double s = 0.0;  // animation: 0 → 1 both turns from the start, then a rest at the end
  bool playing = true;
  static constexpr double kTurnSeconds = 2.5, kRestSeconds = 1.5;

  // The body after s of the turn by `a` (from the identity, about a.r).
  static orient::Quat<double> turned(const AngleAbout& a, double s);

 private:
  orient::Quat<double> q_{1, 0, 0, 0};  // the orientation, as of the last update (state())
};

}  // namespace app::lecture

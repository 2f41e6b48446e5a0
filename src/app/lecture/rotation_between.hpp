#pragma once
// "The rotation taking v to w" (issue 5 §4; slide "Axis-Angle Representation"):
//   r = v × w,  θ = arccos(v · w)
// v is fixed (editable), w follows the app's orientation (drag in the 3D view: w = R v₀, so the
// drag moves w over the sphere), r and θ are drawn, and the airplane is turned by (r, θ).
#include "app/lecture/view.hpp"

namespace app::lecture {

class RotationBetweenView : public View {
 public:
  const char* id() const override { return "v-to-w"; }
  const char* title() const override { return "Rotation taking v to w"; }
  void enter(AppState& st) override;
  void panel(AppState& st) override;
  std::vector<Tile> tiles(const AppState& st, int width, int height) const override;
  void state(nlohmann::json& out) const override;

  glm::dvec3 v{1.0, 0.0, 0.0};
  glm::dvec3 w_of(const AppState& st) const;  // R v, R the app's orientation

 private:
  glm::dvec3 last_w_{0.0, 1.0, 0.0};
};

}  // namespace app::lecture

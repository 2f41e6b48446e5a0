#pragma once
// The Euler-angles slide built step by step: R = R_Z·R_Y·R_X as the lecture's "3 sequential
// rotations", one after another, animated — intrinsic (about the body's moving axes z, y′, x″) beside
// extrinsic (about the fixed world axes in the reverse order: X, then Y, then Z), arriving at the
// same orientation; and "no standard order": the same three angles as ZYX beside XYZ, ending apart.
#include <array>

#include "app/lecture/view.hpp"
#include "orient/types.hpp"

namespace app::lecture {

class EulerStepsView : public View {
 public:
  const char* id() const override { return "euler-steps"; }
  const char* title() const override { return "Euler angles step by step"; }
  void update(AppState& st) override;
  bool set_up(AppState& st, const ViewSetup& s) override;
  void panel(AppState& st) override;
  std::vector<KeyBinding> bindings() override;
  std::vector<Tile> tiles(const AppState& st, int width, int height) const override;
  void state(nlohmann::json& out) const override;

  // The three angles in degrees, about z, y and x (yaw, pitch, roll: R = R_Z(a)·R_Y(b)·R_X(c)).
  std::array<double, 3> deg{60.0, -35.0, 50.0};
  double s = 0.0;  // animation: 0 → 1 the first rotation, 1 → 2 the second, 2 → 3 the third, then a rest
  bool playing = true;

  // The body after s of the sequence, intrinsic (R_Z, then R_Y about the new y, then R_X about the
  // new x) and extrinsic (R_X about world X, then R_Y about world Y, then R_Z about world Z).
  orient::Quat<double> intrinsic(double at) const;
  orient::Quat<double> extrinsic(double at) const;
  // The same three angles composed as ZYX (R_Z R_Y R_X) and as XYZ (R_X R_Y R_Z).
  orient::Quat<double> zyx() const;
  orient::Quat<double> xyz() const;
};

}  // namespace app::lecture

#pragma once
// The demo's animation: lag, fling, the gimbal-lock demonstration, the plot histories; and the gimbal
// analysis of the current Euler angles.
#include "app/app_state.hpp"

namespace app {

void update_animation(AppState& st);
void start_gimbal_demo(AppState& st);
void stop_gimbal_demo(AppState& st);

// Gimbal analysis of the current Euler angles (degrees to the singularity, condition number).
struct GimbalStatus {
  bool euler = false;          // Euler angles are the storage
  double distance_deg = 90.0;  // middle angle to its singular value
  double condition = 1.0;      // of the Euler-rate matrix E (∞ at lock)
  bool locked = false;         // within kGimbalLockDisplayDeg
  bool near = false;           // within kGimbalNearDeg
};
GimbalStatus gimbal_status(const AppState& st);

}  // namespace app

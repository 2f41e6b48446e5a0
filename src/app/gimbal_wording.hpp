#pragma once
// What the panel says about the middle angle's distance to its singular value. "gimbal lock: one
// degree of freedom lost" only at the lock itself (closer than kAtLockDeg, which prints as 0.0°);
// within `lock_deg` (where the rings are highlighted) "near gimbal lock (0.6° from it)"; within
// `near_deg` "approaching"; beyond, the plain distance.
#include <string>

#include <imgui.h>

namespace app::ui {

inline constexpr double kAtLockDeg = 0.05;
struct GimbalWording {
  std::string line, detail;  // detail: a sentence under the line (empty far from the lock)
  ImVec4 color;
  bool at_lock = false;
};
GimbalWording gimbal_wording(double distance_deg, double lock_deg, double near_deg, const char* lock_message);

}  // namespace app::ui

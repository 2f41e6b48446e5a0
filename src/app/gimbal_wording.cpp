#include "app/gimbal_wording.hpp"

#include "app/number_text.hpp"
#include "app/ui_colors.hpp"

namespace app::ui {

GimbalWording gimbal_wording(double distance_deg, double lock_deg, double near_deg, const char* lock_message) {
  GimbalWording w;
  if (distance_deg < kAtLockDeg) {
    w.line = lock_message;
    w.detail = "The outer and inner rings are coplanar: a₁ and a₃ now turn the airplane about the same axis.";
    w.color = kAlarm;
    w.at_lock = true;
  } else if (distance_deg <= lock_deg) {
    w.line = str("near gimbal lock (%.1f° from it)", distance_deg);
    w.detail = "The outer and inner rings are almost coplanar (highlighted): a₁ and a₃ turn the airplane about "
               "nearly the same axis, and the Euler rates race.";
    w.color = kAlarm;
  } else if (distance_deg <= near_deg) {
    w.line = str("approaching gimbal lock: a₂ is %.1f° from it", distance_deg);
    w.color = kWarn;
  } else {
    w.line = str("a₂ is %.1f° from gimbal lock", distance_deg);
    w.color = ImGui::GetCurrentContext() ? ImGui::GetStyleColorVec4(ImGuiCol_Text) : ImVec4(0, 0, 0, 1);
  }
  return w;
}

}  // namespace app::ui

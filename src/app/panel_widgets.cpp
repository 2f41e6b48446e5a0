#include "app/panel_widgets.hpp"

namespace app::ui {

void heading(const char* text) {
  ImGui::Spacing();
  ImGui::TextColored(kAccent, "%s", text);
  ImGui::Separator();
}

void explain(const char* text) {
  ImGui::PushStyleColor(ImGuiCol_Text, kMuted);
  ImGui::TextWrapped("%s", text);
  ImGui::PopStyleColor();
}

void formula(ImFont* mono, const char* text) {
  if (mono) ImGui::PushFont(mono);
  ImGui::PushStyleColor(ImGuiCol_Text, kAccent);
  ImGui::TextWrapped("%s", text);
  ImGui::PopStyleColor();
  if (mono) ImGui::PopFont();
}

bool slider_deg(const char* label, double& radians, double min_deg, double max_deg) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  double deg = radians / kDeg;
  if (!ImGui::SliderScalar(label, ImGuiDataType_Double, &deg, &min_deg, &max_deg, "%.1f°")) return false;
  radians = deg * kDeg;
  return true;
}

bool drag_double(const char* label, double& v, float speed, double min, double max, const char* fmt) {
  return ImGui::DragScalar(label, ImGuiDataType_Double, &v, speed, &min, &max, fmt);
}

}  // namespace app::ui

#include "app/ui_sliders.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include <imgui_internal.h>  // ImParseFormatPrecision: the precision a widget's format shows

#include "app/number_text.hpp"

namespace app::ui {

double shown(double v, const char* widget_format) { return shown(v, ImParseFormatPrecision(widget_format, 3)); }

bool slider_deg(const char* label, double& radians, double min_deg, double max_deg) {
  // The value beside the slider (slider_value: inside, the coloured grab hid a digit), then the label.
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const float width = ImGui::CalcItemWidth();  // (SetNextItemWidth's, as for any widget)
  double deg = radians / kDeg;
  char id[80];
  std::snprintf(id, sizeof id, "##%s", label);
  const bool changed = slider_value(id, deg, min_deg, max_deg, "%+7.1f°", width);
  const char* hidden = std::strstr(label, "##");  // (ImGui's: what follows ## is not shown)
  if (const char* end = hidden ? hidden : label + std::strlen(label); end != label) {
    ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
    ImGui::TextUnformatted(label, end);
  }
  if (changed) radians = deg * kDeg;
  return changed;
}

bool slider_value(const char* id, double& v, double min, double max, const char* fmt, float width,
                  ImGuiSliderFlags flags) {
  char text[64], widest[64];
  std::snprintf(widest, sizeof widest, fmt, min);
  float tw = ImGui::CalcTextSize(widest).x;
  std::snprintf(widest, sizeof widest, fmt, max);
  tw = std::max(tw, ImGui::CalcTextSize(widest).x);
  const float gap = ImGui::GetStyle().ItemInnerSpacing.x;
  ImGui::SetNextItemWidth(std::max(width - tw - gap, ImGui::GetFrameHeight() * 2.0f));
  double copy = v;
  const bool changed = ImGui::SliderScalar(id, ImGuiDataType_Double, &copy, &min, &max, "", flags);
  if (changed) v = copy;
  ImGui::SameLine(0.0f, gap);
  std::snprintf(text, sizeof text, fmt, shown(v, fmt));
  ImGui::TextUnformatted(text);
  return changed;
}

bool drag_double(const char* label, double& v, float speed, double min, double max, const char* fmt) {
  double copy = shown(v, fmt);  // the stored value itself is only written by an edit
  if (!ImGui::DragScalar(label, ImGuiDataType_Double, &copy, speed, &min, &max, fmt)) return false;
  v = copy;
  return true;
}

bool drag_float3(const char* label, float v[3], float speed, float min, float max, const char* fmt) {
  float copy[3];
  for (int i = 0; i < 3; ++i) copy[i] = static_cast<float>(shown(v[i], fmt));
  if (!ImGui::DragFloat3(label, copy, speed, min, max, fmt)) return false;
  for (int i = 0; i < 3; ++i) v[i] = copy[i];
  return true;
}

}  // namespace app::ui

#pragma once
// The panels' sliders and drags: degrees for angles stored in radians, the value beside its slider,
// and values that never show a negative zero.
#include <imgui.h>

namespace app::ui {

// A slider in degrees for an angle stored in radians; returns true when edited.
bool slider_deg(const char* label, double& radians, double min_deg, double max_deg);
// A slider whose value is written beside it, not inside it: inside, the grab sits on the text and
// hides a digit wherever the value puts it (the steps/s, t and h sliders on a projector). `width`
// covers both; the slider keeps one width while the value changes (it is sized for the widest text,
// that of min or max). `fmt` formats the value as a double.
bool slider_value(const char* id, double& v, double min, double max, const char* fmt, float width,
                  ImGuiSliderFlags flags = 0);
bool drag_double(const char* label, double& v, float speed, double min, double max, const char* fmt);
bool drag_float3(const char* label, float v[3], float speed, float min, float max, const char* fmt);  // ImGui::DragFloat3

// For ImGui's own widgets, which format their value themselves: shown(v, decimals) (number_text.hpp) at
// the precision of `widget_format` (one floating-point conversion, read by ImGui's own format parser).
// Show a copy and write it back only when the widget reports an edit.
double shown(double v, const char* widget_format);

}  // namespace app::ui

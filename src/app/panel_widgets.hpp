#pragma once
// Small ImGui helpers shared by the panels: headings, explainer text, formulas, degree sliders.
#include <imgui.h>

namespace app::ui {

inline const ImVec4 kAccent{0.10f, 0.32f, 0.75f, 1.0f};
inline const ImVec4 kWarn{0.85f, 0.45f, 0.00f, 1.0f};
inline const ImVec4 kAlarm{0.80f, 0.08f, 0.08f, 1.0f};
inline const ImVec4 kMuted{0.35f, 0.35f, 0.40f, 1.0f};
inline const ImVec4 kAxis[3] = {{0.80f, 0.15f, 0.15f, 1.0f}, {0.10f, 0.55f, 0.15f, 1.0f}, {0.15f, 0.30f, 0.85f, 1.0f}};

void heading(const char* text);              // accent-coloured title with a rule under it
void explain(const char* text);              // short wrapped explainer text, muted
void formula(ImFont* mono, const char* text);  // a formula line in the accent colour
// A slider in degrees for an angle stored in radians; returns true when edited.
bool slider_deg(const char* label, double& radians, double min_deg, double max_deg);
bool drag_double(const char* label, double& v, float speed, double min, double max, const char* fmt);

}  // namespace app::ui

#pragma once
// The panel's and the views' colours: accent (titles, formulas), warning, alarm, muted text, and the
// body axes x, y, z in red, green and blue as the 3D view draws them.
#include <imgui.h>

namespace app::ui {

inline const ImVec4 kAccent{0.10f, 0.32f, 0.75f, 1.0f};
inline const ImVec4 kWarn{0.85f, 0.45f, 0.00f, 1.0f};
inline const ImVec4 kAlarm{0.80f, 0.08f, 0.08f, 1.0f};
inline const ImVec4 kMuted{0.35f, 0.35f, 0.40f, 1.0f};
inline const ImVec4 kAxis[3] = {{0.80f, 0.15f, 0.15f, 1.0f}, {0.10f, 0.55f, 0.15f, 1.0f}, {0.15f, 0.30f, 0.85f, 1.0f}};

}  // namespace app::ui

#pragma once
// The side panel's sections (each an ImGui fragment drawn inside the panel window).
#include "app/app_state.hpp"

namespace app {

void rep_selector(AppState& st);        // 1–4: which representation stores the orientation
void rep_editor(AppState& st);          // the selected one: explainer, formula, editable numbers
void all_four(AppState& st);            // all four representations live (the storage criterion)
void sequence_selector(AppState& st);   // the 12 sequences × intrinsic/extrinsic
void gimbal_section(AppState& st);      // gimbal lock status, condition-number plot, the demo
void arcball_section(AppState& st);     // Shoemake's choices, constraints, lag, fling
void screenshot_section(AppState& st);  // buttons, folder
// The Explore view's sections (lecture/explore.cpp): the selector, editor, gimbal, all four, arcball.
void representation_panel(AppState& st);

}  // namespace app

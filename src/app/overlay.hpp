#pragma once
// The 3D view's overlays drawn through ImGui's background list.
#include "app/app_state.hpp"

namespace app {

void draw_view_overlay(AppState& st);  // arcball rim and drag arc, hints, toast, demo caption

}  // namespace app

#pragma once
// The demo's per-frame functions, each taking the one AppState (app_state.hpp), one header per file:
//   handle_input → update_animation → sync_scene → (draw the 3D view) → draw_ui → present.
// This header only gathers them, for the code that uses most of them.
#include "app/animate.hpp"
#include "app/input.hpp"
#include "app/layout.hpp"
#include "app/overlay.hpp"
#include "app/panel.hpp"
#include "app/screenshot.hpp"
#include "app/state_dump.hpp"

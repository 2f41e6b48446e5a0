#pragma once
// The camera, the window's layout and the frame the renderer draws.
#include <glm/mat3x3.hpp>

#include "app/app_state.hpp"
#include "render/frame.hpp"

namespace app {

void update_layout(AppState& st, int fb_width, int fb_height, int win_width, int win_height);
void sync_scene(AppState& st);  // the live representation → the model's scene (body, size, overlays)
render::FrameDesc make_frame(const AppState& st);  // the 3D view's frame (view_width × fb_height)

}  // namespace app

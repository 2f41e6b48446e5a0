#pragma once
// The 3D view in the frame: the current view's tiles drawn into the renderer's one multisampled
// canvas, and the canvas and lecture mode's caption band put into the frame's framebuffer
// (frame.cpp calls these; a view only says what its tiles are, lecture/view.hpp).
#include <vector>

#include "app/app_state.hpp"
#include "render/screen_bounds.hpp"

namespace render {
class Renderer;
}

namespace app {

// The tiles into the canvas, only when one of them changed (frame_cache.hpp: a still airplane
// costs no CPU); whoever renders something else with the renderer must clear st.last_tiles.
// Afterwards the renderer's changes_to_present() tells where the canvas will change, in canvas
// pixels at canvas_rect().
void draw_canvas(AppState& st, render::Renderer& renderer);
// The canvas into `framebuffer` and the caption band's clear, only inside `only` (GL pixels of the
// frame, not overlapping).
void present_canvas(const AppState& st, render::Renderer& renderer, unsigned framebuffer,
                    const std::vector<render::PixelRect>& only);
render::PixelRect canvas_rect(const AppState& st);  // the canvas in the frame (GL pixels)
render::PixelRect band_rect(const AppState& st);    // the caption band (empty when lecture mode is off)

}  // namespace app

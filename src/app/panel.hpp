#pragma once
// The side panel — ImGui only (no GLFW): the same code draws the window's panel and the offscreen
// "with UI panel" frames — its background, its rectangle, and the 3D view's overlay clip.
#include <vector>

#include "app/app_state.hpp"
#include "render/screen_bounds.hpp"

namespace app {

void draw_panel(AppState& st);
// Fills the panel's strip of the bound framebuffer with the panel's background colour. The panel
// window itself draws no background (draw_panel): a scissored clear costs llvmpipe a fraction of
// ImGui's textured, blended full-strip rectangle (~1.5 ms a frame at 1280×720). Call it before
// ImGui_ImplOpenGL3_RenderDrawData.
void clear_panel_background(const AppState& st);
// The same only inside `only` (GL window pixels), and where the panel is (GL window pixels; empty
// when hidden) — window_main.cpp's partial frames.
void clear_panel_background(const AppState& st, const std::vector<render::PixelRect>& only);
render::PixelRect panel_rect(const AppState& st);
// glClearColor for the opaque colour (r, g, b) in bytes, so that every clear gives exactly those
// bytes whichever of llvmpipe's clear paths it takes (panel.cpp says why).
void set_clear_color_8bit(unsigned r, unsigned g, unsigned b);
// While alive, ImGui's background draw list (the 3D view's overlays: captions, toasts, the arcball)
// is clipped to the 3D view — the panel, which draws no background of its own, does not cover them.
class ViewOverlayClip {
 public:
  explicit ViewOverlayClip(const AppState& st);
  ~ViewOverlayClip();
  ViewOverlayClip(const ViewOverlayClip&) = delete;
  ViewOverlayClip& operator=(const ViewOverlayClip&) = delete;
};

}  // namespace app

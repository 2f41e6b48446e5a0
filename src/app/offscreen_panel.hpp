#pragma once
// The demo's frame WITH its side panel, rendered offscreen for a scene state with
// "ui_panel": true (golden frames "with the UI panel"; `orientlab render`).
#include <memory>

#include "render/renderer.hpp"
#include "scene/scene.hpp"

namespace app {

// Lays the frame out as the window does at s.width × s.height — the 3D view on the left, the
// panel on the right, at the default UI scale for that height — and draws it: the scene through
// render::frame_from_scene (at the 3D view's size), the panel with the same ImGui code the window
// runs, for the state the scene describes (its orientation opens in the representation it is
// written in). A GL 3.3 core context must be current with glad loaded. Uses its own ImGui context
// (and restores the caller's), draws two ImGui frames so the layout settles. Deterministic.
// A scene with a "lecture" step is the window at that slide instead: the view's tiles, the caption
// band and (with ui_panel) the panel with the selector and slide list, after the frames of 1/60 s
// that reach the step's moment. Throws std::invalid_argument for a slide past the lecture's end
// ("/lecture/slide: …") or an OBJ mesh.
pixels::Rgba8Image render_with_panel(const scene::Scene& s, render::Renderer& renderer, const render::Mesh* mesh);

// What render_with_panel refuses in a scene's lecture step (a slide past the end, an OBJ mesh), checked
// without drawing: std::invalid_argument as render_with_panel throws it. No lecture step: nothing to check.
void check_lecture_step(const scene::Scene& s);

// render_with_panel's engine, frame after frame: the window's frames for the scene's state, drawn
// into a caller's framebuffer of the scene's size (the lecture-frame benchmark measures the busiest
// views with it, no display needed). The constructor reaches the step's moment as render_with_panel
// does; advance() builds one more frame of 1/60 s (ImGui's draw data included); draw_3d() draws
// the 3D view (lecture tiles, or the scene) as the window does, draw_ui() the UI over it; draw()
// both, as the window's frame function does (frame.hpp: the same function). Owns an
// ImGui context while it lives, made current by each call and left current until it is destroyed
// (then the one current at its construction is restored). A GL context must be current.
class OffscreenWindowFrame {
 public:
  // (ui_scale 0: the window's default for the scene's height.)
  OffscreenWindowFrame(const scene::Scene& s, const render::Mesh* mesh, float ui_scale = 0.0f);  // throws as render_with_panel
  ~OffscreenWindowFrame();
  OffscreenWindowFrame(const OffscreenWindowFrame&) = delete;
  OffscreenWindowFrame& operator=(const OffscreenWindowFrame&) = delete;

  void advance();
  void draw(render::Renderer& renderer, unsigned framebuffer);
  void draw_3d(render::Renderer& renderer, unsigned framebuffer);
  void draw_ui(unsigned framebuffer);
  // How far (window pixels) the panel's widest row reached past the panel's inner width in the last
  // frame: 0 when every row fits (what largest_fitting_ui_scale promises; table cells not counted);
  // −1 without a panel window.
  float panel_overflow() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace app

#pragma once
// The demo's one frame function. The window (window_main.cpp), every offscreen frame with the panel
// or a lecture step (offscreen_panel.cpp: `orientlab render`, the lecture goldens, the benchmarks)
// and any other front end call the same two functions, so what the window shows and what an
// offscreen render draws for the same state are the same by construction:
//
//   platform's ImGui NewFrame (sizes, mouse, time: e.g. ImGui_ImplGlfw_NewFrame)   — the front end
//   build_frame(st, input)      time, layout, fonts, input, animation, views, panel, overlays, ImGui::Render
//   draw_frame(st, renderer, presentation, framebuffer)   the 3D view, screenshots, the UI, drawn where
//                                                          the presentation strategy says
//   present the returned plan (swap, or copy its parts)                              — the front end
//
// No window system here: the front end turns its own events into ImGui's IO and st.key_presses
// (see FrameInput) before build_frame. A GL 3.3 context (or WebGL2) must be current for draw_frame,
// with ImGui's OpenGL 3 backend initialised (imgui_context.hpp).
#include <memory>
#include <vector>

#include "app/app_state.hpp"
#include "render/screen_bounds.hpp"

namespace render {
class Renderer;
}

namespace app {

// What a front end tells the frame about its surface and its clock. Keys arrive in
// st.key_presses (queued as the front end receives them), the mouse through ImGui's IO.
struct FrameInput {
  double now = 0.0;  // seconds since the front end started (ignored with --fixed-dt: frame k is at k·dt)
  int fb_width = 0, fb_height = 0;    // the framebuffer, pixels
  int win_width = 0, win_height = 0;  // the same surface in window coordinates (high-DPI: fewer)
};

// Where a frame is drawn (GL pixels of its framebuffer, y up, not overlapping), and how it is shown.
struct FramePlan {
  std::vector<render::PixelRect> parts;
  bool swap = true;  // shown whole (a buffer swap, or read back), else by copying `parts` alone
};

// How frames are presented, chosen once per front end (whole_frame_presentation or damage_tracked_presentation).
class Presentation {
 public:
  virtual ~Presentation() = default;
  // After the 3D view's canvas is drawn for this frame and ImGui's draw data is built: where to draw.
  virtual FramePlan plan(AppState& st, const render::Renderer& renderer) = 0;
};

// Whole frames: every pixel drawn every frame, shown by a swap (any GPU, the offscreen path, a browser).
std::unique_ptr<Presentation> whole_frame_presentation();
// Damage-tracked frames, an optimisation for software GL (llvmpipe) in a window that can show parts
// of its back buffer: only the cells whose content changed are drawn and copied (window_damage.hpp,
// the renderer's partial resolve). Pixels are the same as whole frames'.
std::unique_ptr<Presentation> damage_tracked_presentation();

// The state and UI half: st.time/dt from `input`, the layout, fonts, input handling, animation,
// the current view's update, the panel and the overlays, sync_scene, ImGui::Render. Between the
// front end's platform NewFrame and draw_frame.
void build_frame(AppState& st, const FrameInput& input);

// The drawing half, into `framebuffer` (0: the window's back buffer): the view's tiles into the
// canvas when one changed, the canvas and caption band where the plan says, 3D-view-only
// screenshots, the panel's background, the UI, screenshots with the UI. Returns what to present.
FramePlan draw_frame(AppState& st, render::Renderer& renderer, Presentation& presentation, unsigned framebuffer);

// draw_frame's steps for a whole frame, separately (the lecture-frame benchmark times them apart).
void draw_view(AppState& st, render::Renderer& renderer, unsigned framebuffer);
void draw_ui(AppState& st, unsigned framebuffer);

}  // namespace app

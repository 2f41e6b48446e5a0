#pragma once
// The demo's per-frame functions, each taking the one AppState (app_state.hpp):
//   handle_input → update_animation → sync_scene → (draw the 3D view) → draw_ui → present.
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>

#include "app/app_state.hpp"
#include "render/frame.hpp"
#include "render/screen_bounds.hpp"

namespace app {

// input.cpp — keys, mouse and scroll (through ImGui's IO, so the panels get first claim).
void handle_input(AppState& st);
std::vector<std::string> app_key_hints();  // the hint bar's words for the keys of every view
void change_ui_scale(AppState& st, float factor);  // factor 0: back to the default
// The largest UI scale at which the panel's rows are not cut off in a window fb_width pixels wide.
float largest_fitting_ui_scale(const AppState& st, int fb_width);
// Tab: the side panel hidden or shown; in lecture mode the drawer opened or closed.
void toggle_panel(AppState& st);
// The UI scale a window fb_height pixels tall starts at (and Ctrl 0 returns to): default_ui_scale
// of its height in logical pixels, so a high-DPI screen gets the same panel as a normal one.
float default_window_ui_scale(const AppState& st, int fb_height);

// animate.cpp — the model's clock (st.dt), and its commands that the app answers with a toast.
void update_animation(AppState& st);
void select_rep(AppState& st, Rep r);  // "stored as …"
void start_gimbal_demo(AppState& st);  // (selects the Euler angles first)

// layout.cpp — the camera, the window's layout and the frame the renderer draws.
void update_layout(AppState& st, int fb_width, int fb_height, int win_width, int win_height);
void sync_scene(AppState& st);  // the live representation → the model's scene (body, size, overlays)
render::FrameDesc make_frame(const AppState& st);  // the 3D view's frame (view_width × fb_height)

// panels.cpp / overlay.cpp — ImGui only (no GLFW): the same code draws the window's panel and
// the offscreen "with UI panel" frames.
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
void draw_view_overlay(AppState& st);  // arcball rim and drag arc, hints, toast, demo caption

// screenshot.cpp
// dir/orientlab-YYYYMMDD-HHMMSS.png, or -2, -3 … if that exists or is in `reserved`: a screenshot
// never overwrites.
std::filesystem::path next_screenshot_path(const std::filesystem::path& dir, std::time_t when,
                                           const std::set<std::filesystem::path>& reserved = {});
// Reports finished background writes (toast, screenshots_written); with wait, waits for all.
void collect_screenshot_writes(AppState& st, bool wait);
// Reads the current frame (the whole window with the UI, or just the 3D view) and writes it with
// the scene state embedded. Reports where it went (or why not) in a toast.
void take_screenshot(AppState& st, bool with_ui, const std::filesystem::path& explicit_path = {});

// state_dump.cpp — --print-state-on-quit: what tests check (JSON on stdout).
std::string state_json(const AppState& st);
// --state-file: state_json written atomically (sys::write_file_atomically: a temporary beside the file,
// then renamed over it, so a reader never sees half a state). Throws std::runtime_error naming the option,
// the file and the OS's reason; the window then stops with that message and exit status 1.
void write_state_file(const AppState& st);


}  // namespace app

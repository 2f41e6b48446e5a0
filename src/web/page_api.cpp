// The frame the page draws, and the functions page.js calls (window.orientlab in the page): the
// state JSON (the desktop's --print-state-on-quit), the frame count, the canvas size, screenshots.
#include <cstdlib>
#include <cstring>

#include <emscripten/emscripten.h>

#include "render/gl.hpp"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "app/app.hpp"
#include "app/lecture/host.hpp"
#include "app/scene_bridge.hpp"
#include "scene/json.hpp"
#include "app/ui_style.hpp"
#include "web/page.hpp"
#include "web/screenshot.hpp"

namespace web {
namespace {

void advance_clock(app::AppState& st, double now) {
  if (st.options.fixed_dt) {  // reproducible: frame k is at k·S whatever the machine's speed
    st.dt = *st.options.fixed_dt;
    st.time = static_cast<double>(st.frame) * st.dt;
  } else {
    st.dt = st.frame == 0 ? 1.0 / 60.0 : now - st.time;
    st.time = now;
  }
}

void draw_ui_frame(app::AppState& st, int fbw, int fbh, int ww, int wh) {
  if (st.fonts_dirty) {
    st.fonts = app::build_fonts_and_style(st.ui_scale * st.content_scale, st.frame > 0);
    st.fonts_dirty = false;
  }
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  if (st.options.fixed_dt) ImGui::GetIO().DeltaTime = static_cast<float>(st.dt);
  ImGui::NewFrame();
  app::handle_input(st);
  app::update_layout(st, fbw, fbh, ww, wh);  // Tab may have hidden the panel
  app::update_animation(st);
  app::lecture::update(st);
  app::draw_panel(st);
  app::lecture::draw_overlay(st);
  app::draw_view_overlay(st);
  app::sync_scene(st);
  ImGui::Render();
}

}  // namespace

void run_frame(Page& p) {
  app::AppState& st = p.st;
  const double now_ms = emscripten_get_now();
  if (p.started < 0) p.started = now_ms;
  advance_clock(st, (now_ms - p.started) / 1000.0);
  int fbw = 0, fbh = 0, ww = 0, wh = 0;
  st.window->framebuffer_size(fbw, fbh);
  st.window->window_size(ww, wh);
  if (fbw <= 0 || fbh <= 0) return;
  app::update_layout(st, fbw, fbh, ww, wh);
  draw_ui_frame(st, fbw, fbh, ww, wh);
  const std::vector<render::PixelRect> whole{render::PixelRect{0, 0, fbw, fbh}};
  app::lecture::draw_canvas(st, *p.renderer);
  // The canvas is cleared after the browser shows it, lazily: Chromium clears it at the next draw or
  // clear, not at a blit, so a frame copied in by a blit first would be wiped by the UI's first draw.
  // Clearing it now settles that before the 3D view is copied in.
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  app::lecture::present_3d(st, *p.renderer, 0, whole);
  for (; st.screenshots_view_only > 0; --st.screenshots_view_only) app::take_screenshot(st, false);
  app::clear_panel_background(st, whole);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  for (; st.screenshots_with_ui > 0; --st.screenshots_with_ui) app::take_screenshot(st, true);
  st.stats.frame_presented(true);
  ++st.frame;
}

}  // namespace web

// The C functions page.js calls through Module.ccall. Strings returned are malloc'ed: the caller frees them.
extern "C" {

namespace {
char* copy_out(const std::string& s) {
  char* out = static_cast<char*>(std::malloc(s.size() + 1));
  if (out) std::memcpy(out, s.c_str(), s.size() + 1);
  return out;
}
}  // namespace

EMSCRIPTEN_KEEPALIVE char* orientlab_state_json() { return copy_out(app::state_json(web::page().st)); }
EMSCRIPTEN_KEEPALIVE int orientlab_frames() { return web::page().st.frame; }

// Opens a scene JSON the page fetched (?scene=URL) or was given (a dropped or picked file, or the
// scene inside an orientlab PNG): untrusted, as a PNG's scene on the desktop — it may name only the
// built-in airplane (a PNG in an empty folder: no OBJ beside it). Returns "" or the error, naming `source`.
EMSCRIPTEN_KEEPALIVE char* orientlab_open_scene(const char* text, const char* source) {
  app::AppState& st = web::page().st;
  try {
    scene::Scene s = scene::parse_embedded_scene(text, std::string("/untrusted/") + source);
    app::RepState rep = st.rep;
    app::load_body(rep, s, nullptr);
    s.overlays.ui_panel = false;
    st.scene = st.start_scene = s;
    st.rep = rep;
    st.shown = st.shown_target = st.rep.rotation();
    return copy_out("");
  } catch (const std::exception& e) {
    return copy_out(std::string(source) + ": " + e.what());
  }
}

// Resizes the window to the canvas's pixels (page.js: its CSS box times devicePixelRatio).
EMSCRIPTEN_KEEPALIVE void orientlab_resize(int width, int height, double pixel_ratio) {
  web::Page& p = web::page();
  if (!p.window) return;
  glfwSetWindowSize(p.window->handle(), width, height);
  const float scale = static_cast<float>(pixel_ratio);
  if (scale > 0 && scale != p.st.content_scale) {
    p.st.content_scale = scale;
    p.st.fonts_dirty = true;
  }
}

// Draws one more frame now and keeps it (with or without the panel) for the calls below: the
// canvas's pixels are gone once the browser has shown them.
EMSCRIPTEN_KEEPALIVE int orientlab_screenshot(int with_panel) {
  web::Page& p = web::page();
  ++(with_panel ? p.st.screenshots_with_ui : p.st.screenshots_view_only);
  web::run_frame(p);
  return web::last_screenshot().rgba.empty() ? 0 : 1;
}
EMSCRIPTEN_KEEPALIVE const std::uint8_t* orientlab_screenshot_rgba() { return web::last_screenshot().rgba.data(); }
EMSCRIPTEN_KEEPALIVE int orientlab_screenshot_width() { return web::last_screenshot().width; }
EMSCRIPTEN_KEEPALIVE int orientlab_screenshot_height() { return web::last_screenshot().height; }
EMSCRIPTEN_KEEPALIVE char* orientlab_screenshot_json() { return copy_out(web::last_screenshot().scene_json); }

}  // extern "C"

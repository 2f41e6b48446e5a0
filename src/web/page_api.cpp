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

#include "app/app.hpp"
#include "app/frame.hpp"
#include "app/scene_bridge.hpp"
#include "scene/json.hpp"
#include "web/page.hpp"
#include "web/screenshot.hpp"

namespace web {

// The desktop's frame function with the page's clock and canvas; whole frames (a browser shows
// every frame whole).
void run_frame(Page& p) {
  app::AppState& st = p.st;
  const double now_ms = emscripten_get_now();
  if (p.started < 0) p.started = now_ms;
  app::FrameInput in;
  in.now = (now_ms - p.started) / 1000.0;
  st.window->framebuffer_size(in.fb_width, in.fb_height);
  st.window->window_size(in.win_width, in.win_height);
  if (in.fb_width <= 0 || in.fb_height <= 0) return;
  ImGui_ImplGlfw_NewFrame();
  app::build_frame(st, in);
  // The canvas is cleared after the browser shows it, lazily: Chromium clears it at the next draw or
  // clear, not at a blit, so a frame copied in by a blit first would be wiped by the UI's first draw.
  // Clearing it first settles that before the 3D view is copied in.
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  app::draw_frame(st, *p.renderer, *p.presentation, 0);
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

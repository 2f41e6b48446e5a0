// The frame the page draws, and the functions page.js calls (window.orientlab in the page): the
// state JSON (the desktop's --print-state-on-quit), the frame count, the canvas size, screenshots.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include <emscripten/em_asm.h>
#include <emscripten/emscripten.h>

#include "render/gl.hpp"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

#include "app/app.hpp"
#include "app/frame.hpp"
#include "scene/json.hpp"
#include <nlohmann/json.hpp>
#include "web/page.hpp"
#include "web/png_scene.hpp"
#include "web/screenshot.hpp"

namespace web {
namespace {
constexpr std::size_t kMaxWorkSamples = 100000;  // frames whose time in run_frame is kept (about half an hour)

// The frame changed the settings (Ctrl +/−), so the program saved them: settings.js copies the file
// into localStorage.
void keep_settings(Page& p) {
  if (p.st.settings == p.settings_kept) return;
  p.settings_kept = p.st.settings;
  EM_ASM({ keepSettingsFile(); });
}

}  // namespace

// The desktop's frame function with the page's clock and canvas; whole frames (a browser shows
// every frame whole).
bool run_frame(Page& p) {
  app::AppState& st = p.st;
  const double now_ms = emscripten_get_now();
  if (p.started < 0) p.started = now_ms;
  app::FrameInput in;
  in.now = (now_ms - p.started) / 1000.0;
  st.window->framebuffer_size(in.fb_width, in.fb_height);
  st.window->window_size(in.win_width, in.win_height);
  if (in.fb_width <= 0 || in.fb_height <= 0) return false;  // a hidden or 0×0 canvas: nothing to draw
  ImGui_ImplGlfw_NewFrame();
  app::build_frame(st, in);
  if (st.frame == 0) p.mark("first_frame_built");  // with ImGui's font atlas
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
  keep_settings(p);
  const double done_ms = emscripten_get_now();
  if (st.frame == 1) p.mark("first_frame");
  if (p.work_ms.size() < kMaxWorkSamples) p.work_ms.push_back(done_ms - now_ms);
  return true;
}

std::string frame_stats_json(const Page& p) {
  std::vector<double> work = p.work_ms;
  std::sort(work.begin(), work.end());
  const auto work_at = [&](double q) {  // nearest rank, as FrameStats
    if (work.empty()) return 0.0;
    const auto rank = static_cast<std::size_t>(std::ceil(q / 100.0 * static_cast<double>(work.size())));
    return work[std::clamp<std::size_t>(rank, 1, work.size()) - 1];
  };
  const app::FrameStats& s = p.st.stats;
  nlohmann::json j = {{"frames", p.st.frame},
                      {"interval_ms", {s.percentile_ms(50), s.percentile_ms(95), s.percentile_ms(99)}},
                      {"work_ms", {work_at(50), work_at(95), work_at(99)}}};
  return j.dump();
}

std::string start_marks_json(const Page& p) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [step, ms] : p.start_marks) j[step] = ms;
  return j.dump();
}

}  // namespace web

// The C functions page.js calls through Module.ccall. Strings returned are malloc'ed: the caller frees them.
extern "C" {

namespace {
// The folder an untrusted scene is read as coming from: it does not exist, so a scene naming any mesh
// but the built-in airplane is refused (nothing of the page's own files can be named).
const std::string kUntrusted = "/untrusted/";

char* copy_out(const std::string& s) {
  char* out = static_cast<char*>(std::malloc(s.size() + 1));
  if (out) std::memcpy(out, s.c_str(), s.size() + 1);
  return out;
}
}  // namespace

EMSCRIPTEN_KEEPALIVE char* orientlab_state_json() { return copy_out(app::state_json(web::page().st)); }
EMSCRIPTEN_KEEPALIVE int orientlab_frames() { return web::page().st.frame; }
// performance.now() (ms from navigation start) at each step of the start done so far, as JSON.
EMSCRIPTEN_KEEPALIVE char* orientlab_start_marks_json() { return copy_out(web::start_marks_json(web::page())); }
EMSCRIPTEN_KEEPALIVE char* orientlab_frame_stats_json() { return copy_out(web::frame_stats_json(web::page())); }

// Opens a scene the page fetched (?scene=URL) or was given (a dropped or picked file: scene JSON, or an
// orientlab PNG carrying one): untrusted, as a PNG's scene on the desktop — it may name only the built-in
// airplane (a PNG in an empty folder: no OBJ beside it). Nothing changes unless it opens whole. Returns
// "" or the error, naming `source`.
EMSCRIPTEN_KEEPALIVE char* orientlab_open_file(const char* bytes, int size, const char* source) {
  app::AppState& st = web::page().st;
  const std::string_view data(bytes, static_cast<std::size_t>(size > 0 ? size : 0));
  try {
    const bool png = web::looks_like_png(data);
    const std::string text = png ? web::png_scene_text(data) : std::string(data);
    const std::string where = png ? std::string(source) + ":orientlab:scene" : std::string(source);
    scene::Scene s = scene::parse_embedded_scene(text, kUntrusted + where);
    s.overlays.ui_panel = false;
    st.model.load(s);  // (throws before anything changed)
    return copy_out("");
  } catch (const std::exception& e) {
    std::string message = e.what();  // a scene's error names its source already, under kUntrusted
    if (message.rfind(kUntrusted, 0) == 0) return copy_out(message.substr(kUntrusted.size()));
    return copy_out(std::string(source) + ": " + message);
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
// 1 with the new shot in last_screenshot(); 0 when no frame could be drawn (a 0×0 canvas), the shot left empty.
EMSCRIPTEN_KEEPALIVE int orientlab_screenshot(int with_panel) {
  web::Page& p = web::page();
  int& pending = with_panel ? p.st.screenshots_with_ui : p.st.screenshots_view_only;
  web::last_screenshot() = {};
  ++pending;
  if (!web::run_frame(p)) {
    --pending;  // (not left to be taken by some later frame)
    return 0;
  }
  return web::last_screenshot().rgba.empty() ? 0 : 1;
}
EMSCRIPTEN_KEEPALIVE const std::uint8_t* orientlab_screenshot_rgba() { return web::last_screenshot().rgba.data(); }
EMSCRIPTEN_KEEPALIVE int orientlab_screenshot_width() { return web::last_screenshot().width; }
EMSCRIPTEN_KEEPALIVE int orientlab_screenshot_height() { return web::last_screenshot().height; }
EMSCRIPTEN_KEEPALIVE char* orientlab_screenshot_json() { return copy_out(web::last_screenshot().scene_json); }

}  // extern "C"

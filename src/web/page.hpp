// What the page's program holds between animation frames, and the frame it draws each time.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "app/app_state.hpp"
#include "app/frame.hpp"
#include "app/imgui_context.hpp"
#include "app/settings.hpp"
#include "platform/glfw_window.hpp"
#include "render/renderer.hpp"

namespace web {

struct Page {
  app::AppState st;
  std::unique_ptr<platform::GlfwWindow> window;
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<app::ImGuiSession> imgui;
  std::unique_ptr<app::Presentation> presentation = app::whole_frame_presentation();  // a browser shows whole frames
  double started = -1.0;  // emscripten_get_now() of the first frame, ms
  std::vector<double> work_ms;   // each frame's time in run_frame, ms
  app::Settings settings_kept;   // the settings as localStorage holds them (settings.js)
  // The steps of the start (window.orientlab.startTimes()): emscripten_get_now() (ms from navigation
  // start) when each was done, in order.
  std::vector<std::pair<std::string, double>> start_marks;
  void mark(const char* step);
};

Page& page();  // the one page (main.cpp)

// One whole frame into the canvas: the desktop's frame function (app/frame.hpp) (page_api.cpp).
// False if the canvas is 0×0 (nothing drawn).
bool run_frame(Page& p);
// {"frames", "interval_ms": [p50, p95, p99] between frames, "work_ms": the same of the time in run_frame}.
std::string frame_stats_json(const Page& p);
// {"step": ms, ...}: the start's marks.
std::string start_marks_json(const Page& p);

}  // namespace web

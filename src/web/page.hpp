// What the page's program holds between animation frames, and the frame it draws each time.
#pragma once

#include <memory>

#include "app/app_state.hpp"
#include "platform/glfw_window.hpp"
#include "render/renderer.hpp"

namespace web {

struct Page {
  app::AppState st;
  std::unique_ptr<platform::GlfwWindow> window;
  std::unique_ptr<render::Renderer> renderer;
  double started = -1.0;  // emscripten_get_now() of the first frame, ms
};

Page& page();  // the one page (main.cpp)

// One whole frame into the canvas, as the desktop window draws one (page_api.cpp).
void run_frame(Page& p);

}  // namespace web

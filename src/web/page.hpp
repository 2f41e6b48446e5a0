// What the page's program holds between animation frames, and the frame it draws each time.
#pragma once

#include <memory>

#include "app/app_state.hpp"
#include "app/frame.hpp"
#include "app/imgui_context.hpp"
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
};

Page& page();  // the one page (main.cpp)

// One whole frame into the canvas: the desktop's frame function (app/frame.hpp) (page_api.cpp).
void run_frame(Page& p);

}  // namespace web

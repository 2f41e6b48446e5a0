// platform::GlfwWindow in the browser: Emscripten's GLFW on the page's <canvas>, a WebGL2 context.
// The page (page.js) sizes the canvas to its CSS box times devicePixelRatio and tells GLFW (see
// main.cpp), so the window and framebuffer sizes are both the canvas's pixels and the cursor is
// reported in them; content_scale() is devicePixelRatio, which sets the UI scale as on a high-DPI
// desktop. Nothing is shown in parts: the browser composites whole frames.
#include "platform/glfw_window.hpp"

#include <emscripten/html5.h>

#include "render/gl.hpp"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace platform {

GlfwWindow::GlfwWindow(const WindowOptions& options) {
  if (glfwInit() != GLFW_TRUE) throw std::runtime_error("GLFW could not start in this page");
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);  // WebGL2 (-sMIN_WEBGL_VERSION=2)
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  // As on the desktop: the renderer anti-aliases in its own multisampled framebuffer.
  glfwWindowHint(GLFW_SAMPLES, 0);
  glfwWindowHint(GLFW_DEPTH_BITS, 0);
  glfwWindowHint(GLFW_STENCIL_BITS, 0);
  window_ = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
  if (!window_) throw std::runtime_error("this browser gives the page no WebGL2 context");
  make_current();
}

GlfwWindow::~GlfwWindow() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void GlfwWindow::make_current() { glfwMakeContextCurrent(window_); }  // (WebGL needs no loader)
void GlfwWindow::set_vsync(bool) {}  // the browser's animation frames pace the loop
bool GlfwWindow::should_close() const { return false; }  // a page is closed by the browser
bool GlfwWindow::iconified() const { return false; }
void GlfwWindow::request_close() {}
void GlfwWindow::swap_buffers() {}  // the browser shows the canvas when the frame's callback returns
bool GlfwWindow::sync_back_buffer() { return false; }
bool GlfwWindow::present_parts(const std::vector<std::array<int, 4>>&) { return false; }
void GlfwWindow::find_copy_sub_buffer() {}

void GlfwWindow::framebuffer_size(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }
void GlfwWindow::window_size(int& width, int& height) const { glfwGetWindowSize(window_, &width, &height); }
float GlfwWindow::content_scale() const { return static_cast<float>(emscripten_get_device_pixel_ratio()); }

std::string GlfwWindow::description() const {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(renderer ? renderer : "?") + " / " + (version ? version : "?");
}

}  // namespace platform

#include "platform/glfw_window.hpp"

#include <cstdlib>
#include <string>

#include <glad/gl.h>
// glad provides the GL declarations; GLFW must not include its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

// GLFW's native access, for GLX_MESA_copy_sub_buffer (present_parts): the X11 display and the
// window's GLX drawable (an XID). Declared here because glfw3native.h wants Xrandr's headers.
extern "C" {
struct _XDisplay;
_XDisplay* glfwGetX11Display(void);
unsigned long glfwGetGLXWindow(GLFWwindow* window);
}

#include "platform/allocator.hpp"

namespace platform {
namespace {

// GLFW reports errors through a callback; keep the last one so exceptions can quote it.
struct GlfwError {
  int code = 0;
  std::string description;
};
GlfwError& last_glfw_error() {
  static GlfwError error;
  return error;
}

void on_glfw_error(int code, const char* description) {
  last_glfw_error() = {code, description ? description : "unknown error"};
}

// GLFW is initialised once per process and terminated with the last window.
int g_windows = 0;

void init_glfw() {
  if (g_windows > 0) return;
  if (!display_variables_set())
    throw NoDisplayError("no display: neither DISPLAY nor WAYLAND_DISPLAY is set");
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) throw NoDisplayError("no display: GLFW could not initialise: " + last_glfw_error().description);
}

void release_glfw() {
  if (g_windows == 0) glfwTerminate();
}

}  // namespace

bool display_variables_set() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x11 && *x11) || (wayland && *wayland);
}

GlfwWindow::GlfwWindow(const WindowOptions& options) {
  keep_freed_memory_mapped();
  init_glfw();
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  // The renderer anti-aliases in its own multisampled framebuffer, so the window needs none,
  // and no depth or stencil either: the scene is resolved into it as finished pixels and ImGui
  // tests no depth. (With them, llvmpipe's scissored clear of the panel cost 0.6 ms, not 0.2.)
  glfwWindowHint(GLFW_SAMPLES, 0);
  glfwWindowHint(GLFW_DEPTH_BITS, 0);
  glfwWindowHint(GLFW_STENCIL_BITS, 0);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // high-DPI: the window grows with the scale

  GLFWmonitor* monitor = nullptr;
  int width = options.width, height = options.height;
  if (options.fullscreen) {
    monitor = glfwGetPrimaryMonitor();
    if (const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr) {
      width = mode->width;
      height = mode->height;
      glfwWindowHint(GLFW_REFRESH_RATE, mode->refreshRate);
    }
  }
  window_ = glfwCreateWindow(width, height, options.title.c_str(), monitor, nullptr);
  if (!window_) {
    const GlfwError why = last_glfw_error();
    release_glfw();
    // A display without GL 3.3 core is not "no display": say which it is.
    if (why.code == GLFW_VERSION_UNAVAILABLE || why.code == GLFW_API_UNAVAILABLE)
      throw std::runtime_error("cannot create an OpenGL 3.3 core window: " + why.description);
    throw NoDisplayError("no display: GLFW could not open a window: " + why.description);
  }
  ++g_windows;
  make_current();
  set_vsync(options.vsync);
  find_copy_sub_buffer();
}

GlfwWindow::~GlfwWindow() {
  glfwDestroyWindow(window_);
  --g_windows;
  release_glfw();
}

void GlfwWindow::make_current() {
  glfwMakeContextCurrent(window_);
  // Reload glad after switching contexts (the brief's rule): function pointers are per context.
  if (gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress)) == 0)
    throw std::runtime_error("cannot load OpenGL 3.3 core functions through GLFW");
}

void GlfwWindow::set_vsync(bool on) { glfwSwapInterval(on ? 1 : 0); }
bool GlfwWindow::should_close() const { return glfwWindowShouldClose(window_) != 0; }
bool GlfwWindow::iconified() const { return glfwGetWindowAttrib(window_, GLFW_ICONIFIED) != 0; }
void GlfwWindow::request_close() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void GlfwWindow::swap_buffers() { glfwSwapBuffers(window_); }

void GlfwWindow::find_copy_sub_buffer() {
  const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const std::string renderer = name ? name : "";
  const bool software = renderer.find("llvmpipe") != std::string::npos ||
                        renderer.find("softpipe") != std::string::npos || renderer.find("swrast") != std::string::npos;
  if (!software || glfwExtensionSupported("GLX_MESA_copy_sub_buffer") != GLFW_TRUE) return;
  if (glfwGetX11Display() == nullptr || glfwGetGLXWindow(window_) == 0) return;
  copy_sub_buffer_ = reinterpret_cast<decltype(copy_sub_buffer_)>(glfwGetProcAddress("glXCopySubBufferMESA"));
}

void GlfwWindow::present_parts(const std::vector<std::array<int, 4>>& rects) {
  _XDisplay* display = glfwGetX11Display();
  const unsigned long drawable = glfwGetGLXWindow(window_);
  // (each copy flushes GL first, as glXSwapBuffers does)
  for (const auto& [x0, y0, x1, y1] : rects)
    if (x1 > x0 && y1 > y0) copy_sub_buffer_(display, drawable, x0, y0, x1 - x0, y1 - y0);
}
void GlfwWindow::framebuffer_size(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }
void GlfwWindow::window_size(int& width, int& height) const { glfwGetWindowSize(window_, &width, &height); }

float GlfwWindow::content_scale() const {
  float sx = 1.0f, sy = 1.0f;
  glfwGetWindowContentScale(window_, &sx, &sy);
  return sx > sy ? sx : sy;
}

std::string GlfwWindow::description() const {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(renderer ? renderer : "?") + " / " + (version ? version : "?");
}

}  // namespace platform

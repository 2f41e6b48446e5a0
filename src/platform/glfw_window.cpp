#include "platform/glfw_window.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>

#include <glad/gl.h>
// glad provides the GL declarations; GLFW must not include its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <dlfcn.h>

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

// The handle of the library GLFW's functions are in (found from one of them), or nullptr. The reference
// dlopen adds is kept: GLFW stays loaded as long as the process uses it.
void* glfw_library() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&glfwInit), &info) == 0 || info.dli_fname == nullptr) return nullptr;
  return dlopen(info.dli_fname, RTLD_NOW | RTLD_NOLOAD);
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

namespace {

// Shrinks a window size (screen coordinates, which GLFW_SCALE_TO_MONITOR multiplies by the
// monitor's content scale) to the primary monitor's work area: the screen less its panels.
void fit_to_work_area(int& width, int& height) {
#ifndef __EMSCRIPTEN__  // (the page sizes its canvas itself)
  GLFWmonitor* m = glfwGetPrimaryMonitor();
  if (!m) return;
  int x = 0, y = 0, w = 0, h = 0;
  glfwGetMonitorWorkarea(m, &x, &y, &w, &h);
  float sx = 1.0f, sy = 1.0f;
  glfwGetMonitorContentScale(m, &sx, &sy);
  if (w <= 0 || h <= 0 || !(sx > 0.0f) || !(sy > 0.0f)) return;  // (nothing known: keep the size)
  width = static_cast<int>(std::min(static_cast<float>(width), w / sx));  // (in float: a tiny scale cannot overflow an int)
  height = static_cast<int>(std::min(static_cast<float>(height), h / sy));
#else
  (void)width;
  (void)height;
#endif
}

}  // namespace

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
  if (!monitor && options.fit_to_screen) fit_to_work_area(width, height);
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
void GlfwWindow::swap_buffers() {
  glfwSwapBuffers(window_);
  glfwGetFramebufferSize(window_, &buffer_width_, &buffer_height_);
}

void GlfwWindow::find_copy_sub_buffer() {
  const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const std::string renderer = name ? name : "";
  const bool software = renderer.find("llvmpipe") != std::string::npos ||
                        renderer.find("softpipe") != std::string::npos || renderer.find("swrast") != std::string::npos;
  if (!software || glfwExtensionSupported("GLX_MESA_copy_sub_buffer") != GLFW_TRUE) return;
  // GLFW's native access (glfw3native.h), looked up rather than linked: a GLFW built for Wayland
  // only has neither, and glfw3native.h itself wants Xrandr's headers. Looked up in GLFW's own
  // library: inside a module opened RTLD_LOCAL (orientlab-gl.so) it is not in the global scope.
  void* glfw = glfw_library();
  if (glfw == nullptr) return;
  get_display_ = reinterpret_cast<decltype(get_display_)>(dlsym(glfw, "glfwGetX11Display"));
  get_drawable_ = reinterpret_cast<decltype(get_drawable_)>(dlsym(glfw, "glfwGetGLXWindow"));
  if (!get_display_ || !get_drawable_ || !get_display_() || get_drawable_(window_) == 0) return;
  copy_sub_buffer_ = reinterpret_cast<decltype(copy_sub_buffer_)>(glfwGetProcAddress("glXCopySubBufferMESA"));
  glfwGetFramebufferSize(window_, &buffer_width_, &buffer_height_);
}

bool GlfwWindow::sync_back_buffer() {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  if (w == buffer_width_ && h == buffer_height_) return false;
  // Mesa's software back buffer follows the window's size only at a swap: without one, a grown
  // window's copies reached past the old buffer (the X server refused them, BadValue) and a shrunk
  // one's showed the frame shifted by the difference.
  swap_buffers();
  return true;
}

bool GlfwWindow::present_parts(const std::vector<std::array<int, 4>>& rects) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  if (w != buffer_width_ || h != buffer_height_) {  // resized while the frame was drawn
    swap_buffers();
    return false;
  }
  void* display = get_display_();
  const unsigned long drawable = get_drawable_(window_);
  // (each copy flushes GL first, as glXSwapBuffers does)
  for (const auto& [x0, y0, x1, y1] : rects) {
    const int a = std::max(x0, 0), b = std::max(y0, 0), c = std::min(x1, w), d = std::min(y1, h);
    if (c > a && d > b) copy_sub_buffer_(display, drawable, a, b, c - a, d - b);
  }
  return true;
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

#pragma once
// The interactive demo's GL 3.3 core context: a GLFW window. Same spirit as the offscreen contexts
// (offscreen_context.hpp): construct it and it is current with glad loaded; destroy it and it is gone.
// It knows nothing about what is drawn.
#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

struct GLFWwindow;

namespace platform {

// There is no display to open a window on (no DISPLAY / WAYLAND_DISPLAY, or GLFW could not reach
// it). what() is one line naming the cause; the caller adds where to go instead.
class NoDisplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct WindowOptions {
  std::string title = "orientlab";
  int width = 1280;    // screen coordinates (GLFW scales them on high-DPI if the platform does)
  int height = 720;
  bool fullscreen = false;  // on the primary monitor, at its current video mode
  // The size is a default, not the user's: shrunk to the primary monitor's work area where it is
  // larger (a 1280×720 window on a 1024×768 projector would lose its bottom and right edges).
  bool fit_to_screen = false;
  bool vsync = true;
};

class GlfwWindow {
 public:
  // Throws NoDisplayError when there is no display, std::runtime_error for any other failure
  // (e.g. no GL 3.3 core), with GLFW's own description of the error.
  explicit GlfwWindow(const WindowOptions& options);
  ~GlfwWindow();
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  GLFWwindow* handle() const { return window_; }
  void make_current();  // also reloads glad for this context
  void set_vsync(bool on);

  bool should_close() const;
  bool iconified() const;  // minimized: on X11 its size stays, nothing is visible
  void request_close();
  void swap_buffers();
  // A window drawn in software (llvmpipe, softpipe) on X11 can show parts of its back buffer
  // instead of swapping (GLX_MESA_copy_sub_buffer): the back buffer then keeps its pixels from
  // frame to frame, so a frame need only be drawn where it changed (app/window_damage.hpp). There
  // a swap is such a copy of the whole window anyway, without vsync. False on GPUs (a swap is cheap
  // and synchronised there) and without the extension.
  bool can_present_parts() const { return copy_sub_buffer_ != nullptr; }
  // Before drawing a frame to be shown in parts: if the window changed size since the back buffer
  // last followed it (at a swap), swaps once so that it does. True if so (the back buffer's pixels
  // are then unknown: draw the frame whole).
  bool sync_back_buffer();
  // Shows the rectangles {x0, y0, x1, y1} (GL pixels, y up) of the back buffer, in place of
  // swap_buffers(). Only when can_present_parts(). False if the window was resized meanwhile: then
  // the whole back buffer was swapped in instead, and the next frame must be drawn whole.
  bool present_parts(const std::vector<std::array<int, 4>>& rects);

  // Sizes: the framebuffer is in pixels (what GL draws), the window in screen coordinates
  // (what the cursor reports). They differ on high-DPI displays. Either may be 0 when minimized.
  void framebuffer_size(int& width, int& height) const;
  void window_size(int& width, int& height) const;
  // The monitor's content scale (1 on a normal display, 2 on a typical high-DPI one).
  float content_scale() const;

  // GL_RENDERER / GL_VERSION, for --frame-stats and bug reports.
  std::string description() const;

 private:
  void find_copy_sub_buffer();

  GLFWwindow* window_ = nullptr;
  void (*copy_sub_buffer_)(void* display, unsigned long drawable, int x, int y, int width, int height) = nullptr;
#ifndef __EMSCRIPTEN__  // showing parts through X11 (glfw_window.cpp); the browser's window never does
  void* (*get_display_)() = nullptr;                   // glfwGetX11Display
  unsigned long (*get_drawable_)(GLFWwindow*) = nullptr;  // glfwGetGLXWindow
  int buffer_width_ = 0, buffer_height_ = 0;            // the back buffer's size: the window's at the last swap
#endif
};

// Whether a display looks reachable at all (DISPLAY or WAYLAND_DISPLAY set); a cheap check before
// GLFW is even initialised, so the error can name the cause.
bool display_variables_set();

}  // namespace platform

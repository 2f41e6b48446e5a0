// Offscreen OpenGL 3.3 core contexts with no display: OSMesa (dlopened) or EGL surfaceless.
// Both render into the renderer's own framebuffer object, so they give identical images.
#pragma once

#include <memory>
#include <string>
#include <string_view>

namespace platform {

enum class Backend { osmesa, egl };

// "osmesa" / "egl"; parse_backend throws std::invalid_argument for anything else.
std::string_view backend_name(Backend backend);
Backend parse_backend(std::string_view name);

// A GL 3.3 core context that is current on this thread with glad loaded for it.
// Destroying it releases the context. Destroy it before main returns, never from a static
// destructor: at exit Mesa has stopped its worker threads and the teardown would wait forever.
class OffscreenContext {
 public:
  virtual ~OffscreenContext() = default;
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // Makes this context current again (and reloads glad), e.g. after another context was used.
  // (Destroying any offscreen context leaves no context current on the thread.)
  virtual void make_current() = 0;
  virtual Backend backend() const = 0;
  // GL_RENDERER and GL_VERSION of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) / 4.5 (Core…)".
  std::string description() const;

 protected:
  OffscreenContext() = default;
};

// Creates the context and makes it current. width × height is only the size of the backend's own
// (unused) surface; draw into an FBO of any size. Throws std::runtime_error with a clear message
// when the library is missing or context creation fails.
std::unique_ptr<OffscreenContext> make_offscreen_context(Backend backend, int width = 16, int height = 16);

// Loads glad through `get_proc`; throws naming `who` if GL 3.3 core entry points are missing.
using GetProcAddress = void (*(*)(const char*))();
void load_gl(GetProcAddress get_proc, std::string_view who);

}  // namespace platform

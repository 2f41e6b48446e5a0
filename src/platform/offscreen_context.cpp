// Shared parts of the offscreen contexts: backend names, the glad loading, the factory.
#include "platform/offscreen_context.hpp"

#include <glad/gl.h>

#include <stdexcept>
#include <string>

#include "platform/allocator.hpp"
#include "platform/egl_context.hpp"
#include "platform/osmesa_context.hpp"

namespace platform {

std::string_view backend_name(Backend backend) {
  return backend == Backend::osmesa ? "osmesa" : "egl";
}

Backend parse_backend(std::string_view name) {
  if (name == "osmesa") return Backend::osmesa;
  if (name == "egl") return Backend::egl;
  throw std::invalid_argument("unknown backend '" + std::string(name) + "' (expected osmesa or egl)");
}

void load_gl(GetProcAddress get_proc, std::string_view who) {
  const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(get_proc));
  if (version == 0)
    throw std::runtime_error(std::string(who) + ": could not load the OpenGL functions (glad)");
  if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33)
    throw std::runtime_error(std::string(who) + ": OpenGL 3.3 core is needed, the context offers " +
                             std::to_string(GLAD_VERSION_MAJOR(version)) + "." +
                             std::to_string(GLAD_VERSION_MINOR(version)));
}

std::string OffscreenContext::description() const {
  const auto str = [](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return std::string(s ? s : "?");
  };
  return str(GL_RENDERER) + " / " + str(GL_VERSION);
}

std::unique_ptr<OffscreenContext> make_offscreen_context(Backend backend, int width, int height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("offscreen context: size must be positive");
  keep_freed_memory_mapped();
  if (backend == Backend::osmesa) return std::make_unique<OsmesaContext>(width, height);
  return std::make_unique<EglContext>(width, height);
}

}  // namespace platform

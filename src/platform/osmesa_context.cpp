#include "platform/osmesa_context.hpp"

#include <GL/osmesa.h>  // constants and types only; the functions come from dlsym

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "sys/dynamic_library.hpp"

namespace platform {
namespace {

// The few libOSMesa entry points we use, resolved once per process. The library stays loaded
// until exit (unloading LLVM while its threads may linger is not worth the risk).
struct OsmesaApi {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
};

// The library: libOSMesa.so.8, or $ORIENTLAB_OSMESA_LIBRARY (another Mesa build, or a test of the
// "not installed" message).
std::string osmesa_library_path() {
  const char* env = std::getenv("ORIENTLAB_OSMESA_LIBRARY");
  return env != nullptr && *env != '\0' ? env : "libOSMesa.so.8";
}

const OsmesaApi& osmesa_api() {
  static const OsmesaApi api = [] {
    const std::string path = osmesa_library_path();
    try {
      sys::DynamicLibrary lib = sys::DynamicLibrary::open(path);
      OsmesaApi a;
      lib.require("OSMesaCreateContextAttribs", a.create_context_attribs);
      lib.require("OSMesaMakeCurrent", a.make_current);
      lib.require("OSMesaGetProcAddress", a.get_proc_address);
      lib.require("OSMesaDestroyContext", a.destroy_context);
      lib.keep_loaded();
      return a;
    } catch (const sys::LoadError& e) {
      throw std::runtime_error("OSMesa: cannot use " + path + " (" + e.what() +
                               "); install libosmesa6 or use --backend egl");
    }
  }();
  return api;
}

}  // namespace

OsmesaContext::OsmesaContext(int width, int height)
    : buffer_(static_cast<size_t>(width) * static_cast<size_t>(height) * 4), width_(width), height_(height) {
  const OsmesaApi& api = osmesa_api();
  const int attribs[] = {OSMESA_FORMAT,        OSMESA_RGBA,         OSMESA_DEPTH_BITS,
                         24,                   OSMESA_STENCIL_BITS, 8,
                         OSMESA_PROFILE,       OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION,
                         3,                    OSMESA_CONTEXT_MINOR_VERSION, 3,
                         0};
  context_ = api.create_context_attribs(attribs, nullptr);
  if (!context_) throw std::runtime_error("OSMesa: could not create a GL 3.3 core context");
  try {
    make_current();
  } catch (...) {
    api.destroy_context(static_cast<OSMesaContext>(context_));
    throw;
  }
}

OsmesaContext::~OsmesaContext() {
  const OsmesaApi& api = osmesa_api();
  api.make_current(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  api.destroy_context(static_cast<OSMesaContext>(context_));
}

void OsmesaContext::make_current() {
  const OsmesaApi& api = osmesa_api();
  if (!api.make_current(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed");
  load_gl(reinterpret_cast<GetProcAddress>(api.get_proc_address), "OSMesa");
}

}  // namespace platform

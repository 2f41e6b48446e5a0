#include "platform/egl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <stdexcept>
#include <string>

namespace platform {
namespace {

[[noreturn]] void fail(const std::string& what) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", static_cast<unsigned>(eglGetError()));
  throw std::runtime_error("EGL: " + what + " (error " + code + ")");
}

EGLDisplay surfaceless_display() {
  const auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display) fail("eglGetPlatformDisplayEXT is missing (no EGL_EXT_platform_base)");
  EGLDisplay d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (d == EGL_NO_DISPLAY) fail("no surfaceless Mesa display (EGL_MESA_platform_surfaceless)");
  return d;
}

}  // namespace

// The display is initialized once and stays so for the life of the process, as libOSMesa stays
// loaded: EGL displays are not reference counted (eglTerminate would end every context on it),
// and terminating unloads Mesa's driver and LLVM under objects its worker threads still own
// (LSan then reports them as leaks).
EglContext::EglContext(int /*width*/, int /*height*/) {
  EGLDisplay d = surfaceless_display();
  EGLint major = 0, minor = 0;
  if (!eglInitialize(d, &major, &minor)) fail("eglInitialize failed");
  display_ = d;
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                   EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                   EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(d, config_attribs, &config, 1, &count) || count < 1) {
    fail("no EGL config for desktop OpenGL");
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    fail("eglBindAPI(EGL_OPENGL_API) failed");
  }
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                    EGL_NONE};
  EGLContext ctx = eglCreateContext(d, config, EGL_NO_CONTEXT, context_attribs);
  if (ctx == EGL_NO_CONTEXT) {
    fail("could not create a GL 3.3 core context");
  }
  context_ = ctx;
  try {
    make_current();
  } catch (...) {
    eglDestroyContext(d, ctx);
    throw;
  }
}

EglContext::~EglContext() {
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
  eglReleaseThread();
}

void EglContext::make_current() {
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) fail("eglMakeCurrent failed");
  load_gl(reinterpret_cast<GetProcAddress>(eglGetProcAddress), "EGL");
}

}  // namespace platform

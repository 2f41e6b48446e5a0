// EGL offscreen context on Mesa's surfaceless platform: no display, no window, no pbuffer —
// the renderer draws into its own FBO. (OSMesa is gone from Mesa >= 25.1; EGL replaces it and
// also reaches a real GPU.)
#pragma once

#include "platform/offscreen_context.hpp"

namespace platform {

class EglContext final : public OffscreenContext {
 public:
  EglContext(int width, int height);  // throws std::runtime_error
  ~EglContext() override;
  void make_current() override;
  Backend backend() const override { return Backend::egl; }

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
};

}  // namespace platform

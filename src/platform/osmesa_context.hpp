// OSMesa offscreen context. libOSMesa is dlopened on first use, never linked: linking it pulls in
// LLVM and costs ~50 ms at every start of the (fast) calculator.
#pragma once

#include <vector>

#include "platform/offscreen_context.hpp"

namespace platform {

class OsmesaContext final : public OffscreenContext {
 public:
  OsmesaContext(int width, int height);  // throws std::runtime_error
  ~OsmesaContext() override;
  void make_current() override;
  Backend backend() const override { return Backend::osmesa; }

 private:
  void* context_ = nullptr;               // OSMesaContext
  std::vector<unsigned char> buffer_;     // OSMesa's own colour buffer (we draw into FBOs)
  int width_, height_;
};

}  // namespace platform

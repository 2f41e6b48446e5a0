#pragma once
// Whether two frames would draw the same pixels. The window re-renders its 3D view only when the
// frame changed: a still airplane on llvmpipe costs no CPU (the lecture laptop stays cool and
// quiet), and the panel, drawn every frame, stays responsive.
#include "render/frame.hpp"

namespace app {

bool same_frame(const render::FrameDesc& a, const render::FrameDesc& b);

}  // namespace app

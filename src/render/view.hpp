// A frame's camera as the renderer uses it: the orbit camera (Camera: yaw, pitch, distance, field
// of view) looking at the origin, z up, as a view-projection matrix and the eye's basis.
#pragma once

#include <glm/glm.hpp>

#include "render/frame.hpp"

namespace render {

struct View {
  glm::mat4 view_proj;
  glm::vec3 eye, right, up, forward;
  glm::vec2 viewport;  // the frame's size in pixels
};

View make_view(const FrameDesc& f);

// The eye under the ground plane: the grid is then in front of the body, not behind it.
bool below_ground(const View& v);

}  // namespace render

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

// Where an axis letter's centre sits, as pixels from its anchor (overlays.hpp's add_label): at
// `offset_px`, moved in as far as needed to keep the whole letter — the box of `letter_px` × 0.72 of
// it, the "y" descending to 0.95 of it below the centre, and the strokes' `stroke_px` — inside the frame.
// Why: an unnormalized matrix grows its axes out of the tile (slide 22), and a letter half off the
// frame cannot be read. An anchor behind the eye (or not finite) keeps `offset_px`.
glm::vec2 label_offset_in_frame(const View& v, glm::vec3 anchor, float letter_px, glm::vec2 offset_px, float stroke_px);

// The eye under the ground plane: the grid is then in front of the body, not behind it.
bool below_ground(const View& v);

}  // namespace render

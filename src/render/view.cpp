#include "render/view.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "render/scene_sizes.hpp"

namespace render {

View make_view(const FrameDesc& f) {
  const double pitch = glm::radians(std::clamp(f.camera.pitch_deg, -89.9, 89.9));
  const double yaw = glm::radians(f.camera.yaw_deg);
  const double distance = std::max(f.camera.distance, 1e-3);
  const glm::dvec3 eye = distance * glm::dvec3(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                                               std::sin(pitch));
  const glm::dmat4 view = glm::lookAt(eye, glm::dvec3(0.0), glm::dvec3(0, 0, 1));
  const double aspect = static_cast<double>(f.width) / f.height;
  const double fov = glm::radians(std::clamp(f.camera.fov_deg, 1.0, 170.0));
  // (the lens shift moves clip x, y by shift · w: the picture slides, the perspective stays)
  const glm::dmat4 shift = glm::translate(glm::dmat4(1.0), glm::dvec3(f.camera.shift, 0.0));
  const glm::dmat4 proj = shift * glm::perspective(fov, aspect, std::max(0.02, distance - 4.0), distance + 12.0);
  View v;
  v.view_proj = glm::mat4(proj * view);
  v.eye = glm::vec3(eye);
  v.forward = glm::vec3(glm::normalize(-eye));
  v.right = glm::vec3(glm::normalize(glm::cross(glm::dvec3(v.forward), glm::dvec3(0, 0, 1))));
  v.up = glm::cross(v.right, v.forward);
  v.viewport = glm::vec2(f.width, f.height);
  return v;
}

glm::vec2 label_offset_in_frame(const View& v, glm::vec3 anchor, float letter_px, glm::vec2 offset_px, float stroke_px) {
  const glm::vec4 clip = v.view_proj * glm::vec4(anchor, 1.0f);
  if (!(clip.w > 1e-3f)) return offset_px;  // (line.vert.glsl's near limit; NaN too)
  const glm::vec2 at = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * v.viewport;
  if (!std::isfinite(at.x) || !std::isfinite(at.y)) return offset_px;
  // The letter's reach from its centre (as screen_bounds.cpp's ScreenBox::label), and a pixel more.
  const float cap = 0.5f * 1.41421356f * stroke_px + 1.0f;
  const glm::vec2 below(0.36f * letter_px + cap, 0.95f * letter_px + cap);
  const glm::vec2 above(0.36f * letter_px + cap, 0.5f * letter_px + cap);
  glm::vec2 centre = at + offset_px;
  for (int k = 0; k < 2; ++k)  // (a frame too small for the letter: its low edge wins)
    centre[k] = std::max(std::min(centre[k], v.viewport[k] - above[k]), below[k]);
  return centre - at;
}

bool below_ground(const View& v) { return v.eye.z < sizes::kGroundZ; }

}  // namespace render

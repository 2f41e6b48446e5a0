#include "render/overlays.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace render::overlay {

glm::dmat3 axis_rotation(int axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  glm::dmat3 r(1.0);  // glm is column-major: r[col][row]
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  // Rotating in the (i, j) plane: e_i → c e_i + s e_j, e_j → -s e_i + c e_j.
  r[i][i] = c;
  r[i][j] = s;
  r[j][i] = -s;
  r[j][j] = c;
  return r;
}

std::array<RingPose, 3> gimbal_ring_poses(const GimbalRings& rings) {
  for (int k = 0; k < 3; ++k)
    if (rings.axes[k] < 0 || rings.axes[k] > 2)
      throw std::invalid_argument("gimbal rings: axis " + std::to_string(rings.axes[k]) + " is not 0, 1 or 2");
  if (rings.axes[0] == rings.axes[1] || rings.axes[1] == rings.axes[2])
    throw std::invalid_argument("gimbal rings: consecutive axes must differ");
  // Outer → inner order of (axis, angle). "Euler Angles" slide: three sequential rotations; a
  // physical gimbal realises R = R_outer · R_middle · R_inner, each ring carried by its parent.
  std::array<int, 3> order = rings.intrinsic ? std::array<int, 3>{0, 1, 2} : std::array<int, 3>{2, 1, 0};
  std::array<RingPose, 3> poses{};
  glm::dmat3 frame(1.0);
  for (int k = 0; k < 3; ++k) {
    const int axis = rings.axes[order[k]];
    const double angle = rings.angles_rad[order[k]];
    frame = frame * axis_rotation(axis, angle);
    poses[k] = {axis, angle, frame};
  }
  return poses;
}

bool rings_coplanar(const std::array<RingPose, 3>& poses, double tolerance_rad) {
  const auto axis_of = [](const RingPose& p) { return p.frame[p.axis]; };  // own rotation keeps it fixed
  const double c = std::abs(glm::dot(glm::normalize(axis_of(poses[0])), glm::normalize(axis_of(poses[2]))));
  return c >= std::cos(tolerance_rad);
}

glm::mat3 normal_matrix(const glm::dmat3& m) {
  glm::dmat3 cof(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1]));
  const double det = glm::dot(m[0], glm::cross(m[1], m[2]));
  double largest = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) largest = std::max(largest, std::abs(cof[c][r]));
  if (largest == 0.0 || !std::isfinite(largest)) return glm::mat3(0.0f);  // rank ≤ 1: the shader copes
  return glm::mat3(cof * ((det < 0.0 ? -1.0 : 1.0) / largest));
}

void add_label(LineBatch& batch, char letter, glm::vec3 anchor, float size_px, glm::vec4 color, glm::vec2 offset_px) {
  // Strokes in a unit box, x to the right, y up, centred at (0.5, 0.5).
  using P = glm::vec2;
  static const P kX[] = {{0, 0}, {1, 1}, {0, 1}, {1, 0}};
  static const P kY[] = {{0, 1}, {0.5f, 0.5f}, {1, 1}, {0.5f, 0.5f}, {0.5f, 0.5f}, {0.5f, 0}};
  static const P kZ[] = {{0, 1}, {1, 1}, {1, 1}, {0, 0}, {0, 0}, {1, 0}};
  static const P kSmallY[] = {{0, 1}, {0.5f, 0.3f}, {1, 1}, {0.25f, -0.45f}};  // a descender
  const P* strokes = nullptr;
  int count = 0;
  switch (letter) {
    case 'X': case 'x': strokes = kX; count = 4; break;
    case 'Y': strokes = kY; count = 6; break;
    case 'y': strokes = kSmallY; count = 4; break;
    case 'Z': case 'z': strokes = kZ; count = 6; break;
    default: return;
  }
  const float width = 0.72f * size_px;
  for (int k = 0; k + 1 < count; k += 2) {
    const P a = (strokes[k] - P(0.5f)) * P(width, size_px) + offset_px;
    const P b = (strokes[k + 1] - P(0.5f)) * P(width, size_px) + offset_px;
    batch.segment({anchor, a, color}, {anchor, b, color});
  }
}

void add_grid(LineBatch& batch, float height, float half_extent, float step, int major, glm::vec3 rgb) {
  const int n = static_cast<int>(std::round(half_extent / step));
  constexpr int kPieces = 24;  // each line in pieces so the fade follows the distance from the centre
  const auto alpha = [&](glm::vec2 p) {
    const float r = glm::length(p) / half_extent;
    return std::clamp(1.0f - r * r, 0.0f, 1.0f);
  };
  for (int i = -n; i <= n; ++i) {
    const float strength = (i % major == 0) ? 0.75f : 0.35f;
    for (int dir = 0; dir < 2; ++dir) {
      for (int k = 0; k < kPieces; ++k) {
        const float t0 = -half_extent + 2.0f * half_extent * k / kPieces;
        const float t1 = -half_extent + 2.0f * half_extent * (k + 1) / kPieces;
        const float c = static_cast<float>(i) * step;
        const glm::vec2 a = dir == 0 ? glm::vec2(c, t0) : glm::vec2(t0, c);
        const glm::vec2 b = dir == 0 ? glm::vec2(c, t1) : glm::vec2(t1, c);
        const float aa = strength * alpha(a), ab = strength * alpha(b);
        if (aa <= 0.0f && ab <= 0.0f) continue;
        batch.segment({{a, height}, {}, {rgb, aa}}, {{b, height}, {}, {rgb, ab}});
      }
    }
  }
}

}  // namespace render::overlay

// The geometry of the overlays, separate from the GL calls so it can be tested alone:
// gimbal ring poses, the normal matrix of a general linear map, grid and label strokes.
#pragma once

#include <glm/glm.hpp>

#include <array>

#include "render/frame.hpp"
#include "render/line_batch.hpp"

namespace render::overlay {

// Rotation by `angle` (radians) about coordinate axis 0 = x, 1 = y, 2 = z (right-hand rule).
glm::dmat3 axis_rotation(int axis, double angle);

// One gimbal ring: it turns about `axis` (in its parent's frame); `frame` maps ring coordinates
// to the world and already includes the ring's own rotation, so the ring's knob shows its angle.
struct RingPose {
  int axis;
  double angle;
  glm::dmat3 frame;
};

// Outer → inner. Intrinsic a0,a1,a2: outer = a0 (R = R_a0 R_a1 R_a2). Extrinsic a0,a1,a2
// (R = R_a2 R_a1 R_a0, a0 applied first about the fixed world axis): the outer ring is the last
// rotation a2 — the fixed world axis the last rotation turns about — and the inner ring is a0.
// Either way frame(inner) = R, the body's orientation. Throws std::invalid_argument for an axis
// outside 0..2 or two equal consecutive axes.
std::array<RingPose, 3> gimbal_ring_poses(const GimbalRings& rings);

// Outer and inner ring coplanar (their axes parallel within `tolerance_rad`): gimbal lock.
bool rings_coplanar(const std::array<RingPose, 3>& poses, double tolerance_rad = 1e-3);

// sign(det M) · cofactor(M), rescaled so its largest entry is 1. The cofactor matrix is
// det(M) · M^-T: the same direction as the inverse-transpose for normals, but defined for a
// singular M too. The sign keeps outward normals outward when M mirrors.
glm::mat3 normal_matrix(const glm::dmat3& m);

// Stroke glyphs for the axis labels 'X', 'Y', 'Z' (and lowercase 'x', 'y', 'z', drawn smaller
// by the caller): segments centred `offset_px` pixels from `anchor` (a world point), size_px tall.
void add_label(LineBatch& batch, char letter, glm::vec3 anchor, float size_px, glm::vec4 color,
               glm::vec2 offset_px = glm::vec2(0.0f));

// A square grid of lines in the plane z = height, from -half_extent to +half_extent, every `step`,
// fading out towards its edge; every `major`-th line is stronger.
void add_grid(LineBatch& batch, float height, float half_extent, float step, int major, glm::vec3 rgb);

}  // namespace render::overlay

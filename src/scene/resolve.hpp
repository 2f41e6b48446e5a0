#pragma once
// Resolving a scene: everything the renderer needs that is mathematics rather than drawing — the body's 3×3
// linear map, the ghosts' maps, the trails in world coordinates and the gimbal rings' sequence and angles.
// (render/frame_from_scene turns this into a render::FrameDesc; the scene layer knows no GL.)
#include <optional>
#include <vector>

#include "orient/types.hpp"
#include "scene/scene.hpp"

namespace scene {

struct GimbalState {
  orient::EulerSequence sequence;
  orient::Vec3<double> angles;  // radians, in the sequence's order
};

struct Resolved {
  // The body's linear map (columns = images of the body axes). A rotation for an orientation; for matrix-lerp
  // (slide "Interpolating Rotations": "NO!") or an unnormalized integration it is not one — drawn as it is.
  orient::Mat3<double> body;
  bool body_is_rotation = true;  // ‖BᵀB − I‖ ≤ 1e-6 and det > 0
  std::vector<orient::Mat3<double>> ghosts;
  std::vector<std::vector<orient::Vec3<double>>> trails;  // world coordinates, one polyline per trail point
  std::optional<GimbalState> gimbal;                      // when the rings are shown
};

// Throws orient::InvalidRotation (e.g. nlerp through zero with shortest = false) — the scene parser has already
// rejected every invalid orientation.
Resolved resolve(const Scene& s);

// The body's map at the point `fraction` ∈ [0, 1] of its motion: the interpolation at t = fraction, or the
// integration after round(fraction · steps) steps. An Orientation does not move.
orient::Mat3<double> body_matrix_at(const Body& body, double fraction);
orient::Mat3<double> body_matrix(const Body& body);  // at the scene's own t / steps

// Frame i of n (n ≥ 2) of `orientlab render --frames n`: the scene with t = i/(n−1), or with
// round(i/(n−1) · steps) steps. A scene whose body does not move is returned unchanged.
Scene frame_of(const Scene& s, int i, int n);

// The sequence the gimbal rings show: overlays.gimbal_rings.sequence, else the body's own Euler sequence
// (euler-SEQ orientation, euler-lerp, euler-SEQ integration), else ZYX.
orient::EulerSequence gimbal_sequence(const Scene& s);

}  // namespace scene

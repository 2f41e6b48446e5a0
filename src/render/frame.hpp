// What one frame shows: the description the scene state fills and the renderer draws.
//
// Conventions (shared by the renderer, the scene files and the tests):
//   * World: right-handed, +Z is up; the ground grid lies below the body in a plane z = const.
//   * Body (the airplane): x = nose (forward), y = left wing (port), z = up (the fin), so with the
//     body matrix R a body vector v appears in the world as R·v (the columns of R are the body axes).
//     Euler ZYX intrinsic then reads yaw (about z, positive turns the nose left), pitch (about the
//     new y, positive lowers the nose — right-hand rule about the left wing), roll (about the new x,
//     positive lifts the left wing).
//   * Camera: an orbit camera looking at the origin with world up +Z. The eye is at
//       distance · (cos pitch · cos yaw, cos pitch · sin yaw, sin pitch),
//     i.e. yaw = 0 looks from +X towards the origin, yaw = -90° looks from -Y (then +X is to the
//     right of the picture and +Z up), pitch > 0 looks down from above. Pitch is clamped to ±89.9°.
//   * Angles in degrees for the camera (a viewer's quantity), radians for the gimbal angles (the
//     math layer's unit).
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <optional>
#include <vector>

namespace render {

class Mesh;

struct Camera {
  double yaw_deg = -60.0;
  double pitch_deg = 20.0;
  double distance = 6.5;
  double fov_deg = 35.0;  // vertical field of view
  // A lens shift: the picture moved by this share of its half width and half height (x right, y
  // up), the perspective unchanged — a small multiple centres what it shows when that is not
  // centred on the origin. Zero: the origin at the frame's centre.
  glm::dvec2 shift{0.0, 0.0};
  bool operator==(const Camera&) const = default;
};

// Three nested gimbal rings for an Euler sequence. axes[i] ∈ {0,1,2} (x,y,z) is the axis of the
// i-th rotation, angles_rad[i] its angle, in the sequence's order. Intrinsic: R = R_a0 · R_a1 · R_a2
// — the outer ring turns about a0. Extrinsic: R = R_a2 · R_a1 · R_a0 — the same gimbal read
// backwards: the LAST rotation (a2) is the outer ring. Each ring lies in the plane perpendicular
// to its axis and is drawn in its axis colour, with a knob showing its own angle; `locked`
// (outer ring ∥ inner ring: gimbal lock) draws those two in the highlight colour.
struct GimbalRings {
  std::array<int, 3> axes{2, 1, 0};
  bool intrinsic = true;
  std::array<double, 3> angles_rad{0.0, 0.0, 0.0};
  bool locked = false;
};

// A polyline in world coordinates, e.g. the path of the nose tip on its sphere.
struct Trail {
  glm::vec4 color{0.85f, 0.25f, 0.55f, 1.0f};
  std::vector<glm::dvec3> points;
  float width_px = 4.0f;  // before FrameDesc::ui_scale
};

// A translucent copy of the mesh under another body matrix (e.g. an interpolation key), drawn in
// the frame's backdrop: behind the body, its axes and the trails, whatever their depth (onion skins).
struct Ghost {
  glm::dmat3 body{1.0};
  glm::vec3 color{0.35f, 0.55f, 0.95f};  // tint mixed into the mesh's own colours
  float alpha = 0.35f;
  bool operator==(const Ghost&) const = default;
};

struct FrameDesc {
  int width = 512, height = 512;
  glm::vec4 background{0.96f, 0.96f, 0.95f, 1.0f};
  Camera camera;
  // The body's linear map, NOT necessarily a rotation (matrix lerp squashes, unnormalized
  // integration shears): drawn as is, normals by the cofactor matrix, mirrored or singular maps ok.
  glm::dmat3 body{1.0};
  const Mesh* mesh = nullptr;  // nullptr: the built-in airplane
  bool grid = true, world_axes = true, body_axes = true;
  std::optional<GimbalRings> gimbal;
  std::vector<Trail> trails;
  std::vector<Ghost> ghosts;
  int msaa_samples = 4;   // clamped to GL_MAX_SAMPLES; 0 or 1 = no multisampling
  float ui_scale = 1.0f;  // scales line widths and labels (high-DPI screens, projectors)
};

}  // namespace render

#pragma once
// The scene state shared by the window, `orientlab render`, the golden tests and screenshots: what is drawn
// (mesh, overlays), from where (camera, size) and the body's transform (one orientation, an interpolation
// between two, or an integration run). Its JSON form is in scene/json.hpp; docs/scene-format.md documents
// every key and default. Plain data: resolving it into the body's 3×3 map is scene/resolve.hpp.
#include <array>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace scene {

using Vec3 = std::array<double, 3>;

// An orientation exactly as written, with the calculator's REP names (`orientlab convert --from REP`):
// quat (w x y z), quat-xyzw, matrix (9 numbers, row-major), axis-angle (ax ay az angle), rotvec (axis × angle),
// euler-SEQ (three angles; upper-case SEQ intrinsic, lower-case extrinsic). Kept as typed — not converted —
// so a file round-trips exactly and Euler angles at gimbal lock stay what the author wrote.
struct Orientation {
  std::string rep = "quat";
  std::vector<double> value{1, 0, 0, 0};
  bool degrees = true;  // angles (euler, axis-angle, rotvec length) in degrees
  bool operator==(const Orientation&) const = default;
};

// The body is the interpolation between two keys at parameter t (slide "Interpolating Rotations").
struct Interpolation {
  Orientation from;
  Orientation to;
  std::string method = "slerp";  // slerp | nlerp | lerp | matrix-lerp | euler-lerp
  double t = 0.5;                // in [0, 1]
  bool shortest = true;          // slerp / nlerp / lerp: flip the second key onto the shorter arc
  std::string seq = "ZYX";       // euler-lerp: the sequence whose canonical angles are lerped
  bool operator==(const Interpolation&) const = default;
};

// The body is the raw state after `steps` explicit first-order steps of constant ω from the identity —
// the same run as `orientlab integrate`. Unnormalized matrix steps leave the rotations: the mesh shears.
struct Integration {
  std::string rep = "matrix";  // matrix | quat | euler-SEQ
  Vec3 omega{0, 0, 90};        // angular velocity, deg/s (rad/s with degrees = false)
  bool degrees = true;
  double dt = 0.05;
  int steps = 20;
  bool renormalize = false;
  std::string frame = "world";  // world | body: the frame ω is given in
  bool operator==(const Integration&) const = default;
};

using Body = std::variant<Orientation, Interpolation, Integration>;

// An orbit camera looking at the origin (render/frame.hpp). World frame: right-handed, z up. The eye sits at
// distance · (cos pitch · cos yaw, cos pitch · sin yaw, sin pitch): yaw = 0 looks from +x, yaw = −90° from −y.
struct Camera {
  double yaw = -60;      // degrees
  double pitch = 20;     // degrees above the xy plane (looking down)
  double distance = 6.5; // from the origin; the mesh fits the unit sphere, the world axes reach 1.8 and the
                         // rings 1.62: from 6.5 (fov 35°) they and their labels stay inside the frame
  double fov = 35;       // vertical field of view, degrees
  bool operator==(const Camera&) const = default;
};

struct GimbalRings {
  bool show = false;
  std::string sequence;  // empty: the body's own Euler sequence if it has one, else ZYX
  bool operator==(const GimbalRings&) const = default;
};

struct Overlays {
  bool grid = true;
  bool world_axes = true;
  bool body_axes = true;
  GimbalRings gimbal_rings;
  bool ui_panel = false;  // the window's ImGui panel drawn into the frame (the app's offscreen panel)
  bool operator==(const Overlays&) const = default;
};

// Translucent copies of the mesh.
struct Ghosts {
  std::vector<Orientation> orientations;  // at these orientations
  std::vector<double> t;                  // at these points of the interpolation / integration run (0..1)
  bool keys = false;                      // at the interpolation's two keys
  double opacity = 0.3;
  bool operator==(const Ghosts&) const = default;
};

// Paths of body-fixed points over the whole interpolation (t: 0 → 1) or integration run (every step).
struct Trails {
  std::vector<Vec3> points;  // in body coordinates, e.g. the nose tip [1, 0, 0]
  int samples = 64;          // points per path for an interpolation (integration: one per step, at most this)
  bool operator==(const Trails&) const = default;
};

// A step of the demo's lecture mode (docs/demo-and-lecture.md): the window's frame
// at that slide — its view's tiles, the caption band and (with "ui_panel") the panel — drawn by the
// demo's own code offscreen. The slide sets the body, so a scene with one has no body keys.
struct LectureStep {
  int slide = 1;                // 1-based, as the window's --slide
  std::optional<double> time;   // seconds into the step (default: the slide's own figure moment)
  bool drawer = false;          // lecture mode's panel drawer open (with "ui_panel")
  std::optional<int> enlarged;  // a tile enlarged to the whole view (E): its index, −1 all tiles; none: as the step opens
  bool view_only = false;       // the 3D view alone, as Shift+S saves it: the tiles, none of the text over them
  bool operator==(const LectureStep&) const = default;
};

struct Scene {
  int width = 640;
  int height = 480;
  Vec3 background{0.96, 0.96, 0.95};  // RGB in [0, 1]: a light grey that reads well on projectors
  int msaa = 4;                    // samples; the renderer clamps to GL_MAX_SAMPLES
  // Line widths and axis letters scaled by this (render::FrameDesc::ui_scale): the window's UI scale
  // times the display's, so a screenshot's scene renders offscreen as the window drew it.
  double line_scale = 1.0;
  std::string mesh = "airplane";   // "airplane" (built in) or an OBJ file (relative to the scene file)
  Camera camera;
  Body body;  // JSON: exactly one of "orientation" (default: identity), "interpolation", "integration"
  Overlays overlays;
  Ghosts ghosts;
  Trails trails;
  std::optional<LectureStep> lecture;
  bool operator==(const Scene&) const = default;
};

inline constexpr const char* kBuiltinAirplane = "airplane";

}  // namespace scene

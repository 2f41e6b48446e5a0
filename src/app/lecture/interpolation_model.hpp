#pragma once
// The interpolation race (slides "Interpolating Rotations" and "Quaternion
// Interpolations"): four ways from key A to key B, computed for the same t.
//   matrix lerp   (1 − t) M_A + t M_B            — the slide's "NO!": not a rotation (squashes)
//   Euler lerp    angles (1 − t) a_A + t a_B     — in the chosen sequence; wraps the long way
//   NLERP         ((1 − t) q_A + t q_B) / ‖…‖    — a rotation, but faster in the middle
//   SLERP         w_A q_A + w_B q_B              — the great arc at constant angular speed
// More than two keys: piecewise SLERP vs SQUAD (below).
// Pure logic (no GL, no ImGui): unit-tested in tests/app/lecture_views_test.cpp.
#include <array>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "orient/types.hpp"

namespace app::lecture {

enum class Method { MatrixLerp = 0, EulerLerp = 1, Nlerp = 2, Slerp = 3 };
inline constexpr std::array<Method, 4> kMethods{Method::MatrixLerp, Method::EulerLerp, Method::Nlerp, Method::Slerp};
const char* method_name(Method m);  // "matrix lerp", "Euler lerp", "NLERP", "SLERP"

struct InterpolationKeys {
  orient::Quat<double> a{1, 0, 0, 0}, b{1, 0, 0, 0};
  orient::EulerSequence seq{};  // for the Euler lerp (ZYX intrinsic by default)
  // Slide "Quaternion Negation": q_B and −q_B are the same rotation. Shortest: the quaternion
  // methods use the sign with q_A·q_B ≥ 0 (the short arc); otherwise the other one — the
  // long way round (the rotation turns by 360° − θ the other way).
  bool shortest = true;
};

// q_B with the sign the quaternion methods use (see `shortest`).
orient::Quat<double> quat_b_used(const InterpolationKeys& k);
// The rotation angle from A to B along the quaternion methods' arc (radians; > π the long way).
double arc_angle(const InterpolationKeys& k);

// The 3×3 each method gives at t — drawn as is (matrix lerp's is not a rotation).
orient::Mat3<double> body_at(Method m, const InterpolationKeys& k, double t);
// The rotation each method gives at t (matrix lerp: the nearest rotation to its matrix).
orient::Quat<double> rotation_at(Method m, const InterpolationKeys& k, double t);

// det and ‖MᵀM − I‖ of a method's matrix at t: how far from a rotation it is (0 and 1 for one).
struct Squash {
  double det = 1, orthonormality_error = 0;
};
Squash squash_at(Method m, const InterpolationKeys& k, double t);

// Angular speed (degrees per unit t) sampled at `samples` evenly spaced t, with its extremes.
struct SpeedCurve {
  std::vector<float> deg_per_t;
  double min = 0, max = 0, mean = 0;
  double ratio = 1;          // max / min (∞ if min is 0)
  double max_deviation = 0;  // max |speed/mean − 1|
};
SpeedCurve speed_curve(Method m, const InterpolationKeys& k, int samples = 101);

// The nose tip's path (body · nose) for t in [0, t_end], `samples` points over the whole [0, 1].
std::vector<glm::dvec3> nose_path(Method m, const InterpolationKeys& k, double t_end, int samples,
                                  const glm::dvec3& nose);

// Slide "Quaternion Interpolations": q_A and q_B span a plane of the 4D space, and LERP, NLERP and
// SLERP between them all stay in it. In that plane's coordinates q_A = (1, 0) and q_B (the sign the
// race uses) = (cos θ, sin θ) on the unit circle, θ = arccos(q_A·q_B): SLERP's points at t = i/(n − 1)
// on the great arc, LERP's on the chord, NLERP's those of LERP pushed out onto the circle.
struct ArcPlane {
  double theta = 0;  // radians, the angle between q_A and q_B in 4D (half the rotation's angle)
  std::vector<glm::dvec2> slerp, lerp, nlerp;  // at t = i / (n − 1)
  glm::dvec2 slerp_now{1, 0}, nlerp_now{1, 0};  // at t_now
};
ArcPlane arc_plane(const InterpolationKeys& k, double t_now, int n = 11);

// Key presets a lecturer picks from (each a lesson).
struct KeyPreset {
  const char* name;
  orient::Quat<double> a, b;
};
const std::vector<KeyPreset>& key_presets();

// More than two keys: piecewise SLERP against SQUAD (orient/interpolate.hpp)
// through keys q_0 … q_{n−1}, each segment an equal share of t ∈ [0, 1]. Piecewise SLERP's angular
// velocity jumps at every interior key; SQUAD's is continuous there (C¹).
enum class SplineMethod { PiecewiseSlerp = 0, Squad = 1 };
inline constexpr std::array<SplineMethod, 2> kSplineMethods{SplineMethod::PiecewiseSlerp, SplineMethod::Squad};
const char* spline_name(SplineMethod m);  // "piecewise SLERP", "SQUAD"
orient::Quat<double> spline_at(SplineMethod m, const std::vector<orient::Quat<double>>& keys, double t);
SpeedCurve spline_speed_curve(SplineMethod m, const std::vector<orient::Quat<double>>& keys, int samples = 200);
// At each interior key, |ω(t⁺) − ω(t⁻)| / the mean angular speed: 0 for a C¹ path.
std::vector<double> velocity_jumps(SplineMethod m, const std::vector<orient::Quat<double>>& keys);
std::vector<glm::dvec3> spline_nose_path(SplineMethod m, const std::vector<orient::Quat<double>>& keys, double t_end,
                                         int samples, const glm::dvec3& nose);
struct ChainPreset {
  const char* name;
  std::vector<orient::Quat<double>> keys;
};
const std::vector<ChainPreset>& chain_presets();

}  // namespace app::lecture

#pragma once
// Axis-angle and rotation vectors ↔ quaternions (slides "Axis-Angle Representation" and
// "Unit Quaternions as Rotations": q = (cos θ/2, sin θ/2 r)).
#include <cmath>

#include "orient/quaternion.hpp"
#include "orient/scalar.hpp"
#include "orient/types.hpp"

namespace orient {

// Slide "Unit Quaternions as Rotations": q = (cos θ/2, sin θ/2 r̂). The axis need not be unit
// (it is normalized); a zero axis is the identity if θ = 0 and an InvalidRotation otherwise.
// Any angle is accepted. Returns the canonical quaternion (w ≥ 0). sin_cos maps an angle to its
// SinCos: radians by default; the calculator's --degrees passes sin_cos_degrees (degrees.hpp).
template <class T, class SinCosOf = SinCosRadians>
inline Quat<T> quat_from_axis_angle(const AxisAngle<T>& aa, SinCosOf sin_cos = {}) {
  using std::isfinite;
  const T len = detail::length3(aa.axis);
  if (!isfinite(len) || !isfinite(aa.angle)) throw InvalidRotation("non-finite axis-angle");
  if (len == T(0)) {
    if (aa.angle == T(0)) return identity_quat<T>();
    throw InvalidRotation("zero-length rotation axis with a non-zero angle");
  }
  const SinCos<T> h = sin_cos(aa.angle * T(0.5));
  const T s = h.sin / len;
  return canonical(Quat<T>{h.cos, s * aa.axis.x, s * aa.axis.y, s * aa.axis.z});
}

// Quaternion → axis-angle with θ ∈ [0, π]. θ = 2·atan2(‖v‖, |w|) is accurate everywhere, unlike
// 2·acos(w): acos has infinite slope at w = 1, so one rounding of w costs ~1e-8 rad near θ = 0. Identity → axis (1, 0, 0), angle 0. q need not be unit.
template <class T>
inline AxisAngle<T> axis_angle_from_quat(const Quat<T>& q_in) {
  using std::atan2;
  const Quat<T> q = canonical(normalized(q_in));
  const Vec3<T> v = vector_part(q);
  const T s = detail::length3(v);
  if (s == T(0)) return {Vec3<T>(T(1), T(0), T(0)), T(0)};
  return {v / s, T(2) * atan2(s, q.w)};
}

// Rotation vector θ r̂ (length θ ∈ [0, π]); 0 for the identity. θ/‖v‖ is formed directly from
// atan2, which stays accurate as θ → 0 (no 0/0, no cancellation).
template <class T>
inline Vec3<T> rotvec_from_quat(const Quat<T>& q_in) {
  using std::atan2;
  const Quat<T> q = canonical(normalized(q_in));
  const Vec3<T> v = vector_part(q);
  const T s = detail::length3(v);
  if (s == T(0)) return Vec3<T>(T(0));
  const T k = T(2) * atan2(s, q.w) / s;
  return Vec3<T>(k * v.x, k * v.y, k * v.z);
}

// Rotation vector → quaternion: q = (cos θ/2, (sin(θ/2)/θ) r), θ = ‖r‖. Below θ = 1e-6 the factor
// sin(θ/2)/θ comes from its Taylor series ½ − θ²/48 (error < 1e-26), so θ = 0 is exact.
template <class T>
inline Quat<T> quat_from_rotvec(const Vec3<T>& r) {
  using std::cos;
  using std::isfinite;
  using std::sin;
  const T theta = detail::length3(r);
  if (!isfinite(theta)) throw InvalidRotation("non-finite rotation vector");
  const T k = theta < T(1e-6) ? T(0.5) - theta * theta / T(48) : sin(theta * T(0.5)) / theta;
  return canonical(Quat<T>{cos(theta * T(0.5)), k * r.x, k * r.y, k * r.z});
}

}  // namespace orient

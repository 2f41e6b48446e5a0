#pragma once
// The rotation taking direction v to direction w (slide "Axis-Angle Representation"):
//   r = v̂ × ŵ,  θ = arccos(v̂ · ŵ)
// made robust:
//   * θ = atan2(‖v̂ × ŵ‖, v̂ · ŵ): arccos loses ~1e-8 rad for nearly parallel vectors;
//   * v̂ × ŵ computed as v̂ × (ŵ − v̂) (or v̂ × (ŵ + v̂) when v̂ · ŵ < 0): the same vector, but the
//     difference (sum) of nearly (anti)parallel unit vectors is exact (Sterbenz), so the axis keeps
//     full relative accuracy where the plain cross product would be mostly rounding noise;
//   * parallel, or within 64 ulps of it (‖v̂ × ŵ‖ ≤ 64 ε) → the identity (axis (1,0,0), angle 0),
//     since v̂ × ŵ = 0 has no direction (and within rounding of it, only noise's direction);
//   * antiparallel, or within 64 ulps of it (‖v̂ × ŵ‖ ≤ 64 ε) → θ = π about the documented
//     perpendicular axis: v̂ × e normalized, e the coordinate axis of v̂'s smallest |component|
//     (x before y before z on ties), its sign then made canonical (first non-zero component > 0);
//   * inputs of any non-zero length (normalized); zero or non-finite → InvalidRotation.
#include <cmath>
#include <limits>

#include "orient/axis_angle.hpp"
#include "orient/quaternion.hpp"
#include "orient/scalar.hpp"
#include "orient/types.hpp"

namespace orient {

namespace detail {
// A unit vector perpendicular to unit u: u × e, with e the basis axis of u's smallest component.
template <class T>
inline Vec3<T> any_perpendicular(const Vec3<T>& u) {
  using std::abs;
  const T ax = abs(u.x), ay = abs(u.y), az = abs(u.z);
  const Vec3<T> e = ax <= ay && ax <= az ? Vec3<T>(T(1), T(0), T(0))
                                         : (ay <= az ? Vec3<T>(T(0), T(1), T(0)) : Vec3<T>(T(0), T(0), T(1)));
  const Vec3<T> p = cross3(u, e);
  return p / length3(p);
}
}  // namespace detail

template <class T>
struct Between {
  AxisAngle<T> rotation;      // canonical: angle in [0, π]
  Quat<T> quat;               // the same rotation, canonical
  bool antiparallel = false;  // θ = π about the documented perpendicular axis (not unique)
};

template <class T>
inline Between<T> between(const Vec3<T>& v, const Vec3<T>& w) {
  using std::atan2;
  using std::isfinite;
  const T lv = detail::length3(v), lw = detail::length3(w);
  if (!isfinite(lv) || !isfinite(lw)) throw InvalidRotation("rotation_between: non-finite vector");
  if (lv == T(0) || lw == T(0)) throw InvalidRotation("rotation_between: zero-length vector has no direction");
  const Vec3<T> vh = v / lv, wh = w / lw;
  const T c = detail::dot3(vh, wh);
  const Vec3<T> sum = wh + vh, diff = wh - vh;
  const Vec3<T> r = detail::cross3(vh, c < T(0) ? sum : diff);
  const T s = detail::length3(r);
  const T tiny = T(64) * std::numeric_limits<T>::epsilon();
  if (s <= tiny && c < T(0)) {
    // Canonical for θ = π (as the canonical quaternion (0, axis)): first non-zero component > 0.
    Vec3<T> axis = detail::any_perpendicular(vh);
    if (axis.x < T(0) || (axis.x == T(0) && (axis.y < T(0) || (axis.y == T(0) && axis.z < T(0))))) axis = -axis;
    return {{axis, kPi<T>}, {T(0), axis.x, axis.y, axis.z}, true};
  }
  if (s <= tiny) return {{Vec3<T>(T(1), T(0), T(0)), T(0)}, identity_quat<T>(), false};
  // Half-angle from the same vectors: cos θ/2 = ‖ŵ + v̂‖/2, sin θ/2 = ‖ŵ − v̂‖/2 (unit v̂, ŵ), each
  // accurate to a few ulps at every angle (1 ± cos θ would cancel), and exactly equal at 90°.
  const Vec3<T> axis = r / s;
  const T half_cos = detail::length3(sum) * T(0.5), half_sin = detail::length3(diff) * T(0.5);
  return {{axis, atan2(s, c)}, {half_cos, half_sin * axis.x, half_sin * axis.y, half_sin * axis.z}, false};
}

template <class T>
inline AxisAngle<T> rotation_between(const Vec3<T>& v, const Vec3<T>& w) {
  return between(v, w).rotation;
}

// The same rotation as a canonical unit quaternion.
template <class T>
inline Quat<T> quat_rotation_between(const Vec3<T>& v, const Vec3<T>& w) {
  return between(v, w).quat;
}

}  // namespace orient

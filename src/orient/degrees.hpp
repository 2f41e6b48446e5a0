#pragma once
// Rotations from angles given in DEGREES, exact where the true answer is representable.
// Why: a lecturer types `--degrees 0 0 1 90` and expects the slide's (√2/2, 0, 0, √2/2), and an
// Euler matrix for 90° expects exact zeros. Going through radians cannot give that: π/4 is not a
// double, sin(fl(π/4)) rounds to 0.70710678118654746 while cos(fl(π/4)) rounds to ...757, and
// cos(fl(π/2)) = 6.1e-17. Reducing the argument exactly in degrees first (fmod and the quadrant
// shifts are exact in floating point) gives exact 0, ±1, ±1/2 and √2/2 at multiples of 30° and
// 45°, and the usual ~1 ulp elsewhere.
// The formulas are not repeated here: q = (cos θ/2, sin θ/2 r̂) is axis_angle.hpp's
// quat_from_axis_angle (slide "Unit Quaternions as Rotations") and the Euler products are
// euler.hpp's matrix_from_euler / quat_from_euler (slide "Euler Angles"; each convention's product
// order is written once, there), called with sin_cos_degrees in place of the radian sine and
// cosine. Only Rodrigues' matrix is here (the radian path goes through the quaternion). Double
// only: these are input conversions.
#include <cmath>

#include "orient/axis_angle.hpp"
#include "orient/euler.hpp"
#include "orient/quaternion.hpp"
#include "orient/types.hpp"

namespace orient {

// sin and cos of an angle in degrees.
inline SinCos<double> sin_cos_degrees(double degrees) {
  double r = std::fmod(degrees, 360.0);  // exact
  if (r > 180) r -= 360;                 // exact (Sterbenz), r ∈ [−180, 180]
  else if (r < -180) r += 360;
  const int quadrant = static_cast<int>(std::nearbyint(r / 90));  // −2 … 2
  const double t = r - 90.0 * quadrant;                           // exact, t ∈ [−45, 45]
  const double sign = t < 0 ? -1.0 : 1.0;
  double s, c;
  if (std::abs(t) == 45) {
    s = sign * std::sqrt(0.5), c = std::sqrt(0.5);
  } else if (std::abs(t) == 30) {
    s = sign * 0.5, c = std::sqrt(3.0) * 0.5;
  } else {
    const double x = t / 180 * 3.141592653589793238462643383279502884;
    s = std::sin(x), c = std::cos(x);
  }
  switch (quadrant & 3) {  // rotate (s, c) by quadrant · 90°
    case 1: return {c, -s};
    case 2: return {-s, -c};
    case 3: return {-c, s};
    default: return {s, c};
  }
}

// quat_from_axis_angle with θ in degrees; the axis need not be unit. Canonical (w ≥ 0).
inline Quat<double> quat_from_axis_angle_degrees(const Vec3<double>& axis, double degrees) {
  return quat_from_axis_angle(AxisAngle<double>{axis, degrees}, [](double d) { return sin_cos_degrees(d); });
}

// Rodrigues' formula R = c I + s [r̂]× + (1 − c) r̂ r̂ᵀ with the full angle's c, s in degrees:
// exact for quarter and half turns about the coordinate axes.
inline Mat3<double> matrix_from_axis_angle_degrees(const Vec3<double>& axis, double degrees) {
  const double len = std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
  if (!std::isfinite(len) || !std::isfinite(degrees)) throw InvalidRotation("non-finite axis-angle");
  if (len == 0) {
    if (degrees == 0) return Mat3<double>(1.0);
    throw InvalidRotation("zero-length rotation axis with a non-zero angle");
  }
  const Vec3<double> r = axis / len;
  const SinCos a = sin_cos_degrees(degrees);
  const double c = a.cos, s = a.sin, v = 1 - c;
  Mat3<double> m;  // m[column][row]
  m[0][0] = c + v * r.x * r.x, m[1][0] = v * r.x * r.y - s * r.z, m[2][0] = v * r.x * r.z + s * r.y;
  m[0][1] = v * r.y * r.x + s * r.z, m[1][1] = c + v * r.y * r.y, m[2][1] = v * r.y * r.z - s * r.x;
  m[0][2] = v * r.z * r.x - s * r.y, m[1][2] = v * r.z * r.y + s * r.x, m[2][2] = c + v * r.z * r.z;
  return m;
}

// matrix_from_euler / quat_from_euler with the angles in degrees.
inline Mat3<double> matrix_from_euler_degrees(const Euler<double>& e) {
  return matrix_from_euler(e, [](double degrees) { return sin_cos_degrees(degrees); });
}

inline Quat<double> quat_from_euler_degrees(const Euler<double>& e) {
  return quat_from_euler(e, [](double degrees) { return sin_cos_degrees(degrees); });
}

}  // namespace orient

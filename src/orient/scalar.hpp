#pragma once
// Scalar helpers shared by the templated code. The math functions are called unqualified after
// `using std::sqrt;` etc., so that std:: is used for double and orient::Counted's own overloads
// (found by argument-dependent lookup) are used when counting operations (op_count.hpp).
#include <algorithm>
#include <cmath>

#include "orient/types.hpp"

namespace orient {

template <class T>
inline const T kPi = T(3.141592653589793238462643383279502884);

// sin and cos of one angle. The rotations built from angles (elementary rotations, q = (cos θ/2,
// sin θ/2 r̂)) take a callable angle → SinCos, so the same formula serves radians (SinCosRadians,
// the default) and the calculator's exact degrees (degrees.hpp, sin_cos_degrees).
template <class T = double>
struct SinCos {
  T sin, cos;
};

struct SinCosRadians {
  template <class T>
  SinCos<T> operator()(T a) const {
    using std::cos;
    using std::sin;
    return {sin(a), cos(a)};
  }
};

namespace detail {

using std::abs;
using std::atan2;
using std::cos;
using std::sin;
using std::sqrt;

// Plain (not glm::) dot and cross products: glm's static_assert(is_iec559) would reject a counting
// scalar, and these spell out exactly the multiplications and additions being counted.
template <class T>
inline T dot3(const Vec3<T>& a, const Vec3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

template <class T>
inline Vec3<T> cross3(const Vec3<T>& a, const Vec3<T>& b) {
  return Vec3<T>(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

// ‖a‖, rescaled when the squares would underflow (components below ~1e-154, e.g. the vector part
// of a quaternion for a 1e-200 rad turn) or overflow; one well-predicted branch otherwise.
template <class T>
inline T length3(const Vec3<T>& a) {
  const T s2 = dot3(a, a);
  if (s2 > T(1e-290) && s2 < T(1e290)) return sqrt(s2);
  const T m = std::max({abs(a.x), abs(a.y), abs(a.z)});
  if (!(m > T(0)) || m - m != T(0)) return sqrt(s2);  // zero, NaN or infinity: nothing to rescale
  const Vec3<T> b(a.x / m, a.y / m, a.z / m);
  return m * sqrt(dot3(b, b));
}

// |magnitude| with the sign of s, +|magnitude| for s = ±0 (x + 0 is +0 for x = −0): a sign bit
// copied, no branch.
template <class T>
inline T sign_of(T s, T magnitude) {
  using std::copysign;
  return copysign(magnitude, s + T(0));
}

// Wrap an angle into [-pi, pi] (one step is enough for sums/differences of values in [-pi, pi]).
template <class T>
inline T wrap_pi(T a) {
  if (a < -kPi<T>) a = a + T(2) * kPi<T>;
  if (a > kPi<T>) a = a - T(2) * kPi<T>;
  return a;
}

// Number of a scalar as a double, for error messages (Counted converts explicitly).
inline double as_double(double v) { return v; }

}  // namespace detail
}  // namespace orient

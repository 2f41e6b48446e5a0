#pragma once
// Quaternion ↔ rotation matrix (slide "Quaternion to Rotational Matrix" and the fast way back the
// slide points to).
#include <cmath>

#include "orient/quaternion.hpp"
#include "orient/scalar.hpp"
#include "orient/types.hpp"

namespace orient {

// Slide "Quaternion to Rotational Matrix" (q unit), rows as printed on the slide:
//   ( 1−2y²−2z²   2xy−2wz    2xz+2wy  )
//   ( 2xy+2wz    1−2x²−2z²   2yz−2wx  )
//   ( 2xz−2wy    2yz+2wx    1−2x²−2y² )
// Mat3 is column-major, so entry (row r, column c) is m[c][r].
template <class T>
inline Mat3<T> matrix_from_quat(const Quat<T>& q) {
  const T x2 = q.x + q.x, y2 = q.y + q.y, z2 = q.z + q.z;
  const T xx = q.x * x2, yy = q.y * y2, zz = q.z * z2;
  const T xy = q.x * y2, xz = q.x * z2, yz = q.y * z2;
  const T wx = q.w * x2, wy = q.w * y2, wz = q.w * z2;
  Mat3<T> m(T(0));
  m[0][0] = T(1) - yy - zz; m[1][0] = xy - wz;        m[2][0] = xz + wy;
  m[0][1] = xy + wz;        m[1][1] = T(1) - xx - zz; m[2][1] = yz - wx;
  m[0][2] = xz - wy;        m[1][2] = yz + wx;        m[2][2] = T(1) - xx - yy;
  return m;
}

// Matrix → quaternion by Shepperd's method: of the four candidates 4w², 4x², 4y², 4z² (each a
// sum of diagonal entries), take the square root of the largest — it is ≥ 1 so nothing cancels
// catastrophically — and get the other three components from off-diagonal sums/differences.
// The naive w = ½√(1 + trace) alone loses all accuracy near 180° turns (w → 0).
// Returns the canonical (w ≥ 0), normalized quaternion; m must be a rotation (validate first).
template <class T>
inline Quat<T> quat_from_matrix(const Mat3<T>& m) {
  using std::sqrt;
  auto e = [&m](int r, int c) { return m[c][r]; };
  const T tr = e(0, 0) + e(1, 1) + e(2, 2);
  Quat<T> q{};
  // Each branch: t² = 4c² for the chosen component c, so c = ½t and the others are sums or
  // differences of off-diagonal pairs divided by 4c = 2t (one reciprocal, three products).
  if (tr >= e(0, 0) && tr >= e(1, 1) && tr >= e(2, 2)) {
    const T t = sqrt(T(1) + tr), r = T(0.5) / t;  // t = 2w, r = 1/(4w)
    q = {T(0.5) * t, (e(2, 1) - e(1, 2)) * r, (e(0, 2) - e(2, 0)) * r, (e(1, 0) - e(0, 1)) * r};
  } else if (e(0, 0) >= e(1, 1) && e(0, 0) >= e(2, 2)) {
    const T t = sqrt(T(1) + e(0, 0) - e(1, 1) - e(2, 2)), r = T(0.5) / t;  // t = 2x, r = 1/(4x)
    q = {(e(2, 1) - e(1, 2)) * r, T(0.5) * t, (e(0, 1) + e(1, 0)) * r, (e(0, 2) + e(2, 0)) * r};
  } else if (e(1, 1) >= e(2, 2)) {
    const T t = sqrt(T(1) - e(0, 0) + e(1, 1) - e(2, 2)), r = T(0.5) / t;  // t = 2y, r = 1/(4y)
    q = {(e(0, 2) - e(2, 0)) * r, (e(0, 1) + e(1, 0)) * r, T(0.5) * t, (e(1, 2) + e(2, 1)) * r};
  } else {
    const T t = sqrt(T(1) - e(0, 0) - e(1, 1) + e(2, 2)), r = T(0.5) / t;  // t = 2z, r = 1/(4z)
    q = {(e(1, 0) - e(0, 1)) * r, (e(0, 2) + e(2, 0)) * r, (e(1, 2) + e(2, 1)) * r, T(0.5) * t};
  }
  // A rotation to rounding gives a unit q to rounding: the square root and division of a
  // normalization are only spent on the ~1e-6 non-orthonormality a validated input may still have.
  return canonical(detail::as_unit(q));
}

}  // namespace orient

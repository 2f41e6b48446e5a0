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
// Returns the canonical (w ≥ 0) quaternion, of unit length to rounding when m is orthonormal to
// rounding — the same contract as GLM's quat_cast and Eigen's Quaternion(Matrix3), which do not
// normalize either. A matrix accepted within a tolerance: quat_from_matrix_normalized.
template <class T>
inline Quat<T> quat_from_matrix(const Mat3<T>& m) {
  using std::sqrt;
  auto e = [&m](int r, int c) { return m[c][r]; };
  const T tr = e(0, 0) + e(1, 1) + e(2, 2);
  if (tr >= e(0, 0) && tr >= e(1, 1) && tr >= e(2, 2)) {
    // t² = 4w²: w = ½t > 0 is canonical already; the others are differences over 4w = 2t.
    const T t = sqrt(T(1) + tr), r = T(0.5) / t;
    return Quat<T>{T(0.5) * t, (e(2, 1) - e(1, 2)) * r, (e(0, 2) - e(2, 0)) * r, (e(1, 0) - e(0, 1)) * r};
  }
  // x, y or z is the largest: t² = 4c² for that component c, and w = (difference)/(4c) may have
  // either sign. Canonical form (w ≥ 0) is the choice of c's sign: c takes the sign of the
  // difference, so w = |difference|/(2t) and the whole quaternion comes out canonical without a
  // data-dependent branch (random rotations make that branch a coin toss). A difference of ±0
  // (w = 0, a half turn) keeps c > 0, but the canonical rule wants the first non-zero of x, y, z
  // positive, and c need not be the first: that rare case (a branch random rotations never take)
  // goes through canonical().
  Quat<T> q;
  if (e(0, 0) >= e(1, 1) && e(0, 0) >= e(2, 2)) {
    const T dw = e(2, 1) - e(1, 2), t = detail::sign_of(dw, sqrt(T(1) + e(0, 0) - e(1, 1) - e(2, 2))), r = T(0.5) / t;
    q = {dw * r, T(0.5) * t, (e(0, 1) + e(1, 0)) * r, (e(0, 2) + e(2, 0)) * r};
  } else if (e(1, 1) >= e(2, 2)) {
    const T dw = e(0, 2) - e(2, 0), t = detail::sign_of(dw, sqrt(T(1) - e(0, 0) + e(1, 1) - e(2, 2))), r = T(0.5) / t;
    q = {dw * r, (e(0, 1) + e(1, 0)) * r, T(0.5) * t, (e(1, 2) + e(2, 1)) * r};
  } else {
    const T dw = e(1, 0) - e(0, 1), t = detail::sign_of(dw, sqrt(T(1) - e(0, 0) - e(1, 1) + e(2, 2))), r = T(0.5) / t;
    q = {dw * r, (e(0, 2) + e(2, 0)) * r, (e(1, 2) + e(2, 1)) * r, T(0.5) * t};
  }
  return q.w == T(0) ? canonical(q) : q;
}

// quat_from_matrix of a matrix accepted as a rotation within a tolerance (validate_rotation_matrix,
// 1e-6): its quaternion is off unit length by about as much, so it is normalized — the square root
// and division spent only then (as_unit), the sign kept canonical.
template <class T>
inline Quat<T> quat_from_matrix_normalized(const Mat3<T>& m) {
  return detail::as_unit(quat_from_matrix(m));
}

}  // namespace orient

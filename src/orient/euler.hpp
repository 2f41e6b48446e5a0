#pragma once
// Euler angles (slide "Euler Angles"): three sequential rotations about coordinate axes, in any of
// the 12 sequences, intrinsic (upper case) or extrinsic (lower case) — the 24 conventions, with
// exactly scipy's from_euler / as_euler semantics:
//   intrinsic ABC (rotating axes):  R = R_A(a1) · R_B(a2) · R_C(a3)
//   extrinsic abc (fixed axes):     R = R_c(a3) · R_b(a2) · R_a(a1)
// "Composition of rotations and vector rotations resort to converting back to matrix
// representation" — compose.hpp does exactly that.
#include <array>
#include <cmath>

#include "orient/euler_sequence.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"
#include "orient/scalar.hpp"
#include "orient/types.hpp"

namespace orient {

// The middle angle within this many radians of its singular value (±π/2 Tait–Bryan, 0 or π
// proper) counts as gimbal lock (the same threshold as scipy).
inline constexpr double kGimbalLockThreshold = 1e-7;

template <class T>
inline Vec3<T> basis_vector(Axis a) {
  Vec3<T> e(T(0));
  e[static_cast<int>(a)] = T(1);
  return e;
}

// R_x, R_y, R_z with the given sine and cosine (right-handed, active): with (i, j, k) a cyclic
// order starting at the axis, R e_j = c e_j + s e_k and R e_k = −s e_j + c e_k.
template <class T>
inline Mat3<T> elementary_matrix(Axis axis, const SinCos<T>& a) {
  const int i = static_cast<int>(axis), j = (i + 1) % 3, k = (i + 2) % 3;
  Mat3<T> m(T(0));
  m[i][i] = T(1);
  m[j][j] = a.cos; m[j][k] = a.sin;
  m[k][j] = -a.sin; m[k][k] = a.cos;
  return m;
}

// R_axis(a), a in radians.
template <class T>
inline Mat3<T> elementary_matrix(Axis axis, T a) {
  return elementary_matrix(axis, SinCosRadians{}(a));
}

// q = (cos a/2, sin a/2 e_axis), given the HALF angle's sine and cosine.
template <class T>
inline Quat<T> elementary_quat(Axis axis, const SinCos<T>& half) {
  Quat<T> q{half.cos, T(0), T(0), T(0)};
  if (axis == Axis::X) q.x = half.sin;
  else if (axis == Axis::Y) q.y = half.sin;
  else q.z = half.sin;
  return q;
}

// The elementary quaternion for angle a in radians.
template <class T>
inline Quat<T> elementary_quat(Axis axis, T a) {
  return elementary_quat(axis, SinCosRadians{}(a * T(0.5)));
}

namespace detail {
// M · R_axis without multiplying by the zeros: only the two columns j, k of M mix,
//   col_j ← c col_j + s col_k,  col_k ← −s col_j + c col_k   (12 mul, 6 add instead of 27 + 18).
template <class T>
inline Mat3<T> times_elementary(Mat3<T> m, Axis axis, const SinCos<T>& a) {
  const int i = static_cast<int>(axis), j = (i + 1) % 3, k = (i + 2) % 3;
  const T c = a.cos, s = a.sin;
  const Vec3<T> cj = m[j], ck = m[k];
  m[j] = Vec3<T>(c * cj.x + s * ck.x, c * cj.y + s * ck.y, c * cj.z + s * ck.z);
  m[k] = Vec3<T>(c * ck.x - s * cj.x, c * ck.y - s * cj.y, c * ck.z - s * cj.z);
  return m;
}
}  // namespace detail

// The one place a convention's product order is written (see top): which angle each of the three
// elementary factors carries, from the left factor to the right one —
//   intrinsic ABC:  R_A(a1)·R_B(a2)·R_C(a3)  →  {0, 1, 2}
//   extrinsic abc:  R_c(a3)·R_b(a2)·R_a(a1)  →  {2, 1, 0}
// The factor carrying angle n turns about seq.axes[n]. matrix_from_euler, quat_from_euler and the
// Euler-rate matrix (gimbal.hpp) are all built from this.
inline std::array<int, 3> euler_factor_order(const EulerSequence& seq) {
  const int first = seq.intrinsic ? 0 : 2;
  return {first, 1, 2 - first};
}

// The product of the three elementary matrices in euler_factor_order, multiplied from the left
// factor rightwards with the zero pattern of each elementary rotation skipped. sin_cos maps an
// angle to its SinCos — radians by default, exact degrees for the calculator (degrees.hpp).
template <class T, class SinCosOf = SinCosRadians>
inline Mat3<T> matrix_from_euler(const Euler<T>& e, SinCosOf sin_cos = {}) {
  const auto& ax = e.seq.axes;
  const Vec3<T>& a = e.angles;
  const std::array<int, 3> f = euler_factor_order(e.seq);
  const Mat3<T> m = elementary_matrix(ax[f[0]], sin_cos(a[f[0]]));
  return detail::times_elementary(detail::times_elementary(m, ax[f[1]], sin_cos(a[f[1]])), ax[f[2]], sin_cos(a[f[2]]));
}

// The same product with elementary quaternions (Hamilton order as on "Quaternion Composition"),
// multiplied from the right: F_0 (F_1 F_2).
template <class T, class SinCosOf = SinCosRadians>
inline Quat<T> quat_from_euler(const Euler<T>& e, SinCosOf sin_cos = {}) {
  const auto& ax = e.seq.axes;
  const Vec3<T>& a = e.angles;
  const std::array<int, 3> f = euler_factor_order(e.seq);
  const Quat<T> q0 = elementary_quat(ax[f[0]], sin_cos(a[f[0]] * T(0.5))),
                q1 = elementary_quat(ax[f[1]], sin_cos(a[f[1]] * T(0.5))),
                q2 = elementary_quat(ax[f[2]], sin_cos(a[f[2]] * T(0.5)));
  return canonical(q0 * (q1 * q2));
}

template <class T>
struct EulerExtraction {
  Euler<T> euler;
  bool gimbal_lock = false;  // middle angle within kGimbalLockThreshold of its singular value
};

namespace detail {
template <class T>
inline T quat_component(const Quat<T>& q, int i) {
  return i == 0 ? q.x : (i == 1 ? q.y : q.z);
}
}  // namespace detail

// Quaternion → Euler angles of any convention, by Bernardes & Viollet (2022), "Quaternion to Euler
// angles conversion: a direct, general and computationally efficient method" (the method of
// scipy ≥ 1.11). Every angle comes from atan2 of a well-conditioned pair:
//   a2 = 2·atan2(hypot(c, d), hypot(a, b)),  a1, a3 = atan2(b, a) ∓ atan2(d, c)
// where (a, b, c, d) are the quaternion's components permuted (and, for Tait–Bryan sequences,
// rotated by 45° in a plane) so that every sequence looks like a proper Euler one. The classic
// a2 = asin(clamped element) loses ~1e-8 rad near gimbal lock; this stays at ~1e-16.
// Canonical ranges: a1, a3 ∈ [−π, π]; a2 ∈ [−π/2, π/2] (Tait–Bryan) or [0, π] (proper).
// At gimbal lock a3 = 0 and a1 carries the whole remaining rotation (scipy's rule); a2 keeps its
// accurate value, so inside the 1e-7 band the angles reproduce the rotation to ~2·|a2 − singular|.
template <class T>
inline EulerExtraction<T> euler_from_quat(const Quat<T>& q_in, const EulerSequence& seq) {
  using std::atan2;
  using std::sqrt;
  const Quat<T> q = detail::as_unit(q_in);
  const bool extrinsic = !seq.intrinsic;
  // The method is written for extrinsic sequences; intrinsic ABC is extrinsic cba reversed.
  int i = static_cast<int>(seq.axes[extrinsic ? 0 : 2]);
  const int j = static_cast<int>(seq.axes[1]);
  int k = static_cast<int>(seq.axes[extrinsic ? 2 : 0]);
  const bool proper = i == k;
  if (proper) k = 3 - i - j;                                  // the axis not in the sequence
  const int sign_i = (i - j) * (j - k) * (k - i) / 2;         // +1 for an even permutation (i,j,k)
  const T sign = T(sign_i);
  T a, b, c, d;
  const T qi = detail::quat_component(q, i), qj = detail::quat_component(q, j);
  const T qk = detail::quat_component(q, k) * sign;
  if (proper) {
    a = q.w; b = qi; c = qj; d = qk;
  } else {
    a = q.w - qj; b = qi + qk; c = qj + q.w; d = qk - qi;
  }
  Vec3<T> ang(T(0));
  ang[1] = T(2) * atan2(sqrt(c * c + d * d), sqrt(a * a + b * b));
  const T lock = T(kGimbalLockThreshold);
  const int singular = ang[1] <= lock ? 1 : (ang[1] >= kPi<T> - lock ? 2 : 0);
  const int first = extrinsic ? 0 : 2, third = extrinsic ? 2 : 0;
  if (singular == 0) {
    // a1, a3 = atan2(b, a) ∓ atan2(d, c): the arguments of (a + ib)(c ∓ id), one atan2 each,
    // already in [−π, π] (no wrap, whose branch random rotations would mispredict).
    ang[first] = atan2(b * c - a * d, a * c + b * d);
    ang[third] = atan2(b * c + a * d, a * c - b * d);
  } else {
    // Only a1 ± a3 is defined: put it all in the first angle of the sequence as written.
    ang[2] = T(0);
    ang[0] = detail::wrap_pi(singular == 1 ? T(2) * atan2(b, a) : T(2) * atan2(d, c) * (extrinsic ? T(-1) : T(1)));
  }
  if (!proper) {
    ang[third] = ang[third] * sign;
    ang[1] = ang[1] - kPi<T> * T(0.5);
  }
  return {Euler<T>{seq, ang}, singular != 0};
}

// Matrix → Euler through Shepperd's quaternion: both steps are well conditioned.
template <class T>
inline EulerExtraction<T> euler_from_matrix(const Mat3<T>& m, const EulerSequence& seq) {
  return euler_from_quat(quat_from_matrix(m), seq);
}

}  // namespace orient

#pragma once
// Composition, inverse and vector rotation in each representation's own arithmetic
// (slide "Criteria for Orientation Formats": how efficient to form new orientations, to rotate
// vectors). All compose(r2, r1) mean "first r1, then r2".
//   matrix:      R2·R1, Rᵀ, R·v                              (rotation_matrix.hpp)
//   quaternion:  Hamilton q2 q1, conjugate, q v q⁻¹ (naive and optimized)  (quaternion.hpp)
//   axis-angle:  compose via the quaternion (slide: "Composition of rotations and vector rotations
//                are not trivial"); inverse = (−r, θ); rotate by Rodrigues' formula.
//   Euler:       compose, inverse and rotate via conversion (slide: they "resort to converting back
//                to matrix representation and therefore are not efficient").
#include <cmath>
#include <cstddef>
#include <span>
#include <type_traits>

#include "orient/axis_angle.hpp"
#include "orient/euler.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"
#include "orient/rotation_matrix.hpp"

namespace orient {

// Quaternion composition: the Hamilton product q2 q1 (16 mul + 12 add). For stored double
// quaternions the same arithmetic runs as SIMD pairs (quaternion.hpp, detail::hamilton_simd),
// bit-identical to hamilton(q2, q1).
template <class T>
inline Quat<T> compose(const Quat<T>& q2, const Quat<T>& q1) {
#if defined(__GNUC__) && defined(__SSE2__)
  if constexpr (std::is_same_v<T, double>) {
    return detail::hamilton_simd(q2, q1);
  } else
#endif
  {
    return hamilton(q2, q1);
  }
}

// Axis-angle composition: through quaternions (Rodrigues' composition formula is the same algebra).
template <class T>
inline AxisAngle<T> compose(const AxisAngle<T>& r2, const AxisAngle<T>& r1) {
  return axis_angle_from_quat(hamilton(quat_from_axis_angle(r2), quat_from_axis_angle(r1)));
}

// The inverse turns by the same angle about the opposite axis (keeps θ ∈ [0, π]).
template <class T>
inline AxisAngle<T> inverse(const AxisAngle<T>& r) {
  return {-r.axis, r.angle};
}

// Rodrigues' rotation formula: v cos θ + (r̂ × v) sin θ + r̂ (r̂·v)(1 − cos θ), r̂ unit.
template <class T>
inline Vec3<T> rotate(const AxisAngle<T>& r, const Vec3<T>& v) {
  using std::cos;
  using std::sin;
  const T c = cos(r.angle), s = sin(r.angle);
  const Vec3<T> k = detail::cross3(r.axis, v);
  const T d = detail::dot3(r.axis, v) * (T(1) - c);
  return Vec3<T>(v.x * c + k.x * s + r.axis.x * d, v.y * c + k.y * s + r.axis.y * d,
                 v.z * c + k.z * s + r.axis.z * d);
}

// Euler composition, via quaternions; the result is in r2's convention, canonical angles.
template <class T>
inline Euler<T> compose(const Euler<T>& r2, const Euler<T>& r1) {
  return euler_from_quat(hamilton(quat_from_euler(r2), quat_from_euler(r1)), r2.seq).euler;
}

// Euler inverse in the same convention (via the quaternion conjugate).
template <class T>
inline Euler<T> inverse(const Euler<T>& r) {
  return euler_from_quat(conjugate(quat_from_euler(r)), r.seq).euler;
}

// Rotating a vector by Euler angles means building the matrix first.
template <class T>
inline Vec3<T> rotate(const Euler<T>& r, const Vec3<T>& v) {
  return matrix_from_euler(r) * v;
}

// Rotating many vectors by one rotation (slide "Criteria…": "How efficient to rotate points and
// vectors?"): convert the quaternion to a matrix once (9 mul + 15 add), then 9 mul + 6 add per
// vector instead of the 15 + 15 of the quaternion form — the standard choice for batches.
// in and out may be the same span; out.size() must be ≥ in.size().
template <class T>
inline void rotate_batch(const Mat3<T>& r, std::span<const Vec3<T>> in, std::span<Vec3<T>> out) {
  const std::size_t n = in.size() < out.size() ? in.size() : out.size();
  for (std::size_t i = 0; i < n; ++i) out[i] = r * in[i];
}
template <class T>
inline void rotate_batch(const Quat<T>& q, std::span<const Vec3<T>> in, std::span<Vec3<T>> out) {
  rotate_batch(matrix_from_quat(q), in, out);
}

}  // namespace orient

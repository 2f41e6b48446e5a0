#pragma once
// The lecture's comparison criteria (slide "Criteria for Orientation Formats"), *counted*: run the
// library's own templated code on orient::Counted and report the multiplications, additions,
// divisions and elementary functions it performed. `orientlab compare` prints these; tests check
// the lecture's claim (16 mul + 12 add to compose quaternions).
#include <array>

#include "orient/compose.hpp"
#include "orient/convert.hpp"
#include "orient/op_count.hpp"
#include "orient/quaternion.hpp"
#include "orient/rotation_matrix.hpp"

namespace orient {

struct RepresentationCosts {
  const char* name;     // "matrix", "euler", "axis-angle", "quaternion"
  int numbers_stored;   // slide: "How much storage is needed for the representation?"
  OpCounts compose;     // compose(r2, r1) in the representation's own arithmetic
  OpCounts rotate;      // rotate one vector
  OpCounts rotate_alt;  // quaternion: the naive q (0,v) q⁻¹; others: same as rotate
  OpCounts to_matrix;   // conversion to a rotation matrix
};

namespace detail {
// Inputs that exercise the general branches (no zero shortcuts matter: Counted counts every op).
inline Quat<Counted> sample_quat(double k) {
  return {Counted(0.5 + 0.1 * k), Counted(0.5 - 0.05 * k), Counted(-0.5 + 0.02 * k), Counted(0.5)};
}
template <class F>
inline OpCounts counted(F f) {
  return count_ops([&] { f(); });
}
}  // namespace detail

// The counted costs of the four representations (Euler for the ZYX sequence; every sequence
// costs the same).
inline std::array<RepresentationCosts, 4> counted_costs() {
  using C = Counted;
  const Quat<C> q1 = normalized(detail::sample_quat(1)), q2 = normalized(detail::sample_quat(2));
  const Vec3<C> v(C(0.3), C(-1.2), C(0.7));
  const Mat3<C> m1 = matrix_from_quat(q1), m2 = matrix_from_quat(q2);
  const EulerSequence zyx{{Axis::Z, Axis::Y, Axis::X}, true};
  const Euler<C> e1 = euler_from_quat(q1, zyx).euler, e2 = euler_from_quat(q2, zyx).euler;
  const AxisAngle<C> a1 = axis_angle_from_quat(q1), a2 = axis_angle_from_quat(q2);
  std::array<RepresentationCosts, 4> out{};
  out[0] = {"matrix", 9, detail::counted([&] { (void)compose(m2, m1); }), detail::counted([&] { (void)rotate(m1, v); }),
            detail::counted([&] { (void)rotate(m1, v); }), OpCounts{}};
  out[1] = {"euler", 3, detail::counted([&] { (void)compose(e2, e1); }), detail::counted([&] { (void)rotate(e1, v); }),
            detail::counted([&] { (void)rotate(e1, v); }), detail::counted([&] { (void)matrix_from_euler(e1); })};
  out[2] = {"axis-angle", 4, detail::counted([&] { (void)compose(a2, a1); }),
            detail::counted([&] { (void)rotate(a1, v); }), detail::counted([&] { (void)rotate(a1, v); }),
            detail::counted([&] { (void)matrix_from_axis_angle(a1); })};
  out[3] = {"quaternion", 4, detail::counted([&] { (void)compose(q2, q1); }),
            detail::counted([&] { (void)rotate(q1, v); }), detail::counted([&] { (void)rotate_naive(q1, v); }),
            detail::counted([&] { (void)matrix_from_quat(q1); })};
  return out;
}

}  // namespace orient

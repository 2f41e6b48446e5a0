#pragma once
// Conversions between every pair of representations. The primitive, numerically careful routes
// live beside their representation (quat_matrix.hpp, axis_angle.hpp, euler.hpp); every other pair
// goes through the unit quaternion, which is well conditioned in both directions (Shepperd's
// method from a matrix; atan2-based axis-angle and Euler extraction).
//   matrix ⇄ quat: quat_from_matrix (Shepperd), matrix_from_quat (slide formula)
//   euler ⇄ quat/matrix: quat_from_euler, matrix_from_euler, euler_from_quat, euler_from_matrix
//   axis-angle / rotvec ⇄ quat: quat_from_axis_angle, axis_angle_from_quat, quat_from_rotvec, rotvec_from_quat
// Every function returning a quaternion returns the canonical one (w ≥ 0).
#include "orient/axis_angle.hpp"
#include "orient/euler.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"

namespace orient {

template <class T>
inline Mat3<T> matrix_from_axis_angle(const AxisAngle<T>& aa) {
  return matrix_from_quat(quat_from_axis_angle(aa));
}
template <class T>
inline AxisAngle<T> axis_angle_from_matrix(const Mat3<T>& m) {
  return axis_angle_from_quat(quat_from_matrix(m));
}
template <class T>
inline Mat3<T> matrix_from_rotvec(const Vec3<T>& r) {
  return matrix_from_quat(quat_from_rotvec(r));
}
template <class T>
inline Vec3<T> rotvec_from_matrix(const Mat3<T>& m) {
  return rotvec_from_quat(quat_from_matrix(m));
}
template <class T>
inline AxisAngle<T> axis_angle_from_euler(const Euler<T>& e) {
  return axis_angle_from_quat(quat_from_euler(e));
}
template <class T>
inline EulerExtraction<T> euler_from_axis_angle(const AxisAngle<T>& aa, const EulerSequence& seq) {
  return euler_from_quat(quat_from_axis_angle(aa), seq);
}
template <class T>
inline Vec3<T> rotvec_from_euler(const Euler<T>& e) {
  return rotvec_from_quat(quat_from_euler(e));
}
template <class T>
inline EulerExtraction<T> euler_from_rotvec(const Vec3<T>& r, const EulerSequence& seq) {
  return euler_from_quat(quat_from_rotvec(r), seq);
}
// Re-express Euler angles in another convention.
template <class T>
inline EulerExtraction<T> euler_from_euler(const Euler<T>& e, const EulerSequence& seq) {
  return euler_from_quat(quat_from_euler(e), seq);
}
template <class T>
inline AxisAngle<T> axis_angle_from_rotvec(const Vec3<T>& r) {
  return axis_angle_from_quat(quat_from_rotvec(r));
}
template <class T>
inline Vec3<T> rotvec_from_axis_angle(const AxisAngle<T>& aa) {
  return rotvec_from_quat(quat_from_axis_angle(aa));
}

}  // namespace orient

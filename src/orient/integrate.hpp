#pragma once
// Numerical integration of an angular velocity ω (slide "Criteria for Orientation Formats": "How
// suitable for numeric integration (e.g. for physical simulation)?").
// Explicit first-order (forward Euler) steps in each representation:
//   quaternion  q̇ = ½ ω q (world) or ½ q ω (body)         → q ← q + ½ dt ω⊗q  |  q + ½ dt q⊗ω
//   matrix      Ṙ = [ω]× R (world) or R [ω]× (body)        → R ← R + dt [ω]× R  |  R + dt R [ω]×
//   Euler       ω = E(angles) · angle_rates (gimbal.hpp)   → angles ← angles + dt E⁻¹ ω
// The quaternion drifts off the unit sphere and the matrix off SO(3) (renormalize /
// re-orthonormalize to fix that); the Euler step stays a rotation but E⁻¹ blows up at gimbal lock
// (non-finite angles when E is exactly singular, e.g. a proper sequence at the identity).
// The reference is the exact exponential map.
#include <cmath>

#include "orient/axis_angle.hpp"
#include "orient/euler.hpp"
#include "orient/gimbal.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"
#include "orient/rotation_matrix.hpp"
#include "orient/types.hpp"

namespace orient {

template <class T>
inline Quat<T> quat_step(const Quat<T>& q, const Vec3<T>& omega, T dt, Frame frame) {
  const Quat<T> w = make_quat(T(0), omega);
  const Quat<T> qdot = frame == Frame::World ? hamilton(w, q) : hamilton(q, w);
  return q + (T(0.5) * dt) * qdot;
}

template <class T>
inline Mat3<T> matrix_step(const Mat3<T>& r, const Vec3<T>& omega, T dt, Frame frame) {
  const Mat3<T> rdot = frame == Frame::World ? skew(omega) * r : r * skew(omega);
  return r + dt * rdot;
}

// angles + dt · E(angles)⁻¹ ω, solving E x = ω by Cramer's rule (non-finite when det E = 0).
template <class T>
inline Vec3<T> euler_step(const Euler<T>& e, const Vec3<T>& omega, T dt, Frame frame) {
  const Mat3<T> E = euler_rate_matrix(e, frame);
  const T det = determinant(E);
  const Vec3<T> rates(detail::dot3(omega, detail::cross3(E[1], E[2])) / det,
                      detail::dot3(E[0], detail::cross3(omega, E[2])) / det,
                      detail::dot3(E[0], detail::cross3(E[1], omega)) / det);
  return e.angles + dt * rates;
}

// The exact orientation after turning at constant ω for time t from the identity: exp([ω t]×),
// i.e. the rotation vector ω t (the same in the world and body frames for constant ω).
template <class T>
inline Quat<T> exact_rotation(const Vec3<T>& omega, T t) {
  return quat_from_rotvec(omega * t);
}

// One exact step for piecewise-constant ω: q ← exp(ω dt) ⊗ q (world) or q ⊗ exp(ω dt) (body).
// The reference for time-varying ω (converges as dt → 0 with no drift off the unit sphere).
template <class T>
inline Quat<T> exact_step(const Quat<T>& q, const Vec3<T>& omega, T dt, Frame frame) {
  const Quat<T> d = quat_from_rotvec(omega * dt);
  return frame == Frame::World ? hamilton(d, q) : hamilton(q, d);
}

// How far a raw integrated state is from the rotations: |‖q‖ − 1| and ‖RᵀR − I‖_F.
template <class T>
inline T quat_drift(const Quat<T>& q) {
  using std::abs;
  return abs(norm(q) - T(1));
}
template <class T>
inline T matrix_drift(const Mat3<T>& r) {
  return orthonormality_error(r);
}

struct IntegrationSettings {
  double dt = 0.01;
  int steps = 100;
  Frame frame = Frame::World;
  bool renormalize = false;  // quaternion: normalize; matrix: re-orthonormalize; each step
};

struct IntegrationResult {
  Quat<double> orientation;  // the final state as a canonical unit quaternion (nearest rotation)
  double drift = 0;          // quat_drift / matrix_drift of the raw final state; 0 for Euler
};

// Each integrator takes ω as a callable t ↦ Vec3<double> (ω(t_n) at t_n = n·dt is used for step
// n) or as a constant vector; integration starts at `start` (identity by default).
template <class OmegaFn>
inline IntegrationResult integrate_quat(const OmegaFn& omega, const IntegrationSettings& s,
                                        Quat<double> start = identity_quat<double>()) {
  Quat<double> q = start;
  for (int n = 0; n < s.steps; ++n) {
    q = quat_step(q, Vec3<double>(omega(n * s.dt)), s.dt, s.frame);
    if (s.renormalize) q = normalized(q);
  }
  return {canonical(normalized(q)), quat_drift(q)};
}

template <class OmegaFn>
inline IntegrationResult integrate_matrix(const OmegaFn& omega, const IntegrationSettings& s,
                                          Mat3<double> start = identity_matrix<double>()) {
  Mat3<double> r = start;
  for (int n = 0; n < s.steps; ++n) {
    r = matrix_step(r, Vec3<double>(omega(n * s.dt)), s.dt, s.frame);
    if (s.renormalize) r = reorthonormalize(r);
  }
  return {quat_from_matrix(nearest_rotation(r)), matrix_drift(r)};
}

// Euler angles need no renormalization (any three angles are a rotation); the settings'
// renormalize flag is ignored. Returns the final angles' quaternion; non-finite angles throw
// InvalidRotation (the integration went through the singularity).
template <class OmegaFn>
inline IntegrationResult integrate_euler(const OmegaFn& omega, const IntegrationSettings& s,
                                         Euler<double> start) {
  Euler<double> e = start;
  for (int n = 0; n < s.steps; ++n) e.angles = euler_step(e, Vec3<double>(omega(n * s.dt)), s.dt, s.frame);
  if (!std::isfinite(e.angles[0]) || !std::isfinite(e.angles[1]) || !std::isfinite(e.angles[2]))
    throw InvalidRotation("Euler integration hit gimbal lock: the Euler-rate matrix is singular");
  return {quat_from_euler(e), 0.0};
}

// The exponential-map reference for any ω(t) (exact for constant ω).
template <class OmegaFn>
inline Quat<double> integrate_exact(const OmegaFn& omega, const IntegrationSettings& s,
                                    Quat<double> start = identity_quat<double>()) {
  Quat<double> q = start;
  for (int n = 0; n < s.steps; ++n) q = exact_step(q, Vec3<double>(omega(n * s.dt)), s.dt, s.frame);
  return canonical(normalized(q));
}

// A constant ω as a callable, for the functions above: integrate_quat(constant_omega(w), s).
inline auto constant_omega(const Vec3<double>& w) {
  return [w](double) { return w; };
}

}  // namespace orient

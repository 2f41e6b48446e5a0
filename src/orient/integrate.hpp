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
// The reference is the exact exponential map (constant ω) or, for a time-varying ω, the closed
// form of PrecessingSpin below.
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

// A time-varying ω whose orientation is known in closed form — the reference for integrators
// when exp(ω t) no longer applies (the "coning" motion of strapdown navigation, generalized):
// a body spins about its axis ŝ = spin/|spin| at the rate s(t) = |spin| + wobble·sin(2πt/period)
// while that axis precesses about the world vector Ω = precession at |Ω| rad/s. World frame:
//   ω(t) = Ω + exp(t[Ω]×) s(t) ŝ
//   P(t) = exp(t[Ω]×) · exp(φ(t)[ŝ]×),  φ(t) = ∫₀ᵗ s = |spin| t + wobble·period/(2π)·(1 − cos(2πt/period))
// P solves Ṗ = [ω]× P with P(0) = I (Ṗ = [Ω]×P + exp(t[Ω]×)[sŝ]×exp(−t[Ω]×)·P), and since the
// equation is linear the solution through q₀ at t₀ is P(t) P(t₀)⁻¹ q₀. Constant ω: spin = ω.
template <class T>
struct PrecessingSpin {
  Vec3<T> spin{T(0), T(0), T(0)};        // ŝ |spin|, rad/s (the body's axis, as in the world at t = 0)
  T wobble = T(0);                      // amplitude of the spin rate's oscillation, rad/s (along ŝ)
  T period = T(1);                      // of the oscillation, s (> 0)
  Vec3<T> precession{T(0), T(0), T(0)};  // Ω, rad/s, world frame

  Vec3<T> spin_axis() const {  // ŝ; zero when there is no spin (then the wobble has no axis)
    using std::sqrt;
    const T n = sqrt(detail::dot3(spin, spin));
    return n > T(0) ? spin / n : Vec3<T>(T(0), T(0), T(0));
  }
  T spin_angle(T t) const {  // φ(t)
    using std::cos;
    using std::sqrt;
    const T two_pi = T(2) * T(3.14159265358979323846);
    return sqrt(detail::dot3(spin, spin)) * t + wobble * period / two_pi * (T(1) - cos(two_pi * t / period));
  }
  Vec3<T> operator()(T t) const {  // ω(t), world frame
    using std::sin;
    using std::sqrt;
    const T two_pi = T(2) * T(3.14159265358979323846);
    const T rate = sqrt(detail::dot3(spin, spin)) + wobble * sin(two_pi * t / period);
    return precession + rotate(quat_from_rotvec(precession * t), spin_axis() * rate);
  }
  Quat<T> flow(T t) const {  // P(t): from the identity at t = 0
    return hamilton(quat_from_rotvec(precession * t), quat_from_rotvec(spin_axis() * spin_angle(t)));
  }
  Quat<T> exact(T t, T t0, const Quat<T>& q0) const {  // through q₀ at t₀
    return hamilton(hamilton(flow(t), conjugate(flow(t0))), q0);
  }
};

}  // namespace orient

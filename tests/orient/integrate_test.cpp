// Integration of ω (slide "Criteria for Orientation Formats": numeric integration). The explicit
// steps have closed forms for constant ω from the identity, which the tests check exactly:
//   quaternion: q_N ∝ (1 + ½ dt ω)^N  →  ‖q_N‖ = (1 + dt²|ω|²/4)^(N/2), angle 2N·atan(dt|ω|/2)
//   matrix:     R_N = (I + dt[ω]×)^N  →  ‖RᵀR − I‖_F = √2 · ((1 + dt²|ω|²)^N − 1)
#include <cmath>

#include <gtest/gtest.h>

#include "orient/convert.hpp"
#include "orient/integrate.hpp"
#include "test_util.hpp"

using namespace orient;

namespace {
const Vec3<double> kOmega(0.3, -0.4, 1.2);  // |ω| = 1.3 rad/s
const double kSpeed = 1.3;
}  // namespace

TEST(Integrate, QuaternionStepClosedForm) {
  for (Frame f : {Frame::World, Frame::Body}) {
    const IntegrationSettings s{0.01, 500, f, false};
    Quat<double> q = identity_quat<double>();
    for (int n = 0; n < s.steps; ++n) q = quat_step(q, kOmega, s.dt, f);
    EXPECT_NEAR(norm(q), std::pow(1 + s.dt * s.dt * kSpeed * kSpeed / 4, s.steps / 2.0), 1e-13);
    const IntegrationResult r = integrate_quat(constant_omega(kOmega), s);
    EXPECT_NEAR(r.drift, norm(q) - 1, 1e-15);
    const double explicit_angle = 2 * s.steps * std::atan(s.dt * kSpeed / 2);
    const Quat<double> exact = exact_rotation(kOmega, s.dt * s.steps);
    EXPECT_NEAR(angle_between(r.orientation, exact), std::abs(kSpeed * s.dt * s.steps - explicit_angle), 1e-12);
    // Renormalizing fixes the drift but not the (third-order per step) angle error.
    const IntegrationResult rn = integrate_quat(constant_omega(kOmega), IntegrationSettings{0.01, 500, f, true});
    EXPECT_LT(quat_drift(rn.orientation), 1e-15);
    EXPECT_LT(rn.drift, 1e-15);
    EXPECT_LT(test::quat_distance(rn.orientation, r.orientation), 1e-13);
  }
}

TEST(Integrate, MatrixStepClosedFormDrift) {
  for (Frame f : {Frame::World, Frame::Body}) {
    const IntegrationSettings s{0.01, 300, f, false};
    const IntegrationResult r = integrate_matrix(constant_omega(kOmega), s);
    const double grow = std::pow(1 + s.dt * s.dt * kSpeed * kSpeed, s.steps);
    EXPECT_NEAR(r.drift, std::sqrt(2.0) * (grow - 1), 1e-12);
    const double explicit_angle = s.steps * std::atan(s.dt * kSpeed);  // the polar factor's angle
    EXPECT_NEAR(angle_between(r.orientation, exact_rotation(kOmega, s.dt * s.steps)),
                std::abs(kSpeed * s.dt * s.steps - explicit_angle), 1e-12);
    const IntegrationResult rn = integrate_matrix(constant_omega(kOmega), IntegrationSettings{0.01, 300, f, true});
    EXPECT_LT(rn.drift, 4e-15);
  }
}

// First order: halving dt halves the error (quaternion, matrix and Euler, renormalized or not),
// for a time-varying ω in both frames, against the exponential-map reference.
TEST(Integrate, FirstOrderConvergenceTimeVarying) {
  const auto omega = [](double t) { return Vec3<double>(std::sin(t), 0.5 * std::cos(2 * t), 0.3 + 0.1 * t); };
  const EulerSequence zyx = *parse_euler_sequence("ZYX");
  for (Frame f : {Frame::World, Frame::Body}) {
    const IntegrationSettings fine{1e-5, 200000, f, false};
    const Quat<double> ref = integrate_exact(omega, fine);
    auto err = [&](auto&& integrate, double dt) {
      const IntegrationSettings s{dt, static_cast<int>(std::lround(2.0 / dt)), f, true};
      return angle_between(integrate(s), ref);
    };
    auto quat = [&](const IntegrationSettings& s) { return integrate_quat(omega, s).orientation; };
    auto mat = [&](const IntegrationSettings& s) { return integrate_matrix(omega, s).orientation; };
    auto eul = [&](const IntegrationSettings& s) {
      return integrate_euler(omega, s, Euler<double>{zyx, Vec3<double>(0.0)}).orientation;
    };
    for (double ratio : {err(quat, 2e-3) / err(quat, 1e-3), err(mat, 2e-3) / err(mat, 1e-3),
                         err(eul, 2e-3) / err(eul, 1e-3)})
      EXPECT_NEAR(ratio, 2.0, 0.1);
  }
}

// The exponential map is exact for constant ω, in either frame, with no drift.
TEST(Integrate, ExactStepsMatchExactRotation) {
  for (Frame f : {Frame::World, Frame::Body}) {
    const Quat<double> q = integrate_exact(constant_omega(kOmega), IntegrationSettings{0.01, 1000, f, false});
    EXPECT_LT(angle_between(q, exact_rotation(kOmega, 10.0)), 1e-12);
  }
}

// Rotating about the last axis of ZYX from the identity, the Euler step is exact.
TEST(Integrate, EulerStepExactAboutOneAxis) {
  const EulerSequence zyx = *parse_euler_sequence("ZYX");
  const IntegrationResult r =
      integrate_euler(constant_omega({0.7, 0, 0}), IntegrationSettings{0.01, 100, Frame::World, false},
                      Euler<double>{zyx, Vec3<double>(0.0)});
  EXPECT_LT(angle_between(r.orientation, exact_rotation(Vec3<double>(0.7, 0, 0), 1.0)), 1e-14);
  EXPECT_EQ(r.drift, 0.0);
}

// Near gimbal lock E⁻¹ is huge: the Euler integration error explodes while the quaternion's does not.
TEST(Integrate, EulerBlowsUpNearGimbalLock) {
  const EulerSequence zyx = *parse_euler_sequence("ZYX");
  const Euler<double> start{zyx, Vec3<double>(0.2, M_PI / 2 - 1e-3, 0.1)};
  const Quat<double> q0 = quat_from_euler(start);
  const IntegrationSettings s{1e-3, 10, Frame::World, true};
  const Vec3<double> w(1, 0, 0);
  const Quat<double> exact = hamilton(exact_rotation(w, 1e-2), q0);
  const double quat_err = angle_between(integrate_quat(constant_omega(w), s, q0).orientation, exact);
  const double euler_err = angle_between(integrate_euler(constant_omega(w), s, start).orientation, exact);
  EXPECT_LT(quat_err, 1e-8);
  EXPECT_GT(euler_err, 1e3 * quat_err);
  // A proper sequence at the identity is exactly singular: the step is non-finite and the
  // integrator says so.
  const EulerSequence zxz = *parse_euler_sequence("ZXZ");
  EXPECT_THROW(integrate_euler(constant_omega(w), s, Euler<double>{zxz, Vec3<double>(0.0)}), InvalidRotation);
}

// PrecessingSpin: a time-varying ω with a closed-form orientation (the integrators' reference
// when exp(ω t) does not apply).
namespace {
double len(const Vec3<double>& v) { return std::sqrt(detail::dot3(v, v)); }
const PrecessingSpin<double> kConing{Vec3<double>(0.3, 1.0, 0.2), 0.8, 4.0, Vec3<double>(0.0, 0.0, 0.7)};
}  // namespace

TEST(PrecessingSpin, ConstantSpinIsTheExponentialMap) {
  const PrecessingSpin<double> c{kOmega, 0.0, 1.0, Vec3<double>(0.0)};
  for (double t : {0.0, 0.4, 3.0, 11.0}) {
    EXPECT_LT(len(c(t) - kOmega), 1e-15);
    EXPECT_LT(angle_between(c.flow(t), exact_rotation(kOmega, t)), 1e-13) << t;
  }
}

// ω really varies (magnitude and direction), and the closed form solves q̇ = ½ ω q: the rotation
// from P(t − ε) to P(t + ε) is exp(2ε ω(t)) to O(ε³).
TEST(PrecessingSpin, ClosedFormSolvesTheKinematics) {
  EXPECT_GT(std::abs(len(kConing(1.0)) - len(kConing(0.0))), 0.3);
  EXPECT_GT(std::acos(detail::dot3(kConing(0.0), kConing(2.0)) / len(kConing(0.0)) / len(kConing(2.0))), 0.3);
  const double eps = 1e-5;
  for (double t : {0.0, 0.7, 2.5, 9.1}) {
    const Quat<double> d = hamilton(kConing.flow(t + eps), conjugate(kConing.flow(t - eps)));
    const Vec3<double> omega = rotvec_from_quat(d) / (2 * eps);
    EXPECT_LT(len(omega - kConing(t)), 1e-8) << "t = " << t;
    EXPECT_NEAR(norm(kConing.flow(t)), 1.0, 1e-15);
  }
  EXPECT_LT(angle_between(kConing.flow(0.0), identity_quat<double>()), 1e-15);
}

// Started anywhere (q₀ at t₀), the solution passes through q₀ and agrees with the flow it shifts.
TEST(PrecessingSpin, SolutionThroughAnyStart) {
  test::RandomRotations rr;
  const Quat<double> q0 = rr.quat();
  EXPECT_LT(test::quat_distance(kConing.exact(1.3, 1.3, q0), q0), 1e-15);
  EXPECT_LT(angle_between(kConing.exact(5.0, 1.3, kConing.flow(1.3)), kConing.flow(5.0)), 1e-13);
  // Right-multiplying the start carries through (the equation is linear): P(t)P(t₀)⁻¹ q₀.
  const Quat<double> a = kConing.exact(4.0, 0.5, q0), b = kConing.exact(4.0, 0.5, identity_quat<double>());
  EXPECT_LT(test::quat_distance(a, hamilton(b, q0)), 1e-14);
}

// The first-order integrators converge to the closed form at first order, and the piecewise-
// constant exponential map (integrate_exact) is NOT exact for a time-varying ω (only close).
TEST(PrecessingSpin, IntegratorsConvergeToTheClosedForm) {
  const Quat<double> ref = kConing.flow(2.0);
  auto err = [&](auto&& integrate, double dt) {
    const IntegrationSettings s{dt, static_cast<int>(std::lround(2.0 / dt)), Frame::World, true};
    return angle_between(integrate(s), ref);
  };
  auto quat = [&](const IntegrationSettings& s) { return integrate_quat(kConing, s).orientation; };
  auto mat = [&](const IntegrationSettings& s) { return integrate_matrix(kConing, s).orientation; };
  auto expo = [&](const IntegrationSettings& s) { return integrate_exact(kConing, s); };
  for (double ratio : {err(quat, 2e-3) / err(quat, 1e-3), err(mat, 2e-3) / err(mat, 1e-3), err(expo, 2e-3) / err(expo, 1e-3)})
    EXPECT_NEAR(ratio, 2.0, 0.1);
  EXPECT_GT(err(expo, 1e-2), 1e-4) << "the stepped exponential map has an error for a varying ω";
  EXPECT_LT(err(expo, 1e-4), 1e-3);
}

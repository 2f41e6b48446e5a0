// The representation state, no display: every representation composes the same increments into
// the same rotation, each with its own arithmetic; drift shows unless fixed; switching keeps the
// orientation; Euler increments race near gimbal lock.
#include "app/rep_state.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "orient/convert.hpp"
#include "orient/euler.hpp"
#include "orient/euler_sequence.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"
#include "orient/rotation_matrix.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// The rotation angle between two unit quaternions, accurate for tiny angles (acos of the dot
// product is not): the chord ‖a ∓ b‖ on the unit 4-sphere is 2 sin(angle/4).
double angle_between(const orient::Quat<double>& a, const orient::Quat<double>& b) {
  const double chord = std::min(orient::norm(a - b), orient::norm(a + b));
  return 4.0 * std::asin(std::min(1.0, chord / 2.0));
}

// A wiggly drag: 200 small world increments about changing axes.
template <class F>
void wiggle(F&& apply) {
  for (int i = 0; i < 200; ++i) {
    const double t = i * 0.05;
    apply(glm::normalize(glm::dvec3(std::sin(t), std::cos(1.3 * t), 0.4)), 0.6 * kDeg);
  }
}

orient::EulerSequence seq(const char* s) { return *orient::parse_euler_sequence(s); }

TEST(RepState, AllRepresentationsComposeToTheSameRotation) {
  orient::Quat<double> expected = orient::identity_quat<double>();
  wiggle([&](glm::dvec3 axis, double angle) {
    expected = orient::hamilton(orient::quat_from_axis_angle(orient::AxisAngle<double>{axis, angle}), expected);
  });
  for (app::Rep r : app::kAllReps) {
    app::RepState s;
    s.select(r);
    wiggle([&](glm::dvec3 axis, double angle) { s.apply_world_increment(axis, angle); });
    // Euler integrates the rate relation (midpoint rule), the others are exact products.
    const double tol = r == app::Rep::Euler ? 1e-5 : 1e-12;
    EXPECT_LT(angle_between(s.rotation(), expected), tol) << app::rep_name(r);
  }
}

TEST(RepState, IncrementsAreInWorldCoordinates) {
  // Turn about world y first by 90°: the nose (+z) goes to +x. Then about world x by 90°: a vector
  // on the x axis does not move, whatever the body's own axes are.
  for (app::Rep r : app::kAllReps) {
    app::RepState s;
    s.select(r);
    for (int i = 0; i < 90; ++i) s.apply_world_increment({0, 1, 0}, kDeg);
    for (int i = 0; i < 90; ++i) s.apply_world_increment({1, 0, 0}, kDeg);
    const glm::dvec3 nose = s.body_matrix() * glm::dvec3(0, 0, 1);
    EXPECT_NEAR(nose.x, 1.0, 1e-5) << app::rep_name(r);
  }
}

TEST(RepState, MatrixStoresNineNumbersAndComposesByMultiplication) {
  app::RepState s;
  s.select(app::Rep::Matrix);
  s.apply_world_increment({0, 0, 1}, kPi / 2);
  const orient::Mat3<double>& R = s.matrix();
  EXPECT_NEAR(R[0][1], 1.0, 1e-15);  // first column u = R e_x = e_y
  EXPECT_EQ(app::rep_storage(app::Rep::Matrix), 9);
}

TEST(RepState, UnnormalizedMatrixDriftsAndReorthonormalizeFixesIt) {
  app::RepState drift, fixed;
  drift.select(app::Rep::Matrix);
  fixed.select(app::Rep::Matrix);
  fixed.reorthonormalize = true;
  for (int i = 0; i < 20000; ++i) {
    const glm::dvec3 axis = glm::normalize(glm::dvec3(1.0, std::sin(i * 0.1), 0.3));
    drift.apply_world_increment(axis, 0.7 * kDeg);
    fixed.apply_world_increment(axis, 0.7 * kDeg);
  }
  EXPECT_GT(drift.orthonormality_error(), 1e-14);
  EXPECT_LT(fixed.orthonormality_error(), 1e-15 * 10);
  EXPECT_LT(fixed.orthonormality_error(), drift.orthonormality_error());
}

TEST(RepState, QuaternionNormDriftsUnlessNormalized) {
  app::RepState drift, fixed;
  drift.select(app::Rep::Quaternion);
  fixed.select(app::Rep::Quaternion);
  fixed.normalize_quat = true;
  for (int i = 0; i < 20000; ++i) {
    drift.apply_world_increment(glm::normalize(glm::dvec3(0.2, 1.0, std::cos(i * 0.1))), 0.7 * kDeg);
    fixed.apply_world_increment(glm::normalize(glm::dvec3(0.2, 1.0, std::cos(i * 0.1))), 0.7 * kDeg);
  }
  EXPECT_NE(drift.quat_norm(), 1.0);
  EXPECT_NEAR(fixed.quat_norm(), 1.0, 1e-15);
}

TEST(RepState, SwitchingRepresentationKeepsTheOrientation) {
  app::RepState s;
  s.select(app::Rep::Quaternion);
  wiggle([&](glm::dvec3 axis, double angle) { s.apply_world_increment(axis, angle); });
  const orient::Quat<double> before = s.rotation();
  for (app::Rep r : {app::Rep::Euler, app::Rep::Matrix, app::Rep::AxisAngle, app::Rep::Quaternion, app::Rep::Euler}) {
    s.select(r);
    EXPECT_EQ(s.rep(), r);
    EXPECT_LT(angle_between(s.rotation(), before), 1e-12) << app::rep_name(r);
  }
  s.set_sequence(seq("zxz"));
  EXPECT_LT(angle_between(s.rotation(), before), 1e-12);
  EXPECT_EQ(s.sequence(), seq("zxz"));
}

TEST(RepState, EulerAnglesRaceNearGimbalLock) {
  // ZYX with the middle angle 0.5° short of 90°: a small turn about the body's lost direction
  // makes the first and third angles move many times faster than the airplane turns.
  app::RepState far, near;
  far.select(app::Rep::Euler);
  near.select(app::Rep::Euler);
  far.euler() = {seq("ZYX"), {0.2, 0.3, 0.1}};
  near.euler() = {seq("ZYX"), {0.2, (90.0 - 0.5) * kDeg, 0.1}};
  const glm::dvec3 axis = glm::normalize(glm::dvec3(1, 1, 0));
  far.apply_world_increment(axis, 0.2 * kDeg);
  near.apply_world_increment(axis, 0.2 * kDeg);
  EXPECT_LT(far.last_euler_step().rate_gain, 3.0);
  EXPECT_GT(near.last_euler_step().rate_gain, 20.0);
}

TEST(RepState, EulerAtExactLockJumpsButFollowsTheRotation) {
  app::RepState s;
  s.select(app::Rep::Euler);
  s.euler() = {seq("ZYX"), {0.2, kPi / 2, 0.1}};
  const orient::Quat<double> before = s.rotation();
  s.apply_world_increment({0, 1, 0}, 1.0 * kDeg);  // world y = the body's lost direction here
  EXPECT_TRUE(s.last_euler_step().jumped);
  const orient::Quat<double> expected =
      orient::hamilton(orient::quat_from_axis_angle(orient::AxisAngle<double>{{0, 1, 0}, 1.0 * kDeg}), before);
  EXPECT_LT(angle_between(s.rotation(), expected), 1e-9);
}

TEST(RepState, AxisAngleComposesThroughConversionAndKeepsUnitAxis) {
  app::RepState s;
  s.select(app::Rep::AxisAngle);
  s.apply_world_increment({0, 0, 1}, 0.5);
  s.apply_world_increment({0, 0, 1}, 0.25);
  EXPECT_NEAR(s.axis_angle().angle, 0.75, 1e-15);
  EXPECT_NEAR(s.axis_angle().axis.z, 1.0, 1e-15);
  EXPECT_EQ(app::rep_storage(app::Rep::AxisAngle), 4);
}

TEST(RepState, UnnormalizedQuaternionIsDrawnAsTheSlideFormulaGivesIt) {
  app::RepState s;
  s.select(app::Rep::Quaternion);
  s.quat() = {2.0, 0.0, 0.0, 0.0};  // ‖q‖ = 2: the slide's formula assumes a unit q
  EXPECT_NEAR(s.quat_norm(), 2.0, 1e-15);
  EXPECT_NEAR(s.body_matrix()[0][0], 1.0, 1e-15);  // w does not enter the diagonal...
  s.quat() = {0.0, 2.0, 0.0, 0.0};
  EXPECT_NEAR(s.body_matrix()[1][1], 1.0 - 8.0, 1e-15);  // ...but x does: 1 − 2x² − 2z² = −7
  EXPECT_NEAR(std::abs(s.rotation().x), 1.0, 1e-15);     // while the nearest rotation is fine
}

}  // namespace

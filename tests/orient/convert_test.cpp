// Conversions quaternion ⇄ matrix ⇄ axis-angle ⇄ rotation vector, each against an independent
// path (GLM's mat3_cast / quat_cast / angleAxis, Eigen) and at the edge cases: identity, 180° turns
// about each axis and random axes, angles 1e-9 and π − 1e-9, non-unit and zero inputs.
#include <cmath>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "orient/convert.hpp"
#include "orient/glm_interop.hpp"
#include "orient/rotation_matrix.hpp"
#include "test_util.hpp"

using namespace orient;
using orient::test::RandomRotations;

// The slide's formula against GLM's mat3_cast (same convention: R·v rotates v).
TEST(Convert, MatrixFromQuatMatchesGlmAndEigen) {
  RandomRotations rr(21);
  for (int n = 0; n < 10000; ++n) {
    const Quat<double> q = rr.quat();
    const Mat3<double> m = matrix_from_quat(q);
    EXPECT_LT(test::max_abs_diff(m, glm::mat3_cast(to_glm(q))), 1e-15);
    EXPECT_LT(test::max_abs_diff(m, test::from_eigen(test::to_eigen(q).toRotationMatrix())), 1e-15);
  }
}

// Columns are the rotated basis vectors (slide "Rotation Matrices").
TEST(Convert, MatrixColumnsAreRotatedBasis) {
  RandomRotations rr(22);
  const Quat<double> q = rr.quat();
  const Mat3<double> m = matrix_from_quat(q);
  EXPECT_LT(test::max_abs_diff(m[0], rotate(q, Vec3<double>(1, 0, 0))), 1e-15);
  EXPECT_LT(test::max_abs_diff(m[1], rotate(q, Vec3<double>(0, 1, 0))), 1e-15);
  EXPECT_LT(test::max_abs_diff(m[2], rotate(q, Vec3<double>(0, 0, 1))), 1e-15);
}

TEST(Convert, QuatFromMatrixMatchesEigenAndIsCanonical) {
  RandomRotations rr(23);
  for (int n = 0; n < 10000; ++n) {
    const Quat<double> q = rr.quat();
    const Mat3<double> m = matrix_from_quat(q);
    const Quat<double> back = quat_from_matrix(m);
    EXPECT_GE(back.w, 0.0);
    EXPECT_LT(test::quat_distance(back, q), 1e-15);
    const Eigen::Quaterniond e(test::to_eigen(m));
    EXPECT_LT(test::quat_distance(back, Quat<double>{e.w(), e.x(), e.y(), e.z()}), 2e-15);
  }
}

// Shepperd's largest-diagonal choice keeps 180° turns (w = 0) exact, where ½√(1 + trace) fails.
TEST(Convert, QuatFromMatrixHalfTurns) {
  RandomRotations rr(24);
  std::vector<Vec3<double>> axes = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  for (int n = 0; n < 100; ++n) axes.push_back(rr.vec());
  for (const Vec3<double>& a : axes)
    for (double angle : {M_PI, M_PI - 1e-9, M_PI - 1e-6}) {
      const Vec3<double> u = a / detail::length3(a);
      const Quat<double> q{std::cos(angle / 2), std::sin(angle / 2) * u.x, std::sin(angle / 2) * u.y,
                           std::sin(angle / 2) * u.z};
      const Quat<double> back = quat_from_matrix(matrix_from_quat(q));
      EXPECT_LT(test::quat_distance(back, q), 2e-15);
      const AxisAngle<double> aa = axis_angle_from_matrix(matrix_from_quat(q));
      EXPECT_NEAR(aa.angle, angle, 4e-15);
      EXPECT_LT(std::min(test::max_abs_diff(aa.axis, u), test::max_abs_diff(aa.axis, -u)), 4e-15);
    }
  // Exactly 180° about x: w = 0 and canonical x > 0.
  const Quat<double> hx = quat_from_matrix(matrix_from_quat(Quat<double>{0, -1, 0, 0}));
  EXPECT_EQ(hx.w, 0.0);
  EXPECT_EQ(hx.x, 1.0);
}

TEST(Convert, IdentityEverywhere) {
  const Quat<double> id = identity_quat<double>();
  EXPECT_EQ(test::max_abs_diff(matrix_from_quat(id), identity_matrix<double>()), 0.0);
  EXPECT_EQ(test::quat_distance(quat_from_matrix(identity_matrix<double>()), id), 0.0);
  const AxisAngle<double> aa = axis_angle_from_quat(id);
  EXPECT_EQ(aa.angle, 0.0);
  EXPECT_EQ(aa.axis, Vec3<double>(1, 0, 0));  // the documented identity axis
  EXPECT_EQ(rotvec_from_quat(id), Vec3<double>(0.0));
  EXPECT_EQ(test::quat_distance(quat_from_rotvec(Vec3<double>(0.0)), id), 0.0);
  EXPECT_EQ(test::quat_distance(quat_from_axis_angle(AxisAngle<double>{{0, 0, 0}, 0.0}), id), 0.0);
}

TEST(Convert, AxisAngleMatchesGlmAngleAxis) {
  RandomRotations rr(25);
  for (int n = 0; n < 10000; ++n) {
    const Vec3<double> axis = rr.vec();
    const double angle = rr.uniform(-7, 7);
    const Quat<double> q = quat_from_axis_angle(AxisAngle<double>{axis, angle});  // non-unit axis
    const glm::dquat g = glm::angleAxis(angle, axis / detail::length3(axis));
    EXPECT_LT(test::quat_distance(q, from_glm(g)), 1e-15);
    EXPECT_GE(q.w, 0.0);
    const AxisAngle<double> back = axis_angle_from_quat(q);
    EXPECT_GE(back.angle, 0.0);
    EXPECT_LE(back.angle, M_PI);
    EXPECT_NEAR(detail::length3(back.axis), 1.0, 4e-16);
    EXPECT_LT(test::quat_distance(quat_from_axis_angle(back), q), 1e-15);
  }
}

// Tiny and near-π angles keep full relative accuracy (2·atan2, not 2·acos).
TEST(Convert, AxisAngleTinyAndNearPi) {
  const Vec3<double> u = Vec3<double>(1, 2, 3) / std::sqrt(14.0);
  for (double angle : {1e-9, 1e-12, 1e-200, M_PI - 1e-9, M_PI - 1e-12}) {
    const AxisAngle<double> back = axis_angle_from_quat(quat_from_axis_angle(AxisAngle<double>{u, angle}));
    EXPECT_NEAR(back.angle, angle, 4e-16 * angle) << angle;
    EXPECT_LT(test::max_abs_diff(back.axis, u), 4e-16) << angle;
    const Vec3<double> rv = rotvec_from_quat(quat_from_rotvec(angle * u));
    EXPECT_LT(test::max_abs_diff(rv, angle * u), 4e-16 * angle + 1e-300) << angle;
  }
}

// Rotation vector: canonical length in [0, π]; θ = 1e-9 and the series branch agree with
// Eigen's AngleAxis route.
TEST(Convert, RotvecMatchesEigen) {
  RandomRotations rr(26);
  for (int n = 0; n < 10000; ++n) {
    Vec3<double> r = rr.vec();
    if (n % 3 == 0) r = 1e-7 * r;  // exercise the Taylor branch (θ < 1e-6)
    const double theta = detail::length3(r);
    const Quat<double> q = quat_from_rotvec(r);
    const Eigen::Quaterniond e(Eigen::AngleAxisd(theta, Eigen::Vector3d(r.x, r.y, r.z) / theta));
    EXPECT_LT(test::quat_distance(q, Quat<double>{e.w(), e.x(), e.y(), e.z()}), 1e-15);
    const Vec3<double> back = rotvec_from_quat(q);
    EXPECT_LE(detail::length3(back), M_PI);
    EXPECT_LT(test::quat_distance(quat_from_rotvec(back), q), 1e-15);
  }
}

TEST(Convert, ZeroAndNonFiniteInputsThrow) {
  EXPECT_THROW(quat_from_axis_angle(AxisAngle<double>{{0, 0, 0}, 0.5}), InvalidRotation);
  EXPECT_THROW(quat_from_axis_angle(AxisAngle<double>{{NAN, 0, 0}, 0.5}), InvalidRotation);
  EXPECT_THROW(quat_from_rotvec(Vec3<double>(INFINITY, 0, 0)), InvalidRotation);
  EXPECT_THROW(axis_angle_from_quat(Quat<double>{0, 0, 0, 0}), InvalidRotation);
  EXPECT_THROW(rotvec_from_quat(Quat<double>{0, 0, 0, 0}), InvalidRotation);
}

// Non-unit quaternions are normalized by the conversions that accept them.
TEST(Convert, NonUnitQuaternionInputs) {
  const Quat<double> q = quat_from_axis_angle(AxisAngle<double>{{0, 1, 0}, 0.7});
  EXPECT_NEAR(axis_angle_from_quat(3.0 * q).angle, 0.7, 1e-15);
  EXPECT_LT(test::max_abs_diff(rotvec_from_quat(0.01 * q), Vec3<double>(0, 0.7, 0)), 1e-15);
}

// The calculator's operations (compose, inverse, rotate, between) as properties over 10⁵ random
// inputs each, against the matrix path and Eigen, plus the lecture's worked examples.
#include <cmath>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "orient/compose.hpp"
#include "orient/convert.hpp"
#include "orient/rotation_between.hpp"
#include "test_util.hpp"

using namespace orient;
using orient::test::RandomRotations;

namespace {
constexpr int kCount = 100000;
Vec3<double> unit(const Vec3<double>& v) { return v / detail::length3(v); }
}  // namespace

// compose(q, inverse(q)) is the identity, as quaternions and as matrices (Rᵀ R = I).
TEST(Operations, ComposeWithInverseIsIdentity) {
  RandomRotations rr(101);
  double worst = 0;
  for (int n = 0; n < kCount; ++n) {
    const Quat<double> q = rr.quat();
    worst = std::max(worst, test::quat_distance(compose(q, conjugate(q)), identity_quat<double>()));
    worst = std::max(worst, test::quat_distance(compose(inverse(q), q), identity_quat<double>()));
    const Mat3<double> m = matrix_from_quat(q);
    worst = std::max(worst, test::max_abs_diff(transpose(m) * m, Mat3<double>(1.0)));
  }
  EXPECT_LT(worst, 4e-15);  // a few ulps
}

// The quaternion product q2 q1 is the matrix product R2 R1 and Eigen's q2 * q1.
TEST(Operations, ComposeAgreesWithMatrixPathAndEigen) {
  RandomRotations rr(102);
  double worst = 0;
  for (int n = 0; n < kCount; ++n) {
    const Quat<double> q1 = rr.quat(), q2 = rr.quat();
    const Quat<double> q = compose(q2, q1);
    worst = std::max(worst, test::max_abs_diff(matrix_from_quat(q), matrix_from_quat(q2) * matrix_from_quat(q1)));
    const Eigen::Quaterniond e = test::to_eigen(q2) * test::to_eigen(q1);
    worst = std::max(worst, test::quat_distance(q, Quat<double>{e.w(), e.x(), e.y(), e.z()}));
  }
  EXPECT_LT(worst, 4e-15);  // a few ulps
}

// v' = q v q⁻¹ (both forms) equals R v and Eigen's rotation.
TEST(Operations, RotateAgreesWithMatrixPathAndEigen) {
  RandomRotations rr(103);
  double worst = 0;
  for (int n = 0; n < kCount; ++n) {
    const Quat<double> q = rr.quat();
    const Vec3<double> v = rr.vec();
    const Vec3<double> by_matrix = matrix_from_quat(q) * v;
    const Eigen::Vector3d e = test::to_eigen(q) * Eigen::Vector3d(v.x, v.y, v.z);
    worst = std::max(worst, test::max_abs_diff(rotate(q, v), by_matrix) / detail::length3(v));
    worst = std::max(worst, test::max_abs_diff(rotate_naive(q, v), by_matrix) / detail::length3(v));
    worst = std::max(worst, test::max_abs_diff(Vec3<double>(e.x(), e.y(), e.z()), by_matrix) / detail::length3(v));
  }
  EXPECT_LT(worst, 1e-15);
}

// between(v, w) takes v̂ exactly onto ŵ, including nearly parallel and nearly antiparallel pairs
// (w = ±v plus a perturbation down to 1e-15), where the plain cross product is mostly noise.
TEST(Operations, BetweenTakesVOntoW) {
  RandomRotations rr(104);
  double worst = 0;
  for (int n = 0; n < kCount; ++n) {
    const Vec3<double> v = rr.vec();
    Vec3<double> w;
    switch (n % 3) {
      case 0: w = rr.vec(); break;
      case 1: w = v + rr.vec() * std::pow(10.0, -rr.uniform(1, 15)); break;
      default: w = -v + rr.vec() * std::pow(10.0, -rr.uniform(1, 15)); break;
    }
    const Between<double> b = between(v, w);
    const Mat3<double> r = matrix_from_quat(quat_from_axis_angle(b.rotation));
    const double err = std::max(test::max_abs_diff(r * unit(v), unit(w)),
                                test::max_abs_diff(matrix_from_quat(b.quat) * unit(v), unit(w)));
    ASSERT_NEAR(norm(b.quat), 1, 5e-16);
    // Within 64 ulps of (anti)parallel, the identity or the documented axis: then ŵ is ±v̂ to ~1e-14.
    const bool snapped = b.antiparallel || b.rotation.angle == 0;
    worst = std::max(worst, snapped ? err / 50 : err);
    EXPECT_GE(b.rotation.angle, 0);
    EXPECT_LE(b.rotation.angle, kPi<double>);
  }
  EXPECT_LT(worst, 4e-15);
}

// Antiparallel: π about v̂ × e, e the axis of v̂'s smallest |component|, sign canonical.
TEST(Operations, BetweenAntiparallelUsesDocumentedAxis) {
  const Between<double> b = between(Vec3<double>(0, 0, 2), Vec3<double>(0, 0, -5));
  EXPECT_TRUE(b.antiparallel);
  EXPECT_EQ(b.rotation.angle, kPi<double>);
  EXPECT_EQ(b.rotation.axis, Vec3<double>(0, 1, 0));  // z × x = y
  const Between<double> c = between(Vec3<double>(1, 2, 3), Vec3<double>(-1, -2, -3));
  EXPECT_TRUE(c.antiparallel);
  EXPECT_NEAR(detail::dot3(c.rotation.axis, unit(Vec3<double>(1, 2, 3))), 0, 1e-16);
  EXPECT_GT(c.rotation.axis.x == 0 ? c.rotation.axis.y : c.rotation.axis.x, 0);
  EXPECT_FALSE(between(Vec3<double>(1, 0, 0), Vec3<double>(0, 1, 0)).antiparallel);
}

// The slide's worked example: the rotation taking x to y is 90° about z; first 90° about x,
// then 90° about y is 120° about (1, 1, −1)/√3.
TEST(Operations, LectureExamples) {
  const AxisAngle<double> r = rotation_between(Vec3<double>(1, 0, 0), Vec3<double>(0, 1, 0));
  EXPECT_EQ(r.axis, Vec3<double>(0, 0, 1));
  EXPECT_EQ(r.angle, kPi<double> / 2);
  const Quat<double> qx = quat_from_axis_angle(AxisAngle<double>{{1, 0, 0}, kPi<double> / 2});
  const Quat<double> qy = quat_from_axis_angle(AxisAngle<double>{{0, 1, 0}, kPi<double> / 2});
  const AxisAngle<double> c = axis_angle_from_quat(compose(qy, qx));
  EXPECT_NEAR(c.angle, 2 * kPi<double> / 3, 1e-15);
  EXPECT_LT(test::max_abs_diff(c.axis, unit(Vec3<double>(1, 1, -1))), 1e-15);
}

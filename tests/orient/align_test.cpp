// Wahba's problem by SVD with the determinant correction, against Eigen's SVD (Kabsch).
#include <cmath>

#include <gtest/gtest.h>

#include <Eigen/SVD>

#include "orient/align.hpp"
#include "orient/convert.hpp"
#include "test_util.hpp"

using namespace orient;
using orient::test::RandomRotations;

// Noise-free pairs b = R a: align recovers R (2 to 6 pairs of random lengths). The problem's own
// condition is σ₁/σ₂ of B (rounding in B moves R by ~ε σ₁/σ₂), so the error is measured in it.
TEST(Align, RecoversKnownRotationFromNoiseFreePairs) {
  RandomRotations rr(301);
  double worst = 0;
  for (int n = 0; n < 100000; ++n) {
    const Mat3<double> r = matrix_from_quat(rr.quat());
    WahbaSolver<double> solver;
    Eigen::Matrix3d b = Eigen::Matrix3d::Zero();
    const int pairs = 2 + n % 5;
    for (int i = 0; i < pairs; ++i) {
      const Vec3<double> a = rr.vec() * rr.uniform(0.1, 10), ra = r * a;
      const double w = rr.uniform(0.1, 2);
      solver.add(a, ra, w);
      b += w * Eigen::Vector3d(ra.x, ra.y, ra.z) * Eigen::Vector3d(a.x, a.y, a.z).transpose();
    }
    const Eigen::Vector3d sigma = Eigen::JacobiSVD<Eigen::Matrix3d>(b).singularValues();
    const Alignment<double> got = solver.solve();
    ASSERT_TRUE(got.unique) << n;
    worst = std::max(worst, test::max_abs_diff(got.rotation, r) / (sigma(0) / sigma(1)));
  }
  EXPECT_LT(worst, 1e-14);
  RecordProperty("worst_error_per_condition", std::to_string(worst));
}

// Noisy pairs: the same rotation as Eigen's Kabsch solution (JacobiSVD with the sign fix), and a
// rotation (det +1) even when the best orthogonal fit is a reflection.
TEST(Align, MatchesEigenKabschOnNoisyPairs) {
  RandomRotations rr(302);
  for (int n = 0; n < 5000; ++n) {
    const Mat3<double> r = matrix_from_quat(rr.quat());
    WahbaSolver<double> solver;
    Eigen::Matrix3d b = Eigen::Matrix3d::Zero();
    const bool reflect = n % 10 == 0;  // pairs from a reflection: the correction must act
    for (int i = 0; i < 6; ++i) {
      const Vec3<double> a = rr.vec();
      Vec3<double> t = r * a + rr.vec() * 0.3;
      if (reflect) t.z = -t.z;
      const double w = rr.uniform(0.1, 2);
      solver.add(a, t, w);
      b += w * Eigen::Vector3d(t.x, t.y, t.z) * Eigen::Vector3d(a.x, a.y, a.z).transpose();
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(b, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
    d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
    const Eigen::Matrix3d ref = svd.matrixU() * d * svd.matrixV().transpose();
    const Alignment<double> got = solver.solve();
    ASSERT_LT(test::max_abs_diff(got.rotation, test::from_eigen(ref)), 1e-10) << n;
    ASSERT_NEAR(determinant(got.rotation), 1, 1e-14);
  }
}

// One pair (or all parallel): a rotation that fits, flagged not unique.
TEST(Align, FewerThanTwoNonParallelPairsIsNotUnique) {
  RandomRotations rr(303);
  for (int n = 0; n < 1000; ++n) {
    const Mat3<double> r = matrix_from_quat(rr.quat());
    const Vec3<double> a = rr.vec();
    WahbaSolver<double> solver;
    solver.add(a, r * a);
    if (n % 2) solver.add(-3.0 * a, r * (-3.0 * a));
    const Alignment<double> got = solver.solve();
    EXPECT_FALSE(got.unique);
    EXPECT_LT(test::max_abs_diff(got.rotation * a, r * a), 1e-13);
    EXPECT_NEAR(determinant(got.rotation), 1, 1e-14);
    EXPECT_LT(test::max_abs_diff(transpose(got.rotation) * got.rotation, Mat3<double>(1.0)), 1e-14);
  }
  EXPECT_THROW(WahbaSolver<double>().solve(), InvalidRotation);
}

// The lecture's frame example: x onto y and y onto −x is 90° about z.
TEST(Align, LectureExample) {
  WahbaSolver<double> solver;
  solver.add(Vec3<double>(1, 0, 0), Vec3<double>(0, 1, 0));
  solver.add(Vec3<double>(0, 1, 0), Vec3<double>(-1, 0, 0));
  const AxisAngle<double> aa = axis_angle_from_matrix(solver.solve().rotation);
  EXPECT_NEAR(aa.angle, kPi<double> / 2, 1e-15);
  EXPECT_LT(test::max_abs_diff(aa.axis, Vec3<double>(0, 0, 1)), 1e-15);
}

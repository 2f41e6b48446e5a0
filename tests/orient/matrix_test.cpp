// Rotation matrices: composition, rotation, validation, the polar factor (against Eigen's SVD).
#include <cmath>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "orient/convert.hpp"
#include "orient/rotation_matrix.hpp"
#include "test_util.hpp"

using namespace orient;
using orient::test::RandomRotations;

TEST(Matrix, ComposeAndRotateMatchEigen) {
  RandomRotations rr(31);
  for (int n = 0; n < 1000; ++n) {
    const Mat3<double> a = matrix_from_quat(rr.quat()), b = matrix_from_quat(rr.quat());
    const Vec3<double> v = rr.vec();
    EXPECT_LT(test::max_abs_diff(compose(a, b), test::from_eigen(test::to_eigen(a) * test::to_eigen(b))), 1e-15);
    const Eigen::Vector3d ev = test::to_eigen(a) * Eigen::Vector3d(v.x, v.y, v.z);
    EXPECT_LT(test::max_abs_diff(rotate(a, v), Vec3<double>(ev.x(), ev.y(), ev.z())), 1e-15);
    EXPECT_LT(test::max_abs_diff(compose(inverse(a), a), identity_matrix<double>()), 4e-15);
    EXPECT_NEAR(determinant(a), 1.0, 4e-15);
  }
}

TEST(Matrix, SkewIsCrossProduct) {
  const Vec3<double> w(0.3, -1.2, 2.0), v(1.5, 0.25, -0.75);
  EXPECT_LT(test::max_abs_diff(skew(w) * v, detail::cross3(w, v)), 1e-16);
}

TEST(Matrix, OrthonormalityErrorAndValidation) {
  RandomRotations rr(32);
  const Mat3<double> r = matrix_from_quat(rr.quat());
  EXPECT_LT(orthonormality_error(r), 1e-15);
  EXPECT_NO_THROW(validate_rotation_matrix(r));
  Mat3<double> scaled = 1.1 * r;  // ‖RᵀR − I‖_F = √3 · 0.21
  EXPECT_NEAR(orthonormality_error(scaled), std::sqrt(3.0) * 0.21, 1e-14);
  try {
    validate_rotation_matrix(scaled);
    ADD_FAILURE() << "expected InvalidRotation";
  } catch (const InvalidRotation& e) {
    EXPECT_NE(std::string(e.what()).find("not a rotation"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0.36"), std::string::npos) << e.what();
  }
  Mat3<double> reflection = r;
  reflection[0] = -reflection[0];
  EXPECT_LT(orthonormality_error(reflection), 1e-15);
  EXPECT_THROW(validate_rotation_matrix(reflection), InvalidRotation);
  Mat3<double> nan = r;
  nan[1][1] = NAN;
  EXPECT_THROW(validate_rotation_matrix(nan), InvalidRotation);
  // The 1e-6 tolerance: just inside passes, just outside fails.
  Mat3<double> near = r;
  near[0] = (1 + 4e-7) * near[0];  // error ≈ 8e-7
  EXPECT_NO_THROW(validate_rotation_matrix(near));
  near[0] = (1 + 6e-7) / (1 + 4e-7) * near[0];
  EXPECT_THROW(validate_rotation_matrix(near), InvalidRotation);
}

// The polar factor U Vᵀ equals Eigen's JacobiSVD result, is a rotation, and fixes rotations.
TEST(Matrix, NearestRotationIsThePolarFactor) {
  RandomRotations rr(33);
  for (int n = 0; n < 2000; ++n) {
    const Mat3<double> r = matrix_from_quat(rr.quat());
    Mat3<double> noisy = r;
    const double amp = n % 2 ? 1e-3 : 0.3;
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) noisy[c][k] += amp * rr.uniform(-1, 1);
    if (determinant(noisy) <= 0) continue;
    const Mat3<double> p = nearest_rotation(noisy);
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(test::to_eigen(noisy), Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Mat3<double> ref = test::from_eigen(svd.matrixU() * svd.matrixV().transpose());
    EXPECT_LT(test::max_abs_diff(p, ref), 1e-13);
    EXPECT_LT(orthonormality_error(p), 4e-15);
    EXPECT_GT(determinant(p), 0);
    EXPECT_LT(test::max_abs_diff(nearest_rotation(r), r), 1e-15);
  }
}

TEST(Matrix, NearestRotationRejectsReflectionsAndSingular) {
  Mat3<double> reflection(1.0);
  reflection[2][2] = -1;
  EXPECT_THROW(nearest_rotation(reflection), InvalidRotation);
  Mat3<double> singular(1.0);
  singular[2] = Vec3<double>(0.0);
  EXPECT_THROW(nearest_rotation(singular), InvalidRotation);
  EXPECT_THROW(nearest_rotation(Mat3<double>(0.0)), InvalidRotation);
}

TEST(Matrix, ReorthonormalizeConvergesToThePolarFactor) {
  RandomRotations rr(34);
  for (int n = 0; n < 500; ++n) {
    Mat3<double> m = matrix_from_quat(rr.quat());
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) m[c][k] += 1e-4 * rr.uniform(-1, 1);
    const Mat3<double> x = reorthonormalize(m);
    EXPECT_LT(orthonormality_error(x), 2e-15);
    EXPECT_LT(test::max_abs_diff(x, nearest_rotation(m)), 1e-14);
  }
}

// A half turn (w = 0) comes out canonical whichever component is the largest: the first non-zero of
// x, y, z positive (the y and z branches of Shepperd's method would otherwise keep x's sign as found).
TEST(Matrix, HalfTurnsGiveTheCanonicalQuaternion) {
  const Vec3<double> axes[] = {{-0.6, 0.8, 0.0}, {0.0, -0.6, 0.8}, {-0.36, 0.48, 0.8}, {0.0, 0.0, -1.0}, {-1.0, 0.0, 0.0}};
  for (const Vec3<double>& r : axes) {
    Mat3<double> m;  // R = 2 r rᵀ − I, symmetric as a half turn's matrix is
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) m[c][k] = 2.0 * r[c] * r[k] - (c == k ? 1.0 : 0.0);
    const Quat<double> q = quat_from_matrix(m);
    EXPECT_EQ(q.w, 0.0);
    const double first = q.x != 0.0 ? q.x : q.y != 0.0 ? q.y : q.z;
    EXPECT_GT(first, 0.0) << "axis " << r.x << ' ' << r.y << ' ' << r.z;
    EXPECT_LT(test::max_abs_diff(matrix_from_quat(q), m), 1e-15);
  }
}

// The chordal L2 mean (Markley 2007) and its 4×4 Jacobi eigensolver, against Eigen.
#include <cmath>

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "orient/convert.hpp"
#include "orient/mean.hpp"
#include "test_util.hpp"

using namespace orient;
using orient::test::RandomRotations;

TEST(SymEigen4, MatchesEigenOnRandomSymmetricMatrices) {
  RandomRotations rr(201);
  for (int n = 0; n < 20000; ++n) {
    Sym4<double> a{};
    Eigen::Matrix4d e;
    for (int r = 0; r < 4; ++r)
      for (int c = r; c < 4; ++c) a[r][c] = a[c][r] = e(r, c) = e(c, r) = rr.uniform(-1, 1) * (n % 2 ? 1e-3 : 1e3);
    const Eigen4<double> mine = eigen_symmetric4(a);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> ref(e);
    std::array<double, 4> sorted = mine.values;
    std::sort(sorted.begin(), sorted.end());
    const double scale = e.norm();
    for (int k = 0; k < 4; ++k) ASSERT_NEAR(sorted[k], ref.eigenvalues()(k), 1e-14 * scale) << n;
    // A v = λ v and VᵀV = I.
    for (int k = 0; k < 4; ++k) {
      Eigen::Vector4d v;
      for (int r = 0; r < 4; ++r) v(r) = mine.vectors[r][k];
      ASSERT_LT((e * v - mine.values[k] * v).norm(), 1e-14 * scale) << n;
      ASSERT_NEAR(v.norm(), 1, 4e-15);  // a few ulps after up to ~50 rotations
    }
  }
}

// The mean of copies of one rotation (either sign, any weights) is that rotation.
TEST(ChordalMean, OfCopiesIsThatRotation) {
  RandomRotations rr(202);
  double worst = 0;
  for (int n = 0; n < 100000; ++n) {
    const Quat<double> q = rr.quat();
    ChordalMean<double> mean;
    const int copies = 1 + n % 4;
    for (int i = 0; i < copies; ++i) mean.add(i % 2 ? negate(q) : q, rr.uniform(0.1, 10));
    const auto result = mean.result();
    worst = std::max(worst, test::quat_distance(result.mean, q));
    ASSERT_GE(result.mean.w, 0);
  }
  EXPECT_LT(worst, 1e-15);
}

// Against Eigen's eigensolver on the same M, and the defining property: no rotation has a smaller
// Σ wᵢ ‖R − Rᵢ‖²_F than the mean (checked against small perturbations of it).
TEST(ChordalMean, MatchesEigenAndMinimizesChordalDistance) {
  RandomRotations rr(203);
  for (int n = 0; n < 2000; ++n) {
    ChordalMean<double> mean;
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    std::vector<Quat<double>> qs;
    std::vector<double> ws;
    const Quat<double> centre = rr.quat();
    for (int i = 0; i < 5; ++i) {
      const Quat<double> q = normalized(centre + rr.uniform(0.05, 0.8) * rr.quat());
      const double w = rr.uniform(0, 3);
      mean.add(q, w);
      const Eigen::Vector4d v(q.w, q.x, q.y, q.z);
      m += w * v * v.transpose();
      qs.push_back(q);
      ws.push_back(w);
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> ref(m);
    const Eigen::Vector4d top = ref.eigenvectors().col(3);
    const Quat<double> got = mean.result().mean;
    ASSERT_LT(test::quat_distance(got, Quat<double>{top(0), top(1), top(2), top(3)}), 1e-12) << n;
    const auto cost = [&](const Quat<double>& q) {
      double s = 0;
      for (std::size_t i = 0; i < qs.size(); ++i) {
        const Mat3<double> d = matrix_from_quat(q) - matrix_from_quat(qs[i]);
        for (int c = 0; c < 3; ++c) s += ws[i] * glm::dot(d[c], d[c]);
      }
      return s;
    };
    const double best = cost(got);
    for (int k = 0; k < 4; ++k) ASSERT_LE(best, cost(normalized(got + 1e-4 * rr.quat())) + 1e-12);
  }
}

TEST(ChordalMean, LectureExampleAndErrors) {
  ChordalMean<double> mean;
  mean.add(identity_quat<double>());
  mean.add(quat_from_axis_angle(AxisAngle<double>{{0, 0, 1}, kPi<double> / 2}));
  const AxisAngle<double> aa = axis_angle_from_quat(mean.result().mean);
  EXPECT_NEAR(aa.angle, kPi<double> / 4, 1e-15);
  EXPECT_LT(test::max_abs_diff(aa.axis, Vec3<double>(0, 0, 1)), 1e-15);
  // 180° apart: no unique mean.
  ChordalMean<double> opposite;
  opposite.add(identity_quat<double>());
  opposite.add(Quat<double>{0, 1, 0, 0});
  EXPECT_LT(opposite.result().gap, 1e-12);
  EXPECT_THROW(ChordalMean<double>().result(), InvalidRotation);
  ChordalMean<double> zero;
  zero.add(identity_quat<double>(), 0.0);
  EXPECT_THROW(zero.result(), InvalidRotation);
  EXPECT_THROW(zero.add(identity_quat<double>(), -1.0), InvalidRotation);
}

// Gimbal analysis: the Euler-rate matrix against finite differences of the rotation for all 24
// conventions and both frames, its determinant and condition number, and the lock geometry.
#include <cmath>

#include <gtest/gtest.h>

#include "orient/convert.hpp"
#include "orient/gimbal.hpp"
#include "test_util.hpp"

using namespace orient;
using orient::test::RandomRotations;

// ω_world from R(a + h·ȧ) R(a − h·ȧ)ᵀ ≈ exp(2h [ω]×).
TEST(Gimbal, RateMatrixMatchesFiniteDifferences) {
  RandomRotations rr(71);
  for (const EulerSequence& s : all_euler_sequences())
    for (int n = 0; n < 50; ++n) {
      const Vec3<double> a(rr.uniform(-3, 3), rr.uniform(-1.4, 1.4) + (is_proper_euler(s) ? 1.6 : 0),
                           rr.uniform(-3, 3));
      const Vec3<double> rates = rr.vec();
      const double h = 1e-6;
      const Mat3<double> rp = matrix_from_euler(Euler<double>{s, a + h * rates});
      const Mat3<double> rm = matrix_from_euler(Euler<double>{s, a - h * rates});
      const Vec3<double> w_world = rotvec_from_matrix(rp * transpose(rm)) / (2 * h);
      const Euler<double> e{s, a};
      EXPECT_LT(test::max_abs_diff(euler_rate_matrix(e, Frame::World) * rates, w_world), 1e-8) << to_string(s);
      const Vec3<double> w_body = transpose(matrix_from_euler(e)) * w_world;
      EXPECT_LT(test::max_abs_diff(euler_rate_matrix(e, Frame::Body) * rates, w_body), 1e-8) << to_string(s);
    }
}

// |det E| = |cos a2| (Tait–Bryan) or |sin a2| (proper); conditioning 1 at the best state, growing
// like 1/distance near lock, +∞ at lock.
TEST(Gimbal, DeterminantAndCondition) {
  RandomRotations rr(72);
  for (const EulerSequence& s : all_euler_sequences()) {
    const bool proper = is_proper_euler(s);
    const double best = proper ? M_PI / 2 : 0.0, lock = proper ? 0.0 : M_PI / 2;
    const double a1 = rr.uniform(-3, 3), a3 = rr.uniform(-3, 3);
    for (double a2 : {0.1, 0.7, 1.3}) {
      const Mat3<double> E = euler_rate_matrix(Euler<double>{s, {a1, a2, a3}});
      EXPECT_NEAR(std::abs(determinant(E)), proper ? std::abs(std::sin(a2)) : std::abs(std::cos(a2)), 1e-15);
    }
    EXPECT_NEAR(euler_rate_condition(euler_rate_matrix(Euler<double>{s, {a1, best, a3}})), 1.0, 1e-14);
    for (double d : {1e-2, 1e-4, 1e-6, 1e-8}) {
      const double c = euler_rate_condition(euler_rate_matrix(Euler<double>{s, {a1, lock + (proper ? d : -d), a3}}));
      // For E = [e1, e2, e3] with e1·e3 = cos(d') the condition number is cot(d/2) ≈ 2/d.
      EXPECT_NEAR(c * d / 2, 1.0, 1e-4) << to_string(s) << " " << d;
    }
    EXPECT_TRUE(std::isinf(euler_rate_condition(euler_rate_matrix(Euler<double>{s, {a1, lock, a3}}))));
  }
}

TEST(Gimbal, AnalysisAtAndNearLock) {
  for (const EulerSequence& s : all_euler_sequences()) {
    const bool proper = is_proper_euler(s);
    const double lock = proper ? M_PI : -M_PI / 2;
    const GimbalAnalysis at = analyze_gimbal(Euler<double>{s, {0.4, lock, -0.2}});
    EXPECT_TRUE(at.locked);
    EXPECT_NEAR(at.distance, 0.0, 1e-16);
    EXPECT_NEAR(at.singular_value, lock, 1e-16);
    EXPECT_NEAR(std::abs(at.alignment), 1.0, 1e-15);  // the first and third axes coincide
    EXPECT_EQ(at.first_axis, s.axes[0]);
    EXPECT_EQ(at.third_axis, s.axes[2]);
    EXPECT_TRUE(std::isinf(at.condition));
    const GimbalAnalysis near = analyze_gimbal(Euler<double>{s, {0.4, lock + (proper ? -1e-3 : 1e-3), -0.2}});
    EXPECT_FALSE(near.locked);
    EXPECT_NEAR(near.distance, 1e-3, 1e-15);
    EXPECT_GT(near.condition, 1e3);
    const GimbalAnalysis far = analyze_gimbal(Euler<double>{s, {0.4, proper ? M_PI / 2 : 0.0, -0.2}});
    EXPECT_NEAR(far.alignment, 0.0, 1e-15);  // first and third axes perpendicular
    EXPECT_NEAR(far.distance, M_PI / 2, 1e-15);
  }
}

TEST(Gimbal, NearestSingularValue) {
  const EulerSequence zyx = *parse_euler_sequence("ZYX"), zxz = *parse_euler_sequence("zxz");
  EXPECT_DOUBLE_EQ(nearest_singular_middle_angle(zyx, 1.0), M_PI / 2);
  EXPECT_DOUBLE_EQ(nearest_singular_middle_angle(zyx, -0.2), -M_PI / 2);
  EXPECT_DOUBLE_EQ(nearest_singular_middle_angle(zxz, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(nearest_singular_middle_angle(zxz, 2.0), M_PI);
  EXPECT_NEAR(gimbal_distance(Euler<double>{zyx, {0, 1.5, 0}}), M_PI / 2 - 1.5, 1e-16);
}

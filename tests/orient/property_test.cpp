// Property tests over 10⁵ random rotations (fixed seed): every conversion pair round-trips within
// 1e-12, composition agrees across representations, vector rotation agrees across representations.
#include <cmath>

#include <gtest/gtest.h>

#include "orient/compose.hpp"
#include "orient/convert.hpp"
#include "test_util.hpp"

using namespace orient;
using orient::test::RandomRotations;

namespace {
constexpr int kCount = 100000;
constexpr double kTol = 1e-12;
}  // namespace

// Each representation → every other → back; compared as rotations (matrices, so q ≡ −q).
TEST(Property, EveryConversionPairRoundTrips) {
  RandomRotations rr(41);
  const auto seqs = all_euler_sequences();
  double worst = 0;
  for (int n = 0; n < kCount; ++n) {
    const Quat<double> q = rr.quat();
    const EulerSequence s = seqs[n % 24];
    const Mat3<double> m = matrix_from_quat(q);
    const AxisAngle<double> aa = axis_angle_from_quat(q);
    const Vec3<double> rv = rotvec_from_quat(q);
    const Euler<double> e = euler_from_quat(q, s).euler;
    // from the matrix
    const double errs[] = {
        test::max_abs_diff(matrix_from_quat(quat_from_matrix(m)), m),
        test::max_abs_diff(matrix_from_euler(euler_from_matrix(m, s).euler), m),
        test::max_abs_diff(matrix_from_axis_angle(axis_angle_from_matrix(m)), m),
        test::max_abs_diff(matrix_from_rotvec(rotvec_from_matrix(m)), m),
        // from the quaternion
        test::quat_distance(quat_from_euler(e), q),
        test::quat_distance(quat_from_axis_angle(aa), q),
        test::quat_distance(quat_from_rotvec(rv), q),
        // from Euler angles
        test::max_abs_diff(euler_from_matrix(matrix_from_euler(e), s).euler.angles, e.angles),
        test::max_abs_diff(euler_from_axis_angle(axis_angle_from_euler(e), s).euler.angles, e.angles),
        test::max_abs_diff(euler_from_rotvec(rotvec_from_euler(e), s).euler.angles, e.angles),
        test::max_abs_diff(matrix_from_euler(euler_from_euler(euler_from_euler(e, seqs[(n + 7) % 24]).euler, s).euler),
                           m),
        // from axis-angle / rotation vector
        test::max_abs_diff(rotvec_from_axis_angle(aa), rv),
        test::max_abs_diff(axis_angle_from_rotvec(rv).axis, aa.axis),
        std::abs(axis_angle_from_rotvec(rv).angle - aa.angle),
        test::max_abs_diff(axis_angle_from_matrix(matrix_from_axis_angle(aa)).axis, aa.axis),
        test::max_abs_diff(rotvec_from_matrix(matrix_from_rotvec(rv)), rv),
    };
    for (double err : errs) worst = std::max(worst, err);
  }
  EXPECT_LT(worst, kTol);
  RecordProperty("worst_round_trip_error", std::to_string(worst));
}

// compose(r2, r1) in every representation gives the same rotation as the matrix product.
TEST(Property, ComposeAgreesAcrossRepresentations) {
  RandomRotations rr(42);
  const auto seqs = all_euler_sequences();
  double worst = 0;
  for (int n = 0; n < kCount; ++n) {
    const Quat<double> q1 = rr.quat(), q2 = rr.quat();
    const EulerSequence s = seqs[n % 24];
    const Mat3<double> ref = compose(matrix_from_quat(q2), matrix_from_quat(q1));
    worst = std::max(worst, test::max_abs_diff(matrix_from_quat(compose(q2, q1)), ref));
    worst = std::max(worst, test::max_abs_diff(
                                matrix_from_axis_angle(compose(axis_angle_from_quat(q2), axis_angle_from_quat(q1))), ref));
    worst = std::max(worst, test::max_abs_diff(matrix_from_euler(compose(euler_from_quat(q2, s).euler,
                                                                         euler_from_quat(q1, s).euler)),
                                               ref));
    // inverses
    worst = std::max(worst, test::max_abs_diff(matrix_from_quat(conjugate(q1)), inverse(matrix_from_quat(q1))));
    worst = std::max(worst, test::max_abs_diff(matrix_from_axis_angle(inverse(axis_angle_from_quat(q1))),
                                               inverse(matrix_from_quat(q1))));
    worst = std::max(worst, test::max_abs_diff(matrix_from_euler(inverse(euler_from_quat(q1, s).euler)),
                                               inverse(matrix_from_quat(q1))));
  }
  EXPECT_LT(worst, kTol);
}

// rotate(r, v) agrees for matrix, quaternion (naive and optimized), axis-angle and Euler.
TEST(Property, RotateAgreesAcrossRepresentations) {
  RandomRotations rr(43);
  const auto seqs = all_euler_sequences();
  double worst = 0;
  for (int n = 0; n < kCount; ++n) {
    const Quat<double> q = rr.quat();
    const Vec3<double> v = rr.vec();
    const Vec3<double> ref = rotate(matrix_from_quat(q), v);
    worst = std::max(worst, test::max_abs_diff(rotate(q, v), ref));
    worst = std::max(worst, test::max_abs_diff(rotate_naive(q, v), ref));
    worst = std::max(worst, test::max_abs_diff(rotate(axis_angle_from_quat(q), v), ref));
    worst = std::max(worst, test::max_abs_diff(rotate(euler_from_quat(q, seqs[n % 24]).euler, v), ref));
  }
  EXPECT_LT(worst, kTol);
}

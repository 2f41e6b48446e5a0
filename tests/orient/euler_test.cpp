// Euler angles, all 24 conventions: parsing, semantics against an independent construction
// (Eigen's AngleAxis products), GLM's eulerAngle*, extraction ranges and round trips, and the
// gimbal-lock rule at and near the singularity.
#include <algorithm>
#include <cmath>
#include <string>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/euler_angles.hpp>
#include <gtest/gtest.h>

#include "orient/convert.hpp"
#include "orient/euler.hpp"
#include "orient/euler_sequence.hpp"
#include "orient/rotation_matrix.hpp"
#include "test_util.hpp"

using namespace orient;
using orient::test::RandomRotations;

namespace {

Eigen::Vector3d eigen_axis(Axis a) {
  return a == Axis::X ? Eigen::Vector3d::UnitX() : (a == Axis::Y ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ());
}

// Independent construction: intrinsic ABC = R_A(a1) R_B(a2) R_C(a3); extrinsic abc = R_c(a3) R_b(a2) R_a(a1).
Mat3<double> reference_matrix(const EulerSequence& s, const Vec3<double>& a) {
  const Eigen::Matrix3d r1 = Eigen::AngleAxisd(a[0], eigen_axis(s.axes[0])).toRotationMatrix();
  const Eigen::Matrix3d r2 = Eigen::AngleAxisd(a[1], eigen_axis(s.axes[1])).toRotationMatrix();
  const Eigen::Matrix3d r3 = Eigen::AngleAxisd(a[2], eigen_axis(s.axes[2])).toRotationMatrix();
  return test::from_eigen(s.intrinsic ? Eigen::Matrix3d(r1 * r2 * r3) : Eigen::Matrix3d(r3 * r2 * r1));
}

EulerSequence seq(const char* s) { return *parse_euler_sequence(s); }

}  // namespace

TEST(EulerSequence, ParsesAllTwentyFour) {
  for (std::string_view n : kEulerSequenceNames) {
    std::string lower(n), upper(n);
    for (char& c : upper) c = static_cast<char>(c - 'x' + 'X');
    const auto e = parse_euler_sequence(lower), i = parse_euler_sequence(upper);
    ASSERT_TRUE(e && i) << n;
    EXPECT_FALSE(e->intrinsic);
    EXPECT_TRUE(i->intrinsic);
    EXPECT_EQ(to_string(*e), lower);
    EXPECT_EQ(to_string(*i), upper);
    EXPECT_EQ(is_proper_euler(*e), lower[0] == lower[2]);
  }
  EXPECT_EQ(all_euler_sequences().size(), 24u);
}

TEST(EulerSequence, RejectsInvalid) {
  for (const char* bad : {"", "x", "xy", "xyzx", "Xyz", "xYz", "xyZ", "xxy", "xyy", "XXZ", "abc", "xwz", "zyx "})
    EXPECT_FALSE(parse_euler_sequence(bad).has_value()) << bad;
}

TEST(EulerSequence, Meaning) {
  const EulerSequence s = seq("ZYX");
  EXPECT_TRUE(s.intrinsic);
  EXPECT_EQ(s.axes[0], Axis::Z);
  EXPECT_EQ(s.axes[1], Axis::Y);
  EXPECT_EQ(s.axes[2], Axis::X);
}

// matrix_from_euler and quat_from_euler against the independent construction, all 24 conventions.
TEST(Euler, SemanticsMatchIndependentConstruction) {
  RandomRotations rr(11);
  for (const EulerSequence& s : all_euler_sequences())
    for (int n = 0; n < 200; ++n) {
      const Vec3<double> a(rr.uniform(-4, 4), rr.uniform(-4, 4), rr.uniform(-4, 4));
      const Mat3<double> ref = reference_matrix(s, a);
      EXPECT_LT(test::max_abs_diff(matrix_from_euler(Euler<double>{s, a}), ref), 2e-15) << to_string(s);
      EXPECT_LT(test::max_abs_diff(matrix_from_quat(quat_from_euler(Euler<double>{s, a})), ref), 4e-15)
          << to_string(s);
    }
}

// Extrinsic xyz about fixed axes equals intrinsic ZYX with the angles reversed (scipy's identity).
TEST(Euler, ExtrinsicIsReversedIntrinsic) {
  const Vec3<double> a(0.3, -0.7, 1.1);
  EXPECT_LT(test::max_abs_diff(matrix_from_euler(Euler<double>{seq("xyz"), a}),
                               matrix_from_euler(Euler<double>{seq("ZYX"), Vec3<double>(a[2], a[1], a[0])})),
            1e-15);
}

// GLM's eulerAngleXYZ(t1, t2, t3) = R_X(t1) R_Y(t2) R_Z(t3): our intrinsic XYZ.
TEST(Euler, MatchesGlmEulerAngles) {
  RandomRotations rr(12);
  for (int n = 0; n < 1000; ++n) {
    const Vec3<double> a(rr.uniform(-3, 3), rr.uniform(-3, 3), rr.uniform(-3, 3));
    const glm::dmat4 xyz = glm::eulerAngleXYZ(a[0], a[1], a[2]);
    const glm::dmat4 zyx = glm::eulerAngleZYX(a[0], a[1], a[2]);
    const glm::dmat4 zxz = glm::eulerAngleZXZ(a[0], a[1], a[2]);
    EXPECT_LT(test::max_abs_diff(matrix_from_euler(Euler<double>{seq("XYZ"), a}), Mat3<double>(xyz)), 2e-15);
    EXPECT_LT(test::max_abs_diff(matrix_from_euler(Euler<double>{seq("ZYX"), a}), Mat3<double>(zyx)), 2e-15);
    EXPECT_LT(test::max_abs_diff(matrix_from_euler(Euler<double>{seq("ZXZ"), a}), Mat3<double>(zxz)), 2e-15);
  }
}

namespace {
void expect_canonical_ranges(const Euler<double>& e) {
  EXPECT_GE(e.angles[0], -M_PI);
  EXPECT_LE(e.angles[0], M_PI);
  EXPECT_GE(e.angles[2], -M_PI);
  EXPECT_LE(e.angles[2], M_PI);
  if (is_proper_euler(e.seq)) {
    EXPECT_GE(e.angles[1], 0.0);
    EXPECT_LE(e.angles[1], M_PI);
  } else {
    EXPECT_GE(e.angles[1], -M_PI / 2);
    EXPECT_LE(e.angles[1], M_PI / 2);
  }
}
}  // namespace

// Random rotations: extraction lands in the canonical ranges, recovers angles that were already
// canonical, and reproduces the rotation.
TEST(Euler, ExtractionRoundTripAndRanges) {
  RandomRotations rr(13);
  for (const EulerSequence& s : all_euler_sequences()) {
    const bool proper = is_proper_euler(s);
    for (int n = 0; n < 2000; ++n) {
      const Vec3<double> a(rr.uniform(-M_PI, M_PI), proper ? rr.uniform(0.01, M_PI - 0.01) : rr.uniform(-1.56, 1.56),
                           rr.uniform(-M_PI, M_PI));
      const Quat<double> q = quat_from_euler(Euler<double>{s, a});
      const EulerExtraction<double> x = euler_from_quat(q, s);
      EXPECT_FALSE(x.gimbal_lock);
      expect_canonical_ranges(x.euler);
      EXPECT_LT(test::max_abs_diff(x.euler.angles, a), 1e-13) << to_string(s);
      const EulerExtraction<double> xm = euler_from_matrix(matrix_from_quat(q), s);
      EXPECT_LT(test::max_abs_diff(xm.euler.angles, a), 1e-13) << to_string(s);
    }
  }
}

// Angles outside the canonical ranges come back canonical and describe the same rotation.
TEST(Euler, NonCanonicalInputsComeBackCanonical) {
  RandomRotations rr(14);
  for (const EulerSequence& s : all_euler_sequences())
    for (int n = 0; n < 500; ++n) {
      const Vec3<double> a(rr.uniform(-10, 10), rr.uniform(-10, 10), rr.uniform(-10, 10));
      const Mat3<double> m = matrix_from_euler(Euler<double>{s, a});
      const EulerExtraction<double> x = euler_from_matrix(m, s);
      expect_canonical_ranges(x.euler);
      EXPECT_LT(test::max_abs_diff(matrix_from_euler(x.euler), m), 4e-15) << to_string(s);
    }
}

// At and near gimbal lock, every convention: a2 within 1e-15 of the truth (asin of a clamped
// element would be off by ~1e-8 here), the rotation reproduced to ~1e-15, and at lock
// (|a2 − singular| ≤ 1e-7) the flag set, a3 = 0 and a1 carrying the rest (which reproduces
// the rotation to within ~2×offset: only a1 ± a3 is well determined there).
TEST(Euler, GimbalLockAllConventions) {
  RandomRotations rr(15);
  for (const EulerSequence& s : all_euler_sequences()) {
    const bool proper = is_proper_euler(s);
    const double singular_values[2] = {proper ? 0.0 : -M_PI / 2, proper ? M_PI : M_PI / 2};
    for (double sv : singular_values)
      for (double offset : {0.0, 1e-10, 1e-8, 1e-6}) {
        const double inward = (sv > 0.1 || (!proper && sv > 0)) ? -1.0 : 1.0;  // stay inside the range
        for (int n = 0; n < 50; ++n) {
          const Vec3<double> a(rr.uniform(-3, 3), sv + inward * offset, rr.uniform(-3, 3));
          const Mat3<double> m = reference_matrix(s, a);
          const EulerExtraction<double> x = euler_from_matrix(m, s);
          expect_canonical_ranges(x.euler);
          EXPECT_NEAR(x.euler.angles[1], a[1], 1e-15 + 1e-15 * std::abs(a[1])) << to_string(s) << " offset " << offset;
          // Forcing a3 = 0 inside the lock band costs O(offset) (the contract, as in scipy).
          const double tol = 2e-15 + (offset <= 1e-7 ? 2.5 * offset : 0.0);
          EXPECT_LT(test::max_abs_diff(matrix_from_euler(x.euler), m), tol) << to_string(s) << " offset " << offset;
          EXPECT_EQ(x.gimbal_lock, offset <= 1e-7) << to_string(s) << " offset " << offset;
          if (offset <= 1e-7) {
            EXPECT_EQ(x.euler.angles[2], 0.0);
          }
          // The same distance on the far side of the singular value (outside the canonical range)
          // comes back inside it, equally close to the singular value.
          const Vec3<double> out(a[0], sv - inward * offset, a[2]);
          const Mat3<double> mo = reference_matrix(s, out);
          const EulerExtraction<double> xo = euler_from_matrix(mo, s);
          expect_canonical_ranges(xo.euler);
          EXPECT_NEAR(std::abs(xo.euler.angles[1] - sv), offset, 1e-15 + 1e-15 * std::abs(sv)) << to_string(s);
          EXPECT_LT(test::max_abs_diff(matrix_from_euler(xo.euler), mo), tol) << to_string(s) << " offset " << offset;
          EXPECT_EQ(xo.gimbal_lock, offset <= 1e-7) << to_string(s) << " offset " << offset;
        }
      }
  }
}

// The degenerate extraction with the quaternion path for exact 90° pitch, e.g. ZYX (0.3, π/2, 0.2):
// only a1 − a3 is determined, so a3 = 0 and a1 = 0.1.
TEST(Euler, GimbalLockExample) {
  const EulerExtraction<double> x =
      euler_from_matrix(matrix_from_euler(Euler<double>{seq("ZYX"), Vec3<double>(0.3, M_PI / 2, 0.2)}), seq("ZYX"));
  EXPECT_TRUE(x.gimbal_lock);
  EXPECT_NEAR(x.euler.angles[0], 0.1, 1e-15);
  EXPECT_NEAR(x.euler.angles[1], M_PI / 2, 1e-15);
  EXPECT_EQ(x.euler.angles[2], 0.0);
}

TEST(Euler, Identity) {
  for (const EulerSequence& s : all_euler_sequences()) {
    const EulerExtraction<double> x = euler_from_quat(identity_quat<double>(), s);
    EXPECT_EQ(x.gimbal_lock, is_proper_euler(s)) << to_string(s);  // proper: a2 = 0 is singular
    EXPECT_LT(test::max_abs_diff(matrix_from_euler(x.euler), identity_matrix<double>()), 1e-16);
  }
}

// 180° turns about each axis in each convention.
TEST(Euler, HalfTurns) {
  for (const EulerSequence& s : all_euler_sequences())
    for (const Vec3<double>& axis : {Vec3<double>(1, 0, 0), Vec3<double>(0, 1, 0), Vec3<double>(0, 0, 1),
                                     Vec3<double>(1, 1, 0), Vec3<double>(-1, 2, 3)}) {
      const Mat3<double> m = matrix_from_axis_angle(AxisAngle<double>{axis, M_PI});
      const EulerExtraction<double> x = euler_from_matrix(m, s);
      expect_canonical_ranges(x.euler);
      EXPECT_LT(test::max_abs_diff(matrix_from_euler(x.euler), m), 2e-15) << to_string(s);
    }
}

// Why atan2 of well-conditioned pairs: the textbook ZYX pitch asin(−r₂₀) (clamped) cannot see
// a distance of 1e-9 rad from lock (sin(π/2 − 1e-9) rounds to 1); our extraction recovers it.
TEST(Euler, AccurateWhereAsinOfOneElementIsNot) {
  const EulerSequence zyx = seq("ZYX");
  for (double d : {1e-9, 1e-10, 3e-9}) {
    const Vec3<double> a(0.3, M_PI / 2 - d, -0.4);
    const Mat3<double> m = reference_matrix(zyx, a);
    const double naive = std::asin(std::clamp(-m[0][2], -1.0, 1.0));  // −(row 2, column 0)
    const double ours = euler_from_matrix(m, zyx).euler.angles[1];
    EXPECT_GT(std::abs(naive - a[1]), 0.1 * d) << d;
    EXPECT_LT(std::abs(ours - a[1]), 1e-15) << d;
  }
}

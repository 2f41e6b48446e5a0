// The rotation taking v to w (slide "Axis-Angle Representation"), made robust.
#include <cmath>

#include <gtest/gtest.h>

#include "orient/rotation_between.hpp"
#include "test_util.hpp"

using namespace orient;
using orient::test::RandomRotations;

namespace {
Vec3<double> unit(const Vec3<double>& v) { return v / detail::length3(v); }
}  // namespace

TEST(RotationBetween, TakesVToW) {
  RandomRotations rr(51);
  for (int n = 0; n < 10000; ++n) {
    const Vec3<double> v = rr.vec() * rr.uniform(0.01, 100), w = rr.vec() * rr.uniform(0.01, 100);
    const AxisAngle<double> r = rotation_between(v, w);
    EXPECT_GE(r.angle, 0);
    EXPECT_LE(r.angle, M_PI);
    const Vec3<double> got = rotate(quat_from_axis_angle(r), unit(v));
    EXPECT_LT(test::max_abs_diff(got, unit(w)), 2e-15);
    // The slide's formula: θ = arccos(v̂·ŵ), axis ∥ v̂ × ŵ.
    EXPECT_NEAR(r.angle, std::acos(detail::dot3(unit(v), unit(w))), 1e-7);
    EXPECT_LT(test::max_abs_diff(r.axis, unit(detail::cross3(v, w))), 1e-12);
  }
}

TEST(RotationBetween, ParallelIsIdentity) {
  const AxisAngle<double> r = rotation_between(Vec3<double>(1, 2, 3), Vec3<double>(2, 4, 6));
  EXPECT_EQ(r.angle, 0.0);
  EXPECT_EQ(r.axis, Vec3<double>(1, 0, 0));
}

// θ for nearly parallel vectors is exact (atan2), where arccos would give 0 or ~1e-8.
TEST(RotationBetween, NearlyParallelAngleIsAccurate) {
  const double eps = 1e-12;
  const AxisAngle<double> r = rotation_between(Vec3<double>(1, 0, 0), Vec3<double>(1, eps, 0));
  EXPECT_NEAR(r.angle, eps, 1e-27);
  EXPECT_LT(test::max_abs_diff(r.axis, Vec3<double>(0, 0, 1)), 1e-15);
}

// Antiparallel: θ = π about a unit axis perpendicular to v; near-antiparallel the same axis choice
// is stable (no noise-driven direction) and still maps v to within 1e-13 of w.
TEST(RotationBetween, AntiparallelAndNearAntiparallel) {
  RandomRotations rr(52);
  std::vector<Vec3<double>> vs = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -3}, {1, 1, 1}};
  for (int n = 0; n < 1000; ++n) vs.push_back(rr.vec());
  for (const Vec3<double>& v : vs) {
    for (double wiggle : {0.0, 1e-17, 1e-15}) {
      Vec3<double> w = -2.0 * v;
      w.x += wiggle;
      const AxisAngle<double> r = rotation_between(v, w);
      EXPECT_NEAR(detail::length3(r.axis), 1.0, 4e-16);
      EXPECT_LT(std::abs(detail::dot3(r.axis, unit(v))), 1e-14);
      EXPECT_NEAR(r.angle, M_PI, 1e-14);
      EXPECT_LT(test::max_abs_diff(rotate(quat_from_axis_angle(r), unit(v)), unit(w)), 1e-13);
    }
  }
  // Slightly off antiparallel, the real cross product takes over again.
  const AxisAngle<double> r = rotation_between(Vec3<double>(1, 0, 0), Vec3<double>(-1, 1e-6, 0));
  EXPECT_LT(test::max_abs_diff(r.axis, Vec3<double>(0, 0, 1)), 1e-15);
  EXPECT_NEAR(r.angle, M_PI - 1e-6, 1e-15);
}

TEST(RotationBetween, ZeroAndNonFiniteThrow) {
  EXPECT_THROW(rotation_between(Vec3<double>(0.0), Vec3<double>(1, 0, 0)), InvalidRotation);
  EXPECT_THROW(rotation_between(Vec3<double>(1, 0, 0), Vec3<double>(0.0)), InvalidRotation);
  EXPECT_THROW(rotation_between(Vec3<double>(NAN, 0, 0), Vec3<double>(1, 0, 0)), InvalidRotation);
  try {
    rotation_between(Vec3<double>(0.0), Vec3<double>(1, 0, 0));
  } catch (const InvalidRotation& e) {
    EXPECT_NE(std::string(e.what()).find("zero-length"), std::string::npos);
  }
}

TEST(RotationBetween, QuaternionForm) {
  const Quat<double> q = quat_rotation_between(Vec3<double>(1, 0, 0), Vec3<double>(0, 1, 0));
  EXPECT_NEAR(q.w, std::sqrt(0.5), 2e-16);  // the lecture's z by 90°
  EXPECT_NEAR(q.z, std::sqrt(0.5), 2e-16);
}

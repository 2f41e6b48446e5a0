// Quaternion arithmetic (slides "Quaternions" … "Rotating Vectors with Quaternions") against the
// lecture's worked example, GLM's dquat and Eigen's Quaterniond.
#include <cmath>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "orient/axis_angle.hpp"
#include "orient/compose.hpp"
#include "orient/glm_interop.hpp"
#include "orient/op_count.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"
#include "test_util.hpp"

using namespace orient;
using orient::test::RandomRotations;

// Slide "Example": rotation about z by 90° → (√2/2, 0, 0, √2/2).
TEST(Quaternion, LectureWorkedExample) {
  const Quat<double> q = quat_from_axis_angle(AxisAngle<double>{{0, 0, 1}, M_PI / 2});
  EXPECT_NEAR(q.w, std::sqrt(2.0) / 2, 4e-16);
  EXPECT_EQ(q.x, 0.0);
  EXPECT_EQ(q.y, 0.0);
  EXPECT_NEAR(q.z, std::sqrt(2.0) / 2, 4e-16);
  const Vec3<double> r = rotate(q, Vec3<double>(1, 0, 0));
  EXPECT_NEAR(r.x, 0, 4e-16);
  EXPECT_NEAR(r.y, 1, 4e-16);
}

// i² = j² = k² = ijk = −1 (slide "Quaternions").
TEST(Quaternion, HamiltonUnits) {
  const Quat<double> i{0, 1, 0, 0}, j{0, 0, 1, 0}, k{0, 0, 0, 1}, minus_one{-1, 0, 0, 0};
  for (const auto& u : {i, j, k}) {
    const Quat<double> s = u * u;
    EXPECT_EQ(s.w, -1.0);
    EXPECT_EQ(norm(s - minus_one), 0.0);
  }
  EXPECT_EQ(norm(i * j * k - minus_one), 0.0);
  EXPECT_EQ(norm(i * j - k), 0.0);   // ij = k
  EXPECT_EQ(norm(j * i + k), 0.0);   // ji = −k: order matters
}

// hamilton(q2, q1) equals GLM's q2 * q1 (GLM composes the same way) for general (non-unit) inputs.
TEST(Quaternion, HamiltonMatchesGlm) {
  RandomRotations rr(1);
  for (int n = 0; n < 1000; ++n) {
    const Quat<double> a = 1.7 * rr.quat(), b = 0.3 * rr.quat();
    const Quat<double> ours = hamilton(a, b);
    const Quat<double> theirs = from_glm(to_glm(a) * to_glm(b));
    EXPECT_LT(norm(ours - theirs), 1e-15);
    const Eigen::Quaterniond e = test::to_eigen(a) * test::to_eigen(b);
    EXPECT_LT(norm(ours - Quat<double>{e.w(), e.x(), e.y(), e.z()}), 1e-15);
  }
}

// "First q1, then q2": rotating by q2 q1 = rotating by q1 then by q2 (slide "Rotating Vectors…").
TEST(Quaternion, CompositionOrder) {
  RandomRotations rr(2);
  for (int n = 0; n < 1000; ++n) {
    const Quat<double> q1 = rr.quat(), q2 = rr.quat();
    const Vec3<double> v = rr.vec();
    EXPECT_LT(test::max_abs_diff(rotate(q2 * q1, v), rotate(q2, rotate(q1, v))), 1e-14);
  }
}

TEST(Quaternion, InverseAndConjugate) {
  RandomRotations rr(3);
  for (int n = 0; n < 1000; ++n) {
    const Quat<double> u = rr.quat();
    EXPECT_LT(norm(u * conjugate(u) - identity_quat<double>()), 1e-15);  // slide "Quaternion Inverse"
    const Quat<double> g = 2.5 * rr.quat();
    EXPECT_LT(norm(g * inverse(g) - identity_quat<double>()), 1e-15);
    EXPECT_LT(norm(inverse(g) * g - identity_quat<double>()), 1e-15);
  }
  EXPECT_THROW(inverse(Quat<double>{0, 0, 0, 0}), InvalidRotation);
}

TEST(Quaternion, NormAndNormalized) {
  const Quat<double> q{1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(norm(q), std::sqrt(30.0));
  EXPECT_NEAR(norm(normalized(q)), 1.0, 2e-16);
  EXPECT_THROW(normalized(Quat<double>{0, 0, 0, 0}), InvalidRotation);
  EXPECT_THROW(normalized(Quat<double>{NAN, 0, 0, 0}), InvalidRotation);
  EXPECT_THROW(normalized(Quat<double>{INFINITY, 0, 0, 0}), InvalidRotation);
  try {
    normalized(Quat<double>{0, 0, 0, 0});
  } catch (const InvalidRotation& e) {
    EXPECT_STREQ(e.what(), "zero-length quaternion");
  }
}

// Slide "Quaternion Negation": −q is the same rotation.
TEST(Quaternion, NegationIsTheSameRotation) {
  RandomRotations rr(4);
  for (int n = 0; n < 100; ++n) {
    const Quat<double> q = rr.quat();
    const Vec3<double> v = rr.vec();
    EXPECT_LT(test::max_abs_diff(rotate(q, v), rotate(negate(q), v)), 1e-15);
    EXPECT_LT(test::max_abs_diff(matrix_from_quat(q), matrix_from_quat(-q)), 1e-16);
  }
}

// The naive q (0,v) q⁻¹, the optimized cross-product form, GLM and Eigen all agree.
TEST(Quaternion, RotateNaiveOptimizedGlmEigen) {
  RandomRotations rr(5);
  for (int n = 0; n < 10000; ++n) {
    const Quat<double> q = rr.quat();
    const Vec3<double> v = rr.vec();
    const Vec3<double> fast = rotate(q, v), naive = rotate_naive(q, v);
    const Vec3<double> g = to_glm(q) * v;
    const Eigen::Vector3d e = test::to_eigen(q) * Eigen::Vector3d(v.x, v.y, v.z);
    const double scale = test::max_abs_diff(v, Vec3<double>(0.0)) + 1;
    EXPECT_LT(test::max_abs_diff(fast, naive), 4e-16 * scale * 4);
    EXPECT_LT(test::max_abs_diff(fast, g), 4e-16 * scale * 4);
    EXPECT_LT(test::max_abs_diff(fast, Vec3<double>(e.x(), e.y(), e.z())), 4e-16 * scale * 4);
  }
}

TEST(Quaternion, Canonical) {
  const auto c = [](Quat<double> q) { return canonical(q); };
  EXPECT_EQ(c({-0.5, 0.5, 0.5, 0.5}).w, 0.5);
  EXPECT_EQ(c({0.5, -0.5, 0.5, 0.5}).x, -0.5);          // w > 0 already
  EXPECT_EQ(c({0, -1, 0, 0}).x, 1.0);                   // w = 0: first non-zero positive
  EXPECT_EQ(c({0, 0, -0.6, 0.8}).y, 0.6);
  EXPECT_EQ(c({0, 0, -0.6, 0.8}).z, -0.8);
  EXPECT_EQ(c({0, 0, 0, -1}).z, 1.0);
  EXPECT_EQ(c({0, 0, 0.6, -0.8}).z, -0.8);
}

TEST(Quaternion, AngleBetween) {
  const Quat<double> a = quat_from_axis_angle(AxisAngle<double>{{0, 0, 1}, 0.3});
  const Quat<double> b = quat_from_axis_angle(AxisAngle<double>{{0, 0, 1}, 1.0});
  EXPECT_NEAR(angle_between(a, b), 0.7, 1e-15);
  EXPECT_NEAR(angle_between(a, negate(b)), 0.7, 1e-15);
  const Quat<double> tiny = quat_from_axis_angle(AxisAngle<double>{{1, 2, 3}, 1e-12});
  EXPECT_NEAR(angle_between(identity_quat<double>(), tiny), 1e-12, 1e-27);
  const Quat<double> half = quat_from_axis_angle(AxisAngle<double>{{1, 0, 0}, M_PI});
  EXPECT_NEAR(angle_between(identity_quat<double>(), half), M_PI, 1e-15);
}

// compose() for double (SIMD pairs) and the generic scalar hamilton (run here on Counted) are the
// same formula: with small integers every product and sum is exact, so they agree bitwise.
TEST(Quaternion, SimdAndScalarHamiltonAgreeExactly) {
  RandomRotations rr(6);
  for (int n = 0; n < 1000; ++n) {
    double c[8];
    for (double& v : c) v = std::round(rr.uniform(-50, 50));
    const Quat<double> a{c[0], c[1], c[2], c[3]}, b{c[4], c[5], c[6], c[7]};
    const Quat<double> d = compose(a, b);
    EXPECT_LT(norm(d - hamilton(a, b)), 1e-12);
    const Quat<Counted> k = hamilton(Quat<Counted>{c[0], c[1], c[2], c[3]}, Quat<Counted>{c[4], c[5], c[6], c[7]});
    EXPECT_EQ(d.w, k.w.value());
    EXPECT_EQ(d.x, k.x.value());
    EXPECT_EQ(d.y, k.y.value());
    EXPECT_EQ(d.z, k.z.value());
  }
}

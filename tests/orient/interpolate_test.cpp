// Interpolation (slides "Interpolating Rotations", "Quaternion Interpolations"): SLERP against
// GLM's slerp and the axis-angle construction, constant angular speed, stability as θ → 0,
// antipodal inputs; NLERP's uneven speed; the raw lerps.
#include <cmath>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "orient/compose.hpp"
#include "orient/convert.hpp"
#include "orient/glm_interop.hpp"
#include "orient/interpolate.hpp"
#include "test_util.hpp"

using namespace orient;
using orient::test::RandomRotations;

// slerp(qa, qb, t) = qa · exp(t · log(qa⁻¹ qb)): the relative rotation's angle scaled by t.
TEST(Slerp, MatchesAxisAngleConstructionAndGlm) {
  RandomRotations rr(61);
  for (int n = 0; n < 10000; ++n) {
    const Quat<double> a = rr.quat(), b = rr.quat();
    const double t = rr.uniform(0, 1);
    const Quat<double> s = slerp(a, b, t);
    AxisAngle<double> rel = axis_angle_from_quat(hamilton(conjugate(a), b));
    rel.angle *= t;
    const Quat<double> ref = hamilton(a, quat_from_axis_angle(rel));
    EXPECT_LT(test::quat_distance(s, ref), 1e-14);
    EXPECT_NEAR(norm(s), 1.0, 1e-15);
    // GLM's slerp takes the shorter arc too (it negates b when cos < 0).
    const Quat<double> g = from_glm(glm::slerp(to_glm(a), to_glm(b), t));
    EXPECT_LT(test::quat_distance(s, g), 1e-12);
  }
}

TEST(Slerp, EndpointsAndShortestArc) {
  RandomRotations rr(62);
  for (int n = 0; n < 1000; ++n) {
    const Quat<double> a = rr.quat(), b = rr.quat();
    EXPECT_LT(norm(slerp(a, b, 0.0) - a), 1e-15);
    const Quat<double> end = slerp(a, b, 1.0);
    EXPECT_LT(test::quat_distance(end, b), 1e-15);
    // Shortest: the path turns by the rotation angle between them, at most π.
    EXPECT_NEAR(angle_between(a, slerp(a, b, 0.5)), 0.5 * angle_between(a, b), 1e-14);
    // Not shortest, with b on the far hemisphere: the path goes the long way (2π − θ in total).
    const Quat<double> far = dot(a, b) < 0 ? b : negate(b);
    const double long_way = 2 * M_PI - angle_between(a, b);
    EXPECT_NEAR(angle_between(a, slerp(a, far, 0.25, false)), std::min(0.25 * long_way, 2 * M_PI - 0.25 * long_way),
                1e-13);
  }
}

// Constant angular speed for SLERP; NLERP is faster in the middle and slower near the ends.
TEST(Slerp, ConstantAngularSpeedNlerpIsNot) {
  const Quat<double> a = identity_quat<double>();
  const Quat<double> b = quat_from_axis_angle(AxisAngle<double>{{0, 0, 1}, 2.5});
  const SpeedProfile sp = angular_speed_profile([&](double t) { return slerp(a, b, t); });
  EXPECT_NEAR(sp.mean, 2.5, 1e-6);
  EXPECT_LT(sp.max_relative_deviation, 1e-6);
  const SpeedProfile np = angular_speed_profile([&](double t) { return nlerp(a, b, t); });
  EXPECT_GT(np.max_relative_deviation, 0.1);
  EXPECT_GT(angular_speed([&](double t) { return nlerp(a, b, t); }, 0.5),
            angular_speed([&](double t) { return nlerp(a, b, t); }, 0.0));
}

// As θ → 0 the result stays exact (no 0/0): compare with the first-order formula.
TEST(Slerp, StableForTinyAngles) {
  const Vec3<double> axis(0.6, 0.0, 0.8);
  for (double theta : {1e-3, 1e-6, 1e-9, 1e-12, 1e-15, 1e-300, 0.0}) {
    const Quat<double> a = quat_from_axis_angle(AxisAngle<double>{{1, 2, 3}, 0.4});
    const Quat<double> b = hamilton(a, quat_from_axis_angle(AxisAngle<double>{axis, theta}));
    for (double t : {0.0, 0.3, 0.5, 1.0}) {
      const Quat<double> s = slerp(a, b, t);
      ASSERT_TRUE(std::isfinite(s.w) && std::isfinite(s.x)) << theta;
      const Quat<double> ref = hamilton(a, quat_from_axis_angle(AxisAngle<double>{axis, t * theta}));
      EXPECT_LT(test::quat_distance(s, ref), 4e-16) << theta << " " << t;
    }
  }
}

// Antipodal inputs (qb = −qa): shortest → the constant path; not shortest → a full 2π turn.
TEST(Slerp, AntipodalInputs) {
  RandomRotations rr(63);
  for (int n = 0; n < 100; ++n) {
    const Quat<double> a = rr.quat();
    for (double t : {0.0, 0.25, 0.5, 0.9, 1.0}) {
      EXPECT_LT(test::quat_distance(slerp(a, negate(a), t), a), 1e-15);
      const Quat<double> s = slerp(a, negate(a), t, false);
      EXPECT_NEAR(norm(s), 1.0, 1e-15);
      EXPECT_NEAR(angle_between(a, s), std::min(2 * M_PI * t, 2 * M_PI * (1 - t)), 1e-14) << t;
    }
    // Nearly antipodal, not shortest: still on the unit sphere and reaches qb.
    Quat<double> b = negate(a);
    b.x += 1e-12;
    b = normalized(b);
    EXPECT_NEAR(norm(slerp(a, b, 0.3, false)), 1.0, 1e-15);
    EXPECT_LT(norm(slerp(a, b, 1.0, false) - b), 1e-12);
  }
}

TEST(Slerp, NonUnitInputsAreNormalized) {
  const Quat<double> a{2, 0, 0, 0}, b{0, 0, 0, 0.5};
  const Quat<double> s = slerp(a, b, 0.5);
  EXPECT_NEAR(s.w, std::cos(M_PI / 4), 1e-15);
  EXPECT_NEAR(s.z, std::sin(M_PI / 4), 1e-15);
  EXPECT_THROW(slerp(Quat<double>{0, 0, 0, 0}, b, 0.5), InvalidRotation);
}

TEST(Nlerp, IsNormalizedLerpOnTheShortArc) {
  RandomRotations rr(64);
  for (int n = 0; n < 1000; ++n) {
    const Quat<double> a = rr.quat(), b = rr.quat();
    const double t = rr.uniform(0, 1);
    const Quat<double> bb = dot(a, b) < 0 ? negate(b) : b;
    const Quat<double> l = lerp(a, bb, t);
    EXPECT_LT(norm(nlerp(a, b, t) - (1.0 / norm(l)) * l), 1e-15);
    const Quat<double> g = from_glm(glm::normalize(glm::lerp(to_glm(a), to_glm(bb), t)));
    EXPECT_LT(norm(nlerp(a, b, t) - g), 1e-15);
  }
  const Quat<double> a = identity_quat<double>();
  EXPECT_THROW(nlerp(a, negate(a), 0.5, false), InvalidRotation);
  RandomRotations rr2(65);
  for (int n = 0; n < 100; ++n) {  // rounding must not turn the zero blend into a random direction
    const Quat<double> q = rr2.quat();
    EXPECT_THROW(nlerp(q, negate(q), 0.5, false), InvalidRotation);
  }
}

TEST(Lerp, RawIsUnnormalized) {
  const Quat<double> a = identity_quat<double>();
  const Quat<double> b = quat_from_axis_angle(AxisAngle<double>{{0, 0, 1}, M_PI / 2});
  const Quat<double> l = lerp(a, b, 0.5);
  EXPECT_NEAR(l.w, 0.5 * (1 + std::sqrt(0.5)), 1e-16);
  EXPECT_NEAR(l.z, 0.5 * std::sqrt(0.5), 1e-16);
  EXPECT_LT(norm(l), 1.0);  // inside the sphere
}

// The slide's "NO!": halfway between +90° and −90° about z, the matrix lerp is singular.
TEST(MatrixLerp, IsNotARotation) {
  const Mat3<double> a = matrix_from_axis_angle(AxisAngle<double>{{0, 0, 1}, M_PI / 2});
  const Mat3<double> b = matrix_from_axis_angle(AxisAngle<double>{{0, 0, 1}, -M_PI / 2});
  const Mat3<double> m = matrix_lerp(a, b, 0.5);
  EXPECT_NEAR(determinant(m), 0.0, 1e-15);
  EXPECT_GT(orthonormality_error(m), 1.0);
  EXPECT_LT(test::max_abs_diff(matrix_lerp(a, b, 0.0), a), 1e-16);
  EXPECT_NEAR(m[2][2], 1.0, 1e-16);
  EXPECT_NEAR(m[0][0], 0.0, 4e-16);
}

TEST(EulerLerp, LerpsCanonicalAngles) {
  const EulerSequence zyx = *parse_euler_sequence("ZYX");
  const Euler<double> a{zyx, {0.1, 0.2, 0.3}}, b{zyx, {0.5, -0.2, 1.3}};
  const Euler<double> m = euler_lerp(a, b, 0.25);
  EXPECT_NEAR(m.angles[0], 0.2, 1e-16);
  EXPECT_NEAR(m.angles[1], 0.1, 1e-16);
  EXPECT_NEAR(m.angles[2], 0.55, 1e-16);
  // From quaternions: yaw 170° → −170° lerps the long way through 0 (the lesson), not through 180°.
  const Quat<double> qa = quat_from_euler(Euler<double>{zyx, {170 * M_PI / 180, 0, 0}});
  const Quat<double> qb = quat_from_euler(Euler<double>{zyx, {-170 * M_PI / 180, 0, 0}});
  EXPECT_NEAR(euler_lerp(qa, qb, 0.5, zyx).angles[0], 0.0, 1e-14);
}

// SQUAD through more than two keys (Shoemake; Dam, Koch & Lillholm 1998) against piecewise SLERP.
namespace {
// World angular velocity of a path u ↦ q(u) just after (side = +1) or before (−1) u.
template <class Path>
Vec3<double> one_sided_omega(const Path& q, double u, int side, double eps = 1e-6) {
  const Quat<double> a = q(side > 0 ? u : u - eps), b = q(side > 0 ? u + eps : u);
  return rotvec_from_quat(hamilton(b, conjugate(a))) / eps;
}
double len(const Vec3<double>& v) { return std::sqrt(detail::dot3(v, v)); }
}  // namespace

TEST(Squad, PassesThroughTheKeysAndItsAngularVelocityIsContinuousThere) {
  RandomRotations rr(93);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Quat<double>> keys;
    for (int k = 0; k < 5; ++k) keys.push_back(rr.quat());
    const std::vector<Quat<double>> a = align_keys(keys);
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_LT(test::quat_distance(a[k], keys[k]), 1e-15) << "align_keys only flips signs";
      EXPECT_LT(angle_between(squad_keys(a, double(k)), keys[k]), 1e-12) << "through key " << k;
      EXPECT_LT(angle_between(slerp_keys(a, double(k)), keys[k]), 1e-12);
      if (k > 0) {
        EXPECT_GE(dot(a[k - 1], a[k]), 0.0);
      }
    }
    auto sq = [&](double u) { return squad_keys(a, u); };
    auto sl = [&](double u) { return slerp_keys(a, u); };
    for (int k = 1; k + 1 < static_cast<int>(a.size()); ++k) {
      const Vec3<double> sq_l = one_sided_omega(sq, k, -1), sq_r = one_sided_omega(sq, k, +1);
      const Vec3<double> sl_l = one_sided_omega(sl, k, -1), sl_r = one_sided_omega(sl, k, +1);
      EXPECT_LT(len(sq_r - sq_l), 1e-4 * (1 + len(sq_r))) << "SQUAD is C¹ at key " << k;
      EXPECT_GT(len(sl_r - sl_l), 0.05 * len(sl_r)) << "piecewise SLERP's ω jumps at key " << k;
    }
  }
}

TEST(Squad, ReducesToSlerpForTwoKeysAndForEvenlySpacedKeysOnOneAxis) {
  RandomRotations rr(94);
  const Quat<double> q0 = rr.quat(), q1 = rr.quat();
  const std::vector<Quat<double>> two = align_keys(std::vector<Quat<double>>{q0, q1});
  for (double u : {0.0, 0.2, 0.5, 0.9, 1.0})
    EXPECT_LT(angle_between(squad_keys(two, u), slerp(q0, q1, u)), 1e-12);
  // Keys 40° apart about one axis: the control points are the keys, SQUAD is uniform rotation.
  const Vec3<double> r = rr.vec(), axis = r / len(r);
  std::vector<Quat<double>> keys;
  for (int k = 0; k < 4; ++k) keys.push_back(quat_from_rotvec(axis * (0.7 * k)));
  for (int k = 1; k < 3; ++k) EXPECT_LT(test::quat_distance(squad_control(keys[k - 1], keys[k], keys[k + 1]), keys[k]), 1e-14);
  for (double u : {0.3, 1.5, 2.75}) EXPECT_LT(angle_between(squad_keys(keys, u), quat_from_rotvec(axis * (0.7 * u))), 1e-12);
}

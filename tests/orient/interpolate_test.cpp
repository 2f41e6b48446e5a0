// Interpolation (slides "Interpolating Rotations", "Quaternion Interpolations"): SLERP against
// GLM's slerp and the axis-angle construction, constant angular speed, stability as θ → 0,
// antipodal inputs; NLERP's uneven speed; the raw lerps.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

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

namespace {

// The textbook SLERP in long double (11 more bits than double on x86-64): θ from atan2 of the
// chord and its complement, both weights as quotients of sines. Which of ±qB is the shorter arc's
// end is decided as slerp decides it, on the double dot product: at qA·qB ≈ 0 both arcs are
// equally short and the choice is a convention, not an accuracy.
Quat<double> reference_slerp(const Quat<double>& a, const Quat<double>& b_in, double t, bool shortest) {
  using L = long double;
  const L a4[4] = {a.w, a.x, a.y, a.z};
  L b4[4] = {b_in.w, b_in.x, b_in.y, b_in.z};
  L minus = 0, plus = 0;
  if (shortest && dot(a, b_in) < 0)
    for (L& x : b4) x = -x;
  for (int i = 0; i < 4; ++i) {
    minus += (a4[i] - b4[i]) * (a4[i] - b4[i]);
    plus += (a4[i] + b4[i]) * (a4[i] + b4[i]);
  }
  const L theta = 2 * std::atan2(std::sqrt(minus), std::sqrt(plus));
  const L wa = std::sin((1 - L(t)) * theta) / std::sin(theta), wb = std::sin(L(t) * theta) / std::sin(theta);
  L r[4];
  for (int i = 0; i < 4; ++i) r[i] = wa * a4[i] + wb * b4[i];
  return {double(r[0]), double(r[1]), double(r[2]), double(r[3])};
}

double max_component_diff(const Quat<double>& a, const Quat<double>& b) {
  return std::max({std::abs(a.w - b.w), std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

}  // namespace

// Every formula slerp switches between, against the long-double reference, to a few units in the
// last place: random pairs, near-equal keys, both sides of the switch from acos to the chord
// (qA·qB = 0.7), keys 90° apart as 4-vectors, keys far apart the long way round. The long way
// round near θ = π is ill-conditioned in itself (the direction of qB's part orthogonal to qA
// moves by ε / sin θ when qB moves by ε), so there the bound is a few ulps over sin θ.
TEST(Slerp, AgreesWithALongDoubleReferenceToAFewUlps) {
  RandomRotations rr(64);
  const double eps = std::numeric_limits<double>::epsilon();
  double worst = 0;
  // Angles θ between the 4-vectors of the pairs built below (their rotations differ by 2θ).
  std::vector<double> thetas = {1e-12, 1e-9, 1e-7, 1e-5, 1e-4, 1.0001e-4, 1e-3, 0.1, M_PI / 2};
  for (double d : {0.0, 1e-15, 1e-12, 1e-9, 1e-6}) {
    thetas.push_back(std::acos(0.7) + d);
    thetas.push_back(std::acos(0.7) - d);
    thetas.push_back(M_PI / 2 - d - 1e-15);
  }
  const double far_thetas[] = {M_PI / 2 + 1e-9, 2.0, 3.0, M_PI - 0.1};  // not shortest
  for (int n = 0; n < 2000; ++n) {
    const Quat<double> a = rr.quat();
    std::vector<std::pair<Quat<double>, bool>> partners = {{rr.quat(), true}, {rr.quat(), false}};
    const Vec3<double> axis = rr.vec();
    const auto at = [&](double theta) {
      return normalized(hamilton(a, quat_from_axis_angle(AxisAngle<double>{axis, 2 * theta})));
    };
    for (double theta : thetas) partners.push_back({at(theta), true});
    for (double theta : far_thetas) partners.push_back({at(theta), false});
    for (const auto& [b, shortest] : partners) {
      const double c = dot(a, b);
      const double sin_theta = std::sqrt(std::max(0.0, 1 - c * c));
      const double bound = !shortest && c < 0 ? 4 * eps / sin_theta : 4 * eps;
      for (double t : {1e-9, 0.25, 0.5, 0.75, 1 - 1e-9, rr.uniform(0, 1)}) {
        const double e = max_component_diff(slerp(a, b, t, shortest), reference_slerp(a, b, t, shortest));
        if (bound == 4 * eps) worst = std::max(worst, e);
        ASSERT_LE(e, bound) << "t " << t << " a·b " << c << (shortest ? "" : " not shortest");
      }
    }
  }
  RecordProperty("worst_ulps", std::to_string(worst / eps));
}

// t = 0 and t = 1 give the keys themselves, bit for bit, and equal keys give the key: no rounding
// of sin θ / sin θ, so a key with a zero component keeps it and the sign of its zero.
TEST(Slerp, EndpointsAndEqualKeysAreExact) {
  RandomRotations rr(65);
  const auto same_bits = [](const Quat<double>& p, const Quat<double>& q) {
    return std::memcmp(&p, &q, sizeof p) == 0;
  };
  for (int n = 0; n < 1000; ++n) {
    const Quat<double> a = rr.quat(), b = rr.quat();
    EXPECT_TRUE(same_bits(slerp(a, b, 0.0), a));
    EXPECT_TRUE(same_bits(slerp(a, b, 1.0), dot(a, b) < 0 ? negate(b) : b));
    EXPECT_TRUE(same_bits(slerp(a, b, 1.0, false), b));
    for (double t : {0.0, 1e-300, 0.3, 0.5, 1.0}) EXPECT_TRUE(same_bits(slerp(a, a, t), a)) << t;
  }
}

// Keys 90° apart as 4-vectors (qA·qB = 0 exactly, the border between the formulas): the end is qB
// itself, w = +0, so `interpolate` prints (0, 0, 0, 1), not its negation (w = −0 or −6e-17).
TEST(Slerp, KeysAQuarterTurnApartAsFourVectorsEndOnTheKey) {
  const Quat<double> a{1, 0, 0, 0}, b{0, 0, 0, 1};
  for (bool shortest : {true, false}) {
    const Quat<double> end = slerp(a, b, 1.0, shortest);
    EXPECT_EQ(end.w, 0.0);
    EXPECT_FALSE(std::signbit(end.w));
    EXPECT_EQ(end.z, 1.0);
    EXPECT_EQ(canonical(end).z, 1.0);
    const Quat<double> mid = slerp(a, b, 0.5, shortest);
    EXPECT_NEAR(mid.w, std::sqrt(0.5), 2.3e-16);
    EXPECT_NEAR(mid.z, std::sqrt(0.5), 2.3e-16);
  }
}

// Keys about one axis: every point of the path is about that axis exactly (the other components
// stay 0), so Euler angles of it have no rounding noise in the angles that should be 0.
TEST(Slerp, KeysAboutOneAxisStayOnIt) {
  const EulerSequence zyx = *parse_euler_sequence("ZYX");
  for (double angle : {0.3, M_PI / 2, 2.0, M_PI}) {
    const Quat<double> a = identity_quat<double>();
    const Quat<double> b = quat_from_axis_angle(AxisAngle<double>{{0, 0, 1}, angle});
    for (double t : {0.1, 0.5, 0.9}) {
      const Quat<double> s = slerp(a, b, t);
      EXPECT_EQ(s.x, 0.0);
      EXPECT_EQ(s.y, 0.0);
      const Euler<double> e = euler_from_quat(s, zyx).euler;
      EXPECT_EQ(e.angles[1], 0.0);
      EXPECT_EQ(e.angles[2], 0.0);
      EXPECT_NEAR(e.angles[0], t * angle, 1e-15);
    }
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

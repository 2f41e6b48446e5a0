// orient/degrees.hpp (added for the calculator's --degrees input): exact at the angles a lecturer
// types, and the same rotations as orient's radian functions everywhere else.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "orient/degrees.hpp"
#include "orient/orient.hpp"

namespace {

TEST(Degrees, ExactAtMultiplesOf30And45) {
  const double h = std::sqrt(0.5), r3 = std::sqrt(3.0) / 2;
  const struct {
    double deg, s, c;
  } cases[] = {{0, 0, 1},       {30, 0.5, r3},   {45, h, h},     {60, r3, 0.5},  {90, 1, 0},      {120, r3, -0.5},
               {135, h, -h},    {180, 0, -1},    {270, -1, 0},   {-90, -1, 0},   {-45, -h, h},    {360, 0, 1},
               {450, 1, 0},     {-180, 0, -1},   {720 + 30, 0.5, r3}};
  for (const auto& c : cases) {
    const orient::SinCos sc = orient::sin_cos_degrees(c.deg);
    EXPECT_EQ(sc.sin, c.s) << c.deg;
    EXPECT_EQ(sc.cos, c.c) << c.deg;
  }
}

TEST(Degrees, AgreesWithRadiansElsewhere) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1000, 1000);
  for (int i = 0; i < 100000; ++i) {
    const double d = u(rng);
    const orient::SinCos sc = orient::sin_cos_degrees(d);
    EXPECT_NEAR(sc.sin, std::sin(d * M_PI / 180), 1e-13) << d;
    EXPECT_NEAR(sc.cos, std::cos(d * M_PI / 180), 1e-13) << d;
  }
}

TEST(Degrees, RotationsMatchTheRadianFunctions) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(-400, 400);
  for (int i = 0; i < 4000; ++i) {
    const orient::Vec3<double> axis(u(rng), u(rng), u(rng));
    const double deg = u(rng);
    const auto q = orient::quat_from_axis_angle_degrees(axis, deg);
    const auto qr = orient::quat_from_axis_angle(orient::AxisAngle<double>{axis, deg * M_PI / 180});
    EXPECT_LT(orient::angle_between(q, qr), 1e-13);
    const auto m = orient::matrix_from_axis_angle_degrees(axis, deg);
    const auto mq = orient::matrix_from_quat(qr);
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) EXPECT_NEAR(m[c][r], mq[c][r], 1e-13);
    for (const auto& seq : orient::all_euler_sequences()) {
      const orient::Euler<double> e{seq, orient::Vec3<double>(u(rng), u(rng), u(rng))};
      const orient::Euler<double> er{seq, e.angles * (M_PI / 180)};
      EXPECT_LT(orient::angle_between(orient::quat_from_euler_degrees(e), orient::quat_from_euler(er)), 1e-13);
      const auto me = orient::matrix_from_euler_degrees(e), mr = orient::matrix_from_euler(er);
      for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(me[c][r], mr[c][r], 1e-13);
    }
  }
  // The lecture's example, exactly: 90° about z.
  const auto q = orient::quat_from_axis_angle_degrees(orient::Vec3<double>(0, 0, 1), 90);
  EXPECT_EQ(q.w, std::sqrt(0.5));
  EXPECT_EQ(q.z, std::sqrt(0.5));
  EXPECT_THROW(orient::quat_from_axis_angle_degrees(orient::Vec3<double>(0, 0, 0), 1), orient::InvalidRotation);
  EXPECT_EQ(orient::quat_from_axis_angle_degrees(orient::Vec3<double>(0, 0, 0), 0).w, 1);
}

// Quarter turns in degrees give exact matrices through euler.hpp's one product order: ZYX
// (intrinsic) 90, 90, 0 is R_z(90°)·R_y(90°), extrinsic zyx the reverse product R_y(90°)·R_z(90°).
TEST(Degrees, EulerQuarterTurnsAreExact) {
  const auto intrinsic = orient::matrix_from_euler_degrees({*orient::parse_euler_sequence("ZYX"), {90, 90, 0}});
  const auto extrinsic = orient::matrix_from_euler_degrees({*orient::parse_euler_sequence("zyx"), {90, 90, 0}});
  // Column c is the image of e_c: R_z R_y e_x = R_z(−e_z) = −e_z, etc.
  const double rz_ry[3][3] = {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}};
  const double ry_rz[3][3] = {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}};
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      EXPECT_EQ(intrinsic[c][r], rz_ry[c][r]) << c << r;
      EXPECT_EQ(extrinsic[c][r], ry_rz[c][r]) << c << r;
    }
  // And the quaternion of the same product: q_z(90°)·q_y(90°) = (1/2)(1, −1, 1, 1) (to rounding:
  // (√½)² is 0.5000000000000001), the reverse order (1/2)(1, 1, 1, 1).
  const auto q = orient::quat_from_euler_degrees({*orient::parse_euler_sequence("ZYX"), {90, 90, 0}});
  const auto qe = orient::quat_from_euler_degrees({*orient::parse_euler_sequence("zyx"), {90, 90, 0}});
  const double want[4] = {0.5, -0.5, 0.5, 0.5}, want_e[4] = {0.5, 0.5, 0.5, 0.5};
  const double got[4] = {q.w, q.x, q.y, q.z}, got_e[4] = {qe.w, qe.x, qe.y, qe.z};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(got[i], want[i], 2e-16) << i;
    EXPECT_NEAR(got_e[i], want_e[i], 2e-16) << i;
  }
}

}  // namespace

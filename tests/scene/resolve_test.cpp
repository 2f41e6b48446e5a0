// Resolving scenes into the body's linear map, ghosts, trails and gimbal angles.
#include <gtest/gtest.h>

#include <cmath>

#include "orient/orient.hpp"
#include "scene/json.hpp"
#include "scene/orientation.hpp"
#include "scene/resolve.hpp"

namespace {

using orient::Mat3;
using orient::Vec3;

constexpr double kPi = 3.14159265358979323846;

scene::Scene parse(const std::string& body) {
  return scene::parse_scene(R"({"format": "orientlab-scene", "version": 1, )" + body + "}", "test.json");
}

void expect_near(const Vec3<double>& a, const Vec3<double>& b, double tol = 1e-12) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tol) << "component " << i;
}

TEST(Resolve, LectureExampleTurnsXIntoY) {
  // Slide "Example": z by 90° is q = (√2/2, 0, 0, √2/2): the body's x axis (the nose) goes to world y.
  const double h = std::sqrt(0.5);
  const auto r = scene::resolve(parse(R"("orientation": {"rep": "quat", "value": [)" + std::to_string(h) + ", 0, 0, " +
                                      std::to_string(h) + "]}"));
  expect_near(r.body * Vec3<double>(1, 0, 0), Vec3<double>(0, 1, 0), 1e-6);
  EXPECT_TRUE(r.body_is_rotation);
}

TEST(Resolve, EveryRepresentationOfOneRotationGivesOneMatrix) {
  const char* forms[] = {
      R"({"rep": "quat", "value": [0.5, 0.5, 0.5, 0.5]})",
      R"({"rep": "quat-xyzw", "value": [1, 1, 1, 1]})",
      R"({"rep": "matrix", "value": [0, 0, 1, 1, 0, 0, 0, 1, 0]})",
      R"({"rep": "axis-angle", "value": [1, 1, 1, 120]})",
      R"({"rep": "axis-angle", "value": [1, 1, 1, 2.0943951023931957], "degrees": false})",
      R"({"rep": "rotvec", "value": [69.28203230275508, 69.28203230275508, 69.28203230275508]})",
      R"({"rep": "euler-ZYX", "value": [90, 0, 90]})",
      R"({"rep": "euler-xyz", "value": [90, 0, 90]})",
  };
  const Mat3<double> expected = scene::to_matrix({"matrix", {0, 0, 1, 1, 0, 0, 0, 1, 0}, true});
  for (const char* f : forms) {
    const auto r = scene::resolve(parse(std::string(R"("orientation": )") + f));
    for (int c = 0; c < 3; ++c) expect_near(r.body[c], expected[c], 1e-12);
  }
}

TEST(Resolve, MatrixLerpIsNotARotation) {
  const auto s = parse(R"("interpolation": {"from": {"rep": "quat", "value": [1, 0, 0, 0]},
      "to": {"rep": "axis-angle", "value": [0, 0, 1, 180]}, "method": "matrix-lerp", "t": 0.5})");
  const auto r = scene::resolve(s);
  EXPECT_FALSE(r.body_is_rotation);
  // (I + Rz(180°)) / 2 flattens x and y to nothing: the slide's "NO!".
  EXPECT_NEAR(orient::determinant(r.body), 0.0, 1e-12);
}

TEST(Resolve, SlerpHalfwayIsHalfTheAngle) {
  const auto r = scene::resolve(parse(R"("interpolation": {"from": {"rep": "quat", "value": [1, 0, 0, 0]},
      "to": {"rep": "axis-angle", "value": [0, 0, 1, 90]}, "method": "slerp", "t": 0.5})"));
  expect_near(r.body * Vec3<double>(1, 0, 0), Vec3<double>(std::cos(kPi / 4), std::sin(kPi / 4), 0));
}

TEST(Resolve, RawLerpShrinksTheBody) {
  const auto r = scene::resolve(parse(R"("interpolation": {"from": {"rep": "quat", "value": [1, 0, 0, 0]},
      "to": {"rep": "axis-angle", "value": [0, 0, 1, 180]}, "method": "lerp", "t": 0.5})"));
  // ‖(1, 0, 0, 0)/2 + (0, 0, 0, 1)/2‖² = 1/2.
  EXPECT_NEAR(orient::determinant(r.body), 0.125, 1e-12);
  EXPECT_FALSE(r.body_is_rotation);
}

TEST(Resolve, UnnormalizedMatrixIntegrationDrifts) {
  const auto drifting = scene::resolve(parse(R"("integration": {"rep": "matrix", "omega": [0, 0, 90], "dt": 0.1, "steps": 40})"));
  EXPECT_GT(orient::orthonormality_error(drifting.body), 0.5);
  const auto fixed = scene::resolve(
      parse(R"("integration": {"rep": "matrix", "omega": [0, 0, 90], "dt": 0.1, "steps": 40, "renormalize": true})"));
  EXPECT_LT(orient::orthonormality_error(fixed.body), 1e-9);
  // 40 · 0.1 s · 90°/s = 360°: nearly back to the identity (first-order error only).
  expect_near(fixed.body * Vec3<double>(1, 0, 0), Vec3<double>(1, 0, 0), 0.1);
}

TEST(Resolve, IntegrationAgreesWithTheCoreIntegrator) {
  const auto r = scene::resolve(parse(R"("integration": {"rep": "quat", "omega": [0.3, -0.2, 1.1], "degrees": false,
      "dt": 0.01, "steps": 250, "renormalize": true, "frame": "body"})"));
  orient::IntegrationSettings settings{0.01, 250, orient::Frame::Body, true};
  const auto expected = orient::matrix_from_quat(
      orient::integrate_quat(orient::constant_omega(Vec3<double>(0.3, -0.2, 1.1)), settings).orientation);
  for (int c = 0; c < 3; ++c) expect_near(r.body[c], expected[c], 1e-12);
}

TEST(Resolve, GimbalRingsUseTheAnglesAsWritten) {
  const auto r = scene::resolve(parse(R"("orientation": {"rep": "euler-ZYX", "value": [30, 90, 10]},
      "overlays": {"gimbal_rings": {"show": true}})"));
  ASSERT_TRUE(r.gimbal.has_value());
  EXPECT_EQ(orient::to_string(r.gimbal->sequence), "ZYX");
  expect_near(r.gimbal->angles, Vec3<double>(kPi / 6, kPi / 2, kPi / 18));
  // Another sequence: extracted from the matrix.
  const auto other = scene::resolve(parse(R"("orientation": {"rep": "euler-ZYX", "value": [30, 20, 10]},
      "overlays": {"gimbal_rings": {"show": true, "sequence": "zxz"}})"));
  ASSERT_TRUE(other.gimbal.has_value());
  const auto m = orient::matrix_from_euler(orient::Euler<double>{other.gimbal->sequence, other.gimbal->angles});
  for (int c = 0; c < 3; ++c) expect_near(m[c], other.body[c], 1e-12);
  EXPECT_FALSE(scene::resolve(parse(R"("orientation": {"rep": "euler-ZYX", "value": [30, 20, 10]})")).gimbal);
}

TEST(Resolve, GimbalSequenceDefaults) {
  EXPECT_EQ(orient::to_string(scene::gimbal_sequence(parse(R"("orientation": {"rep": "euler-yxy", "value": [1, 2, 3]})"))), "yxy");
  EXPECT_EQ(orient::to_string(scene::gimbal_sequence(parse(R"("orientation": {"rep": "quat", "value": [1, 0, 0, 0]})"))), "ZYX");
  EXPECT_EQ(orient::to_string(scene::gimbal_sequence(parse(R"("integration": {"rep": "euler-XZY"})"))), "XZY");
}

TEST(Resolve, GhostsAndTrails) {
  const auto s = parse(R"("interpolation": {"from": {"rep": "quat", "value": [1, 0, 0, 0]},
      "to": {"rep": "axis-angle", "value": [0, 0, 1, 90]}}, "ghosts": {"keys": true, "t": [0.25]},
      "trails": {"points": [[1, 0, 0]], "samples": 5})");
  const auto r = scene::resolve(s);
  ASSERT_EQ(r.ghosts.size(), 3u);
  expect_near(r.ghosts[0] * Vec3<double>(1, 0, 0), Vec3<double>(std::cos(kPi / 8), std::sin(kPi / 8), 0));
  ASSERT_EQ(r.trails.size(), 1u);
  ASSERT_EQ(r.trails[0].size(), 5u);
  expect_near(r.trails[0].front(), Vec3<double>(1, 0, 0));
  expect_near(r.trails[0].back(), Vec3<double>(0, 1, 0));

  const auto integ = scene::resolve(parse(R"("integration": {"steps": 10}, "trails": {"points": [[0, 1, 0]], "samples": 4})"));
  ASSERT_EQ(integ.trails.size(), 1u);
  EXPECT_EQ(integ.trails[0].size(), 4u);  // steps 0, 4, 8 and the last
}

TEST(Resolve, FramesWalkTheMotion) {
  const auto s = parse(R"("interpolation": {"from": {"rep": "quat", "value": [1, 0, 0, 0]},
      "to": {"rep": "axis-angle", "value": [0, 0, 1, 90]}, "t": 0.9})");
  EXPECT_EQ(std::get<scene::Interpolation>(scene::frame_of(s, 0, 5).body).t, 0.0);
  EXPECT_EQ(std::get<scene::Interpolation>(scene::frame_of(s, 2, 5).body).t, 0.5);
  EXPECT_EQ(std::get<scene::Interpolation>(scene::frame_of(s, 4, 5).body).t, 1.0);
  const auto ig = parse(R"("integration": {"steps": 30})");
  EXPECT_EQ(std::get<scene::Integration>(scene::frame_of(ig, 1, 4).body).steps, 10);
  EXPECT_EQ(std::get<scene::Integration>(scene::frame_of(ig, 3, 4).body).steps, 30);
}

}  // namespace

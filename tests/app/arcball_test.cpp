// The arcball's mathematics, no display: direction of a drag, the doubled angle, path independence
// (the reason for the doubling), the rim, and Shoemake's axis constraints.
#include "app/arcball.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

namespace {

constexpr double kPi = 3.14159265358979323846;

app::Arcball ball_400() {
  app::Arcball b;
  b.set_circle({400.0, 300.0}, 200.0);  // centre (400, 300) px, radius 200 px
  return b;
}

glm::dquat as_quat(const app::BallRotation& r) { return glm::angleAxis(r.angle, r.axis); }

// Drags through the given pixels and returns the product of the increments (latest on the left).
glm::dquat drag_path(app::Arcball& b, std::initializer_list<glm::dvec2> path,
                     const std::array<glm::dvec3, 3>* axes = nullptr) {
  auto it = path.begin();
  b.begin(*it, axes);
  glm::dquat q(1, 0, 0, 0);
  for (++it; it != path.end(); ++it) q = as_quat(b.drag(*it)) * q;
  b.end();
  return q;
}

TEST(Arcball, BallPointCentreIsTowardViewer) {
  const app::Arcball b = ball_400();
  const glm::dvec3 p = b.ball_point({400, 300});
  EXPECT_NEAR(p.z, 1.0, 1e-12);
  const glm::dvec3 up = b.ball_point({400, 200});  // screen y down → ball y up
  EXPECT_GT(up.y, 0.0);
  EXPECT_NEAR(glm::length(up), 1.0, 1e-12);
}

TEST(Arcball, OutsideTheCircleLandsOnTheRim) {
  const app::Arcball b = ball_400();
  const glm::dvec3 p = b.ball_point({1000, 300});
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.z, 0.0, 1e-12);
}

TEST(Arcball, DraggingRightTurnsTheNearSideRight) {
  app::Arcball b = ball_400();
  const glm::dquat q = drag_path(b, {{400, 300}, {460, 300}});
  const glm::dvec3 nose = q * glm::dvec3(0, 0, 1);  // nose pointing at the viewer
  EXPECT_GT(nose.x, 0.1);
  EXPECT_NEAR(nose.y, 0.0, 1e-12);
}

TEST(Arcball, DraggingUpTurnsTheNearSideUp) {
  app::Arcball b = ball_400();
  const glm::dvec3 nose = drag_path(b, {{400, 300}, {400, 250}}) * glm::dvec3(0, 0, 1);
  EXPECT_GT(nose.y, 0.1);
}

TEST(Arcball, ShoemakeDoublesTheArcAngle) {
  app::Arcball b = ball_400();
  b.begin({400, 300});
  // From the centre to half the radius: the arc angle is asin(0.5) = 30°, Shoemake turns 60°.
  const app::BallRotation r = b.drag({500, 300});
  EXPECT_NEAR(r.angle, 2.0 * std::asin(0.5), 1e-12);
  b.end();
  b.set_arc_angle(app::ArcAngle::Single);
  b.begin({400, 300});
  EXPECT_NEAR(b.drag({500, 300}).angle, std::asin(0.5), 1e-12);
}

TEST(Arcball, DoubledIncrementsTelescopeToTheEndpoints) {
  app::Arcball b = ball_400();
  const glm::dquat wiggly = drag_path(b, {{400, 300}, {450, 250}, {520, 330}, {380, 400}, {470, 360}});
  const glm::dquat direct = drag_path(b, {{400, 300}, {470, 360}});
  EXPECT_NEAR(std::abs(glm::dot(wiggly, direct)), 1.0, 1e-12);
}

TEST(Arcball, DoubledClosedLoopLeavesNoRotation) {
  app::Arcball b = ball_400();
  const glm::dquat loop = drag_path(b, {{400, 300}, {500, 300}, {500, 200}, {400, 200}, {400, 300}});
  EXPECT_NEAR(std::abs(loop.w), 1.0, 1e-12);
}

TEST(Arcball, SingleAngleClosedLoopLeavesARotation) {
  // The reason Shoemake's doubling is the default: with the lecture's θ a closed loop drifts.
  app::Arcball b = ball_400();
  b.set_arc_angle(app::ArcAngle::Single);
  const glm::dquat loop = drag_path(b, {{400, 300}, {500, 300}, {500, 200}, {400, 200}, {400, 300}});
  EXPECT_LT(std::abs(loop.w), 1.0 - 1e-4);
}

TEST(Arcball, RimDragSpinsAboutTheViewAxis) {
  app::Arcball b = ball_400();
  b.begin({700, 300});                          // right of the circle
  const app::BallRotation r = b.drag({400, 0});  // above it: a quarter turn round the rim
  EXPECT_NEAR(std::abs(r.axis.z), 1.0, 1e-12);
  EXPECT_GT(r.axis.z, 0.0);  // counter-clockwise on screen = +z toward the viewer
  EXPECT_NEAR(r.angle, kPi, 1e-12);  // 90° of arc, doubled
}

TEST(Arcball, ConstraintPicksTheNearestAxisAndTurnsAboutIt) {
  app::Arcball b = ball_400();
  const std::array<glm::dvec3, 3> axes{glm::dvec3{1, 0, 0}, glm::dvec3{0, 1, 0}, glm::dvec3{0, 0, 1}};
  // Starting near the horizontal diameter: the y axis' circle (the horizontal great circle)
  // is nearest, so a diagonal drag only turns about y.
  b.begin({480, 305}, &axes);
  EXPECT_EQ(b.constraint_index(), 1);
  const app::BallRotation r = b.drag({540, 360});
  EXPECT_NEAR(std::abs(r.axis.y), 1.0, 1e-15);
  EXPECT_NEAR(r.axis.x, 0.0, 1e-15);
  EXPECT_GT(r.angle, 0.0);
  b.end();
  // Near the rim the z axis' circle (the rim) is nearest.
  b.begin({598, 380}, &axes);  // outside the circle, off the diagonals: on the rim
  EXPECT_EQ(b.constraint_index(), 2);
}

TEST(Arcball, ConstrainToAxisStaysOnTheFrontHemisphere) {
  const glm::dvec3 p = app::constrain_to_axis({0.3, 0.2, -0.9}, {1, 0, 0});
  EXPECT_NEAR(p.x, 0.0, 1e-12);
  EXPECT_GE(p.z, 0.0);
  EXPECT_NEAR(glm::length(p), 1.0, 1e-12);
}

}  // namespace

// Known frames checked by their content: the nose lands where the orientation and camera put it.
#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include "render/overlays.hpp"
#include "render_test_util.hpp"

using render_test::find_pixels;
using render_test::is_nose_orange;
using render_test::offscreen;

namespace {

render::FrameDesc plain_frame(double yaw_deg, double pitch_deg = 0.0) {
  render::FrameDesc f;
  f.width = 240;
  f.height = 180;
  f.grid = f.world_axes = f.body_axes = false;
  f.camera.yaw_deg = yaw_deg;
  f.camera.pitch_deg = pitch_deg;
  return f;
}

}  // namespace

TEST(RenderContent, IdentityNosePointsToPlusXOnTheRight) {
  // Camera at -Y looking at +Y: +X is to the right of the picture.
  const pixels::Rgba8Image im = offscreen().render(plain_frame(-90));
  const auto nose = find_pixels(im, is_nose_orange);
  ASSERT_GT(nose.count, 20);
  EXPECT_GT(nose.x, im.width * 0.60);
  EXPECT_NEAR(nose.y, im.height * 0.5, im.height * 0.1);
}

TEST(RenderContent, TurnedHalfwayTheNoseIsOnTheLeft) {
  render::FrameDesc f = plain_frame(-90);
  f.body = render::overlay::axis_rotation(2, glm::pi<double>());
  const auto nose = find_pixels(offscreen().render(f), is_nose_orange);
  ASSERT_GT(nose.count, 20);
  EXPECT_LT(nose.x, f.width * 0.40);
}

TEST(RenderContent, LectureExampleZBy90MovesTheNoseToPlusY) {
  // The lecture's "Example": rotation about z by 90°. The nose (+x) goes to +y. Seen from +X
  // (yaw 0), +Y is to the right; seen from -Y (yaw -90) the nose points away, to the centre.
  render::FrameDesc f = plain_frame(0);
  f.body = render::overlay::axis_rotation(2, glm::half_pi<double>());
  const auto from_front = find_pixels(offscreen().render(f), is_nose_orange);
  ASSERT_GT(from_front.count, 20);
  EXPECT_GT(from_front.x, f.width * 0.60);
  // Identity seen from +X: the nose points at the viewer, in the middle.
  const auto head_on = find_pixels(offscreen().render(plain_frame(0)), is_nose_orange);
  ASSERT_GT(head_on.count, 5);
  EXPECT_NEAR(head_on.x, f.width * 0.5, f.width * 0.08);
}

TEST(RenderContent, RowsAreTopDown) {
  // Pitch the nose up (negative pitch about +y: right-hand rule) and look from the side: the
  // nose is in the upper half of the image, i.e. at small row numbers.
  render::FrameDesc f = plain_frame(-90);
  f.body = render::overlay::axis_rotation(1, -glm::half_pi<double>() * 0.6);
  const auto nose = find_pixels(offscreen().render(f), is_nose_orange);
  ASSERT_GT(nose.count, 20);
  EXPECT_LT(nose.y, f.height * 0.40);
}

TEST(RenderContent, BodyAxesFollowTheMatrixColumns) {
  render::FrameDesc f = plain_frame(-90);
  f.body_axes = true;
  f.mesh = nullptr;
  f.body = render::overlay::axis_rotation(1, -glm::half_pi<double>());  // body x → world +z
  const auto red = find_pixels(offscreen().render(f), [](glm::vec3 c) {
    return c.r > 0.5f && c.g < 0.25f && c.b < 0.25f;
  });
  ASSERT_GT(red.count, 20);
  EXPECT_LT(red.y, f.height * 0.4) << "the body's x axis points up";
  EXPECT_NEAR(red.x, f.width * 0.5, f.width * 0.08);
}

TEST(RenderContent, SquashedAndSingularMatricesDrawHonestly) {
  auto& o = offscreen();
  render::FrameDesc f = plain_frame(-60, 20);
  f.background = {1, 1, 1, 1};
  const auto covered = [&](const glm::dmat3& body) {
    f.body = body;
    return find_pixels(o.render(f), [](glm::vec3 c) { return c != glm::vec3(1.0f); }).count;
  };
  const int full = covered(glm::dmat3(1.0));
  const int squashed = covered(glm::dmat3(0.5));  // matrix lerp of opposite rotations shrinks the body
  const int mirrored = covered(glm::dmat3(1, 0, 0, 0, -1, 0, 0, 0, 1));
  const int flat = covered(glm::dmat3(1, 0, 0, 0, 1, 0, 0, 0, 0));  // det 0: squashed into a plane
  const int line = covered(glm::dmat3(1, 0, 0, 0, 0, 0, 0, 0, 0));  // rank 1
  EXPECT_LT(squashed, full * 0.5);
  EXPECT_NEAR(mirrored, full, full * 0.1);
  EXPECT_GT(flat, 0);
  EXPECT_GE(line, 0);
}

TEST(RenderContent, GimbalLockHighlightsRings) {
  auto& o = offscreen();
  render::FrameDesc f = plain_frame(-60, 25);
  // The lock colour (0.95, 0.10, 0.80) as lit; strict enough that an edge pixel blending the red
  // and blue rings (≈ 0.5, 0.2, 0.5) is not taken for it.
  const auto magenta = [](glm::vec3 c) { return c.r > 0.6f && c.b > 0.5f && c.g < 0.3f; };
  f.gimbal = render::GimbalRings{{2, 1, 0}, true, {0.3, 0.2, 0.1}, false};
  EXPECT_EQ(find_pixels(o.render(f), magenta).count, 0);
  f.gimbal->angles_rad[1] = glm::half_pi<double>();
  f.gimbal->locked = true;
  EXPECT_GT(find_pixels(o.render(f), magenta).count, 100);
}

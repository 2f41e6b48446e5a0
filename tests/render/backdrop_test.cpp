// The canvas's two layers and the backdrop cache (renderer.hpp, backdrop_cache.hpp): a backdrop
// that did not change is copied back — and gives exactly the pixels drawing it gives — while any
// change of what it depends on is drawn afresh; ghosts stay behind the body.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include <glad/gl.h>

#include "render/overlays.hpp"
#include "render/renderer.hpp"
#include "render/shapes.hpp"
#include "render_test_util.hpp"

using render_test::find_pixels;
using render_test::is_nose_orange;
using render_test::offscreen;

namespace {

render::FrameDesc keys_frame() {
  render::FrameDesc f;
  f.width = 200;
  f.height = 150;
  f.body = render::overlay::axis_rotation(2, 0.4);
  f.ghosts.push_back({render::overlay::axis_rotation(2, -0.6), {0.55f, 0.55f, 0.6f}, 0.22f});
  f.ghosts.push_back({render::overlay::axis_rotation(1, 0.7), {0.2f, 0.4f, 0.9f}, 0.22f});
  f.trails.push_back({glm::vec4(0.9f, 0.3f, 0.5f, 1.0f), {{1, 0, 0}, {0.7, 0.7, 0}, {0, 1, 0}}, 4.0f});
  return f;
}

// The frame's image drawn with none of its backdrop kept: after an unrelated frame drawn twice (so
// that one is what is kept), nothing can be copied.
pixels::Rgba8Image drawn_afresh(const render::FrameDesc& f) {
  render::FrameDesc other;
  other.width = 64;
  other.height = 48;
  offscreen().render(other);
  offscreen().render(other);
  const pixels::Rgba8Image image = offscreen().render(f);
  EXPECT_FALSE(offscreen().renderer().backdrop_reused());
  return image;
}

// Draws `f` until its backdrop is kept (twice running), then checks the next frame copies it.
void keep_backdrop_of(const render::FrameDesc& f) {
  offscreen().render(f);
  offscreen().render(f);
  offscreen().render(f);
  ASSERT_TRUE(offscreen().renderer().backdrop_reused());
}

render::FrameDesc f_without_ghost(render::FrameDesc f) {
  f.ghosts.clear();
  return f;
}

}  // namespace

TEST(Backdrop, AStillBackdropIsCopiedBackWithTheSamePixels) {
  const render::FrameDesc f = keys_frame();
  const pixels::Rgba8Image fresh = drawn_afresh(f);
  const pixels::Rgba8Image once_more = offscreen().render(f);  // same as the last: kept now, not yet used
  EXPECT_FALSE(offscreen().renderer().backdrop_reused());
  const pixels::Rgba8Image copied = offscreen().render(f);
  EXPECT_TRUE(offscreen().renderer().backdrop_reused());
  EXPECT_EQ(once_more.rgba, fresh.rgba);
  EXPECT_EQ(copied.rgba, fresh.rgba);
}

TEST(Backdrop, OnlyTheBodyMovingKeepsTheBackdrop) {
  // While an interpolation plays, the body moves over still keys: the backdrop is copied, and the
  // frame is the one drawn from scratch.
  render::FrameDesc moved = keys_frame();
  moved.body = render::overlay::axis_rotation(2, 1.1);
  moved.trails[0].points.push_back({-0.5, 0.8, 0.2});
  const pixels::Rgba8Image expected = drawn_afresh(moved);
  keep_backdrop_of(keys_frame());
  const pixels::Rgba8Image image = offscreen().render(moved);
  EXPECT_TRUE(offscreen().renderer().backdrop_reused());
  EXPECT_EQ(image.rgba, expected.rgba);
}

TEST(Backdrop, AnyChangeOfTheBackdropIsDrawnAfresh) {
  offscreen();
  const render::Mesh& ball = offscreen().upload(render::shapes::sphere(8, 14));
  const std::vector<std::pair<std::string, std::function<void(render::FrameDesc&)>>> changes = {
      {"a ghost's pose", [](render::FrameDesc& f) { f.ghosts[1].body = render::overlay::axis_rotation(0, 0.5); }},
      {"a ghost's colour", [](render::FrameDesc& f) { f.ghosts[0].color = {0.9f, 0.2f, 0.2f}; }},
      {"a ghost's opacity", [](render::FrameDesc& f) { f.ghosts[0].alpha = 0.6f; }},
      {"one ghost fewer", [](render::FrameDesc& f) { f.ghosts.pop_back(); }},
      {"the camera", [](render::FrameDesc& f) { f.camera.yaw_deg += 10.0; }},
      {"the grid", [](render::FrameDesc& f) { f.grid = false; }},
      {"the background", [](render::FrameDesc& f) { f.background = {0.1f, 0.1f, 0.12f, 1.0f}; }},
      {"the UI scale", [](render::FrameDesc& f) { f.ui_scale = 2.0f; }},
      {"the ghosts' mesh", [&](render::FrameDesc& f) { f.mesh = &ball; }},
      {"the sample count", [](render::FrameDesc& f) { f.msaa_samples = 0; }},
  };
  for (const auto& [what, change] : changes) {
    render::FrameDesc changed = keys_frame();
    change(changed);
    const pixels::Rgba8Image expected = drawn_afresh(changed);
    keep_backdrop_of(keys_frame());
    const pixels::Rgba8Image image = offscreen().render(changed);
    EXPECT_FALSE(offscreen().renderer().backdrop_reused()) << what;
    EXPECT_EQ(image.rgba, expected.rgba) << what;
  }
}

TEST(Backdrop, GhostsStayBehindTheBody) {
  // A ghost enclosing the body (the same pose, 1.3× larger) is in front of it everywhere, yet the
  // body is not veiled: its nose shows exactly as without the ghost (single-sampled, so no edge
  // pixel mixes the ghost in).
  render::FrameDesc f;
  f.msaa_samples = 0;
  f.width = 240;
  f.height = 180;
  f.grid = f.world_axes = f.body_axes = false;
  f.camera.yaw_deg = -90.0;
  f.camera.pitch_deg = 0.0;
  const auto alone = find_pixels(offscreen().render(f), is_nose_orange);
  f.ghosts.push_back({glm::dmat3(1.3), {0.2f, 0.4f, 0.9f}, 0.5f});
  const auto behind = find_pixels(offscreen().render(f), is_nose_orange);
  ASSERT_GT(alone.count, 20);
  EXPECT_EQ(behind.count, alone.count);
  EXPECT_DOUBLE_EQ(behind.x, alone.x);
  // ...and the ghost was drawn: around the body, where only it is, the picture changed.
  const pixels::Rgba8Image with = offscreen().render(f), without = offscreen().render(f_without_ghost(f));
  int changed = 0;
  for (std::size_t i = 0; i < with.rgba.size(); i += 4)
    changed += with.rgba[i] != without.rgba[i] || with.rgba[i + 1] != without.rgba[i + 1] || with.rgba[i + 2] != without.rgba[i + 2];
  EXPECT_GT(changed, 300);
}

TEST(Backdrop, FromBelowTheGroundTheGridIsInFrontOfTheBody) {
  // Seen from under the ground plane the grid is nearer than the body: it crosses the body's pixels
  // (single-sampled, so edges do not count), as it did not from above.
  render::FrameDesc f;
  f.width = 240;
  f.height = 180;
  f.msaa_samples = 0;
  f.world_axes = f.body_axes = false;
  f.camera.pitch_deg = -35.0;
  render::FrameDesc bare = f;
  bare.grid = false;
  const pixels::Rgba8Image with_grid = offscreen().render(f), without = offscreen().render(bare);
  const glm::vec4 bg = f.background;
  int body = 0, crossed = 0;
  for (std::size_t i = 0; i < without.rgba.size(); i += 4) {
    const auto at = [&](const pixels::Rgba8Image& im, int c) { return im.rgba[i + static_cast<std::size_t>(c)] / 255.0f; };
    const bool is_body = std::abs(at(without, 0) - bg.r) + std::abs(at(without, 1) - bg.g) + std::abs(at(without, 2) - bg.b) > 0.05f;
    if (!is_body) continue;
    ++body;
    if (with_grid.rgba[i] != without.rgba[i] || with_grid.rgba[i + 1] != without.rgba[i + 1]) ++crossed;
  }
  ASSERT_GT(body, 500);
  EXPECT_GT(crossed, 20);
  f.camera.pitch_deg = 35.0;  // from above: under the body
  bare.camera.pitch_deg = 35.0;
  const pixels::Rgba8Image above = offscreen().render(f), above_bare = offscreen().render(bare);
  int differ_on_body = 0;
  for (std::size_t i = 0; i < above.rgba.size(); i += 4) {
    const bool is_body = std::abs(above_bare.rgba[i] / 255.0f - bg.r) + std::abs(above_bare.rgba[i + 1] / 255.0f - bg.g) +
                             std::abs(above_bare.rgba[i + 2] / 255.0f - bg.b) > 0.05f;
    if (is_body && (above.rgba[i] != above_bare.rgba[i] || above.rgba[i + 1] != above_bare.rgba[i + 1])) ++differ_on_body;
  }
  EXPECT_LT(differ_on_body, crossed);
}

namespace {

pixels::Rgba8Image canvas_image(const std::vector<render::CanvasTile>& tiles, int width, int height, glm::vec4 background) {
  render::Renderer& r = offscreen().renderer();
  r.draw_canvas(width, height, 4, background, tiles);
  r.end_frame();
  return r.read_rgba();
}

}  // namespace

TEST(Backdrop, ACanvasOfTilesKeepsItsBackdropAndRedrawsWhenATileMoves) {
  offscreen();
  const render::FrameDesc a = keys_frame();
  render::FrameDesc b = keys_frame();
  b.camera.yaw_deg = 10.0;
  b.background = {0.85f, 0.9f, 0.97f, 1.0f};  // a tile of its own colour: cleared in its rectangle
  const glm::vec4 bg = a.background;
  const std::vector<render::CanvasTile> tiles{{&a, 0, 0}, {&b, 200, 0}}, swapped{{&b, 0, 0}, {&a, 200, 0}};
  const pixels::Rgba8Image drawn = canvas_image(tiles, 400, 150, bg);
  EXPECT_FALSE(offscreen().renderer().backdrop_reused());
  canvas_image(tiles, 400, 150, bg);
  const pixels::Rgba8Image copied = canvas_image(tiles, 400, 150, bg);
  EXPECT_TRUE(offscreen().renderer().backdrop_reused());
  EXPECT_EQ(copied.rgba, drawn.rgba);
  // The same tiles at each other's places: another backdrop.
  const pixels::Rgba8Image moved = canvas_image(swapped, 400, 150, bg);
  EXPECT_FALSE(offscreen().renderer().backdrop_reused());
  EXPECT_NE(moved.rgba, drawn.rgba);
  // The state the caller gets back: the whole depth range, no scissor.
  GLfloat range[2] = {-1, -1};
  glGetFloatv(GL_DEPTH_RANGE, range);
  EXPECT_EQ(range[0], 0.0f);
  EXPECT_EQ(range[1], 1.0f);
  EXPECT_FALSE(glIsEnabled(GL_SCISSOR_TEST));
}

// The first ghost over the bare background is drawn in one pass, blended in the shader
// (renderer.cpp draw_backdrop); any other ghost in two, blended by GL. The two ways draw the same
// picture to a level of rounding — compared here by putting an invisible ghost first (a zero
// matrix: no triangle has area), which sends the real one down the two-pass way.
TEST(Backdrop, TheOnePassGhostLooksAsTheTwoPassOne) {
  render::FrameDesc f;
  f.width = 240;
  f.height = 180;
  f.grid = f.world_axes = false;
  f.body = render::overlay::axis_rotation(2, 0.9);
  f.ghosts.push_back({render::overlay::axis_rotation(1, 0.6), {0.5f, 0.5f, 0.55f}, 0.25f});
  const pixels::Rgba8Image one_pass = offscreen().render(f);
  f.ghosts.insert(f.ghosts.begin(), render::Ghost{glm::dmat3(0.0), {1.0f, 0.0f, 0.0f}, 1.0f});
  const pixels::Rgba8Image two_pass = offscreen().render(f);
  ASSERT_EQ(one_pass.rgba.size(), two_pass.rgba.size());
  int max_difference = 0;
  for (std::size_t i = 0; i < one_pass.rgba.size(); ++i)
    max_difference = std::max(max_difference, std::abs(int{one_pass.rgba[i]} - int{two_pass.rgba[i]}));
  EXPECT_LE(max_difference, 1);
  // ...and the ghost is there at all: without it hundreds of pixels differ by more than that.
  f.ghosts.clear();
  const pixels::Rgba8Image none = offscreen().render(f);
  int veiled = 0;
  for (std::size_t i = 0; i < none.rgba.size(); i += 4)
    veiled += std::abs(int{none.rgba[i]} - int{one_pass.rgba[i]}) > 3;
  EXPECT_GT(veiled, 300);
}

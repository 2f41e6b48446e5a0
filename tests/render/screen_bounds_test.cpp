// screen_bounds.hpp: every pixel a frame's parts draw lies inside their rectangles (else the
// renderer's partial resolve would leave stale pixels on screen), and the rectangles are tight
// enough to be worth it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "render/mesh.hpp"
#include "render/overlays.hpp"
#include "render/renderer.hpp"
#include "render/resolve_regions.hpp"
#include "render/screen_bounds.hpp"
#include "render/view.hpp"
#include "render_test_util.hpp"

using render_test::offscreen;

namespace {

// The pixels of `image` (rows top-down) that are not the background, outside `rect` (y up).
int drawn_outside(const pixels::Rgba8Image& image, glm::vec4 background, const render::PixelRect& rect) {
  int outside = 0;
  for (int row = 0; row < image.height; ++row)
    for (int x = 0; x < image.width; ++x) {
      const int y = image.height - 1 - row;
      const std::uint8_t* p = &image.rgba[static_cast<std::size_t>((row * image.width + x) * 4)];
      bool bg = true;
      for (int c = 0; c < 3; ++c) bg = bg && std::abs(p[c] - background[c] * 255.0f) < 1.5f;
      if (!bg && !(x >= rect.x0 && x < rect.x1 && y >= rect.y0 && y < rect.y1)) ++outside;
    }
  return outside;
}

render::FrameDesc tile_frame() {  // as the lecture's race tiles: no grid, a light background
  render::FrameDesc f;
  f.width = 405;
  f.height = 300;
  f.grid = false;
  f.world_axes = false;
  return f;
}

struct Case {
  std::string name;
  render::FrameDesc frame;
};

std::vector<Case> foreground_cases() {
  std::vector<Case> cases;
  render::FrameDesc f = tile_frame();
  cases.push_back({"airplane", f});
  f.body = render::overlay::axis_rotation(0, 1.1) * render::overlay::axis_rotation(2, 0.7);
  f.world_axes = true;
  cases.push_back({"turned, world axes", f});
  f.body = glm::dmat3(0.6, 0.1, 0.0, -0.1, 0.3, 0.2, 0.0, 0.1, 0.25);  // a matrix lerp: squashed
  cases.push_back({"squashed", f});
  f.body = glm::dmat3(1.5, 0.4, 0.1, 0.2, 1.4, -0.3, 0.0, 0.5, 1.6);  // unnormalized integration: grown, sheared
  cases.push_back({"grown and sheared", f});
  f.body = glm::dmat3(-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0);  // mirrored
  f.ui_scale = 2.0f;
  cases.push_back({"mirrored, UI scale 2", f});
  f = tile_frame();
  f.camera.pitch_deg = 80.0;
  f.camera.yaw_deg = 135.0;
  f.camera.distance = 4.0;
  f.gimbal = render::GimbalRings{{2, 1, 0}, true, {0.3, 1.2, -0.4}, false};
  cases.push_back({"gimbal from above, close", f});
  f = tile_frame();
  f.camera.pitch_deg = -30.0;
  f.trails.push_back({glm::vec4(0.8f, 0.2f, 0.5f, 1.0f), {}, 6.0f});
  for (int k = 0; k <= 40; ++k) {
    const double a = 0.15 * k;
    f.trails.back().points.push_back({1.3 * std::cos(a), 1.3 * std::sin(a), 0.4 * std::sin(2 * a)});
  }
  f.trails.push_back({glm::vec4(0.2f, 0.3f, 0.9f, 1.0f), {{0, 0, 0}, {0.2, 1.9, 0.3}}, 8.0f});
  cases.push_back({"trails from below", f});
  f.ui_scale = 4.0f;  // the widest lines and letters: their quads' corners reach √2 × half a width
  f.trails.push_back({glm::vec4(0.1f, 0.6f, 0.3f, 1.0f), {{0.0, 0.0, 0.0}, {1.0, -1.0, 1.0}}, 5.0f});
  cases.push_back({"trails and letters at UI scale 4", f});
  return cases;
}

}  // namespace

TEST(ScreenBounds, NothingTheForegroundDrawsLiesOutsideItsParts) {
  for (const Case& c : foreground_cases()) {
    const pixels::Rgba8Image image = offscreen().render(c.frame);
    const auto parts = render::screen_parts(c.frame, offscreen().renderer().airplane());
    EXPECT_EQ(drawn_outside(image, c.frame.background, render::bounds_of(parts)), 0) << c.name;
  }
}

TEST(ScreenBounds, NothingAGhostDrawsLiesOutsideItsPart) {
  render::FrameDesc f = tile_frame();
  f.body = glm::dmat3(0.0);  // no body (a singular map draws nothing), no axes: only the ghosts
  f.body_axes = false;
  f.ghosts.push_back({render::overlay::axis_rotation(2, 2.0), {0.55f, 0.55f, 0.6f}, 0.4f});
  f.ghosts.push_back({render::overlay::axis_rotation(0, -0.9) * 1.3, {0.2f, 0.4f, 0.9f}, 0.4f});
  const pixels::Rgba8Image image = offscreen().render(f);
  std::vector<render::ScreenPart> parts = render::screen_parts(f, offscreen().renderer().airplane());
  ASSERT_EQ(parts.size(), 3u);  // the two ghosts first (in drawing order), then the body
  parts.pop_back();
  EXPECT_GT(parts[0].rect.area(), 0);
  EXPECT_EQ(drawn_outside(image, f.background, render::bounds_of(parts)), 0);
}

// Worth it: the race tile's airplane with its axes is under half of the tile, each part much less.
TEST(ScreenBounds, ARaceTilesBodyIsUnderHalfOfIt) {
  const render::FrameDesc f = tile_frame();
  const auto parts = render::screen_parts(f, offscreen().renderer().airplane());
  const long long tile = static_cast<long long>(f.width) * f.height;
  EXPECT_LT(render::bounds_of(parts).area(), tile / 2);
  EXPECT_EQ(parts.size(), 4u);  // the body and its three axes
}

// Part by part: two frames that differ in one part differ only inside changed_between's rectangle
// (which unites the part's two places) — each part's own rectangle holds its own pixels.
TEST(ScreenBounds, AFrameDiffersOnlyWhereAPartChanged) {
  render::FrameDesc base = tile_frame();
  base.gimbal = render::GimbalRings{{2, 1, 0}, true, {0.3, 0.5, -0.4}, false};
  base.trails.push_back({glm::vec4(0.8f, 0.2f, 0.5f, 1.0f), {{1.2, 0.0, 0.3}, {0.9, 0.8, 0.3}, {0.0, 1.2, 0.3}}, 5.0f});
  base.ghosts.push_back({render::overlay::axis_rotation(2, 1.5), {0.5f, 0.5f, 0.55f}, 0.35f});
  base.ui_scale = 2.0f;
  std::vector<Case> changed;
  render::FrameDesc f = base;
  f.body = render::overlay::axis_rotation(0, 0.3);
  changed.push_back({"body (and its axes)", f});
  f = base;
  f.gimbal->angles_rad[1] = 1.2;
  changed.push_back({"gimbal angle", f});
  f = base;
  f.gimbal->locked = true;
  changed.push_back({"gimbal locked", f});
  f = base;
  f.trails[0].points.push_back({-0.9, 0.8, 0.3});
  changed.push_back({"trail grown", f});
  f = base;
  f.ghosts[0].body = render::overlay::axis_rotation(1, 0.8);
  changed.push_back({"ghost", f});
  f = base;
  f.body_axes = false;
  changed.push_back({"axes gone", f});
  const render::Mesh& mesh = offscreen().renderer().airplane();
  const pixels::Rgba8Image before = offscreen().render(base);
  render::CanvasState a;
  a.backdrop.width = base.width;
  a.backdrop.height = base.height;
  a.backdrop.tiles.push_back(
      {0, 0, base.width, base.height, base.background, base.camera, base.grid, base.ui_scale, {}, 0});
  a.parts.push_back(render::screen_parts(base, mesh));
  for (const Case& c : changed) {
    const pixels::Rgba8Image after = offscreen().render(c.frame);
    render::CanvasState b = a;
    b.parts[0] = render::screen_parts(c.frame, mesh);
    const std::vector<render::PixelRect> rects = render::changed_between(a, b);
    ASSERT_EQ(rects.size(), 1u) << c.name;
    int outside = 0;
    for (int row = 0; row < after.height; ++row)
      for (int x = 0; x < after.width; ++x) {
        const int y = after.height - 1 - row;
        const std::size_t i = static_cast<std::size_t>((row * after.width + x) * 4);
        const bool differs = !std::equal(&before.rgba[i], &before.rgba[i] + 4, &after.rgba[i]);
        const render::PixelRect& r = rects[0];
        if (differs && !(x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1)) ++outside;
      }
    EXPECT_EQ(outside, 0) << c.name;
    EXPECT_LT(rects[0].area(), static_cast<long long>(base.width) * base.height) << c.name;
  }
}

TEST(ScreenBounds, APointBehindTheEyeMakesItsPartTheWholeFrame) {
  render::FrameDesc f = tile_frame();
  f.camera.distance = 3.0;
  f.trails.push_back({glm::vec4(1, 0, 0, 1), {{0, 0, 0}, glm::dvec3(5.0 * 0.5, 5.0 * -0.866, 1.8)}, 4.0f});
  const auto parts = render::screen_parts(f, offscreen().renderer().airplane());
  EXPECT_EQ(parts.back().rect, (render::PixelRect{0, 0, f.width, f.height}));
}

namespace {

// The box of the pixels not of the background (empty if none), in GL's pixels (y up).
render::PixelRect drawn_box(const pixels::Rgba8Image& image, glm::vec4 background) {
  render::PixelRect box;
  for (int row = 0; row < image.height; ++row)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = &image.rgba[static_cast<std::size_t>((row * image.width + x) * 4)];
      bool bg = true;
      for (int c = 0; c < 3; ++c) bg = bg && std::abs(p[c] - background[c] * 255.0f) < 1.5f;
      const int y = image.height - 1 - row;
      if (!bg) box = render::unite(box, {x, y, x + 1, y + 1});
    }
  return box;
}

}  // namespace

// The body's rectangle follows its silhouette, not its box's corners carried through the turn:
// however it is turned, a few pixels more than what it draws on each side.
TEST(ScreenBounds, ATurnedBodysRectangleIsCloseToWhatItDraws) {
  render::FrameDesc f = tile_frame();
  f.body_axes = false;
  for (int k = 0; k < 6; ++k) {
    f.body = render::overlay::axis_rotation(k % 3, 0.4 + 0.5 * k) * render::overlay::axis_rotation((k + 1) % 3, 0.7);
    const pixels::Rgba8Image image = offscreen().render(f);
    const render::PixelRect drawn = drawn_box(image, f.background);
    const auto parts = render::screen_parts(f, offscreen().renderer().airplane());
    ASSERT_EQ(parts.size(), 1u);
    const render::PixelRect& r = parts[0].rect;
    EXPECT_EQ(render::intersect(r, drawn), drawn) << k;  // holds it
    EXPECT_LE(drawn.x0 - r.x0, 5) << k;
    EXPECT_LE(drawn.y0 - r.y0, 5) << k;
    EXPECT_LE(r.x1 - drawn.x1, 5) << k;
    EXPECT_LE(r.y1 - drawn.y1, 5) << k;
  }
}

// Many vertices: the corners of each grid cell's box, and still every vertex inside their hull —
// for any direction, no vertex is further along it than the furthest point.
TEST(ScreenBounds, AManyVertexMeshsHullPointsHoldEveryVertex) {
  std::vector<render::Vertex> vertices;
  for (int i = 0; i < 5000; ++i) {
    render::Vertex v{};
    const float a = 0.013f * i, b = 0.0071f * i;
    v.position = {2.0f * std::cos(a) * std::sin(b), 0.5f * std::sin(a) * std::sin(b), 0.8f * std::cos(b)};
    vertices.push_back(v);
  }
  const std::vector<glm::vec3> points = render::bounding_points(vertices);
  EXPECT_LE(points.size(), 8u * 64u);
  EXPECT_LT(points.size(), vertices.size());
  for (int d = 0; d < 200; ++d) {
    const glm::vec3 dir(std::cos(0.37f * d) * std::sin(0.11f * d), std::sin(0.37f * d) * std::sin(0.11f * d), std::cos(0.11f * d));
    float vmax = -1e30f, pmax = -1e30f;
    for (const render::Vertex& v : vertices) vmax = std::max(vmax, glm::dot(dir, v.position));
    for (const glm::vec3& p : points) pmax = std::max(pmax, glm::dot(dir, p));
    EXPECT_LE(vmax, pmax + 1e-5f) << d;
  }
  // Few: the distinct positions themselves.
  vertices.resize(10);
  vertices[9] = vertices[8];
  EXPECT_EQ(render::bounding_points(vertices).size(), 9u);
}

// A letter stays in the frame (view.hpp): where its anchor is well inside, beside it as asked; where
// the axis reaches out of the top (slide 22's growing matrix), moved down until the whole letter —
// the "y"'s descender and the strokes' width too — is inside, and no further; behind the eye, as asked.
TEST(ScreenBounds, AnAxisLetterStaysInsideTheFrame) {
  const render::FrameDesc f = tile_frame();
  const render::View v = render::make_view(f);
  const glm::vec2 asked(11.0f, 5.0f);
  const float letter = 11.0f, stroke = 2.4f;
  EXPECT_EQ(render::label_offset_in_frame(v, glm::vec3(0.0f), letter, asked, stroke), asked);
  const auto pixel = [&](glm::vec3 p) {
    const glm::vec4 c = v.view_proj * glm::vec4(p, 1.0f);
    return (glm::vec2(c) / c.w * 0.5f + 0.5f) * v.viewport;
  };
  const glm::vec3 high(0.0f, 0.0f, 3.0f);  // above the frame's top
  ASSERT_GT(pixel(high).y, static_cast<float>(f.height));
  const glm::vec2 moved = render::label_offset_in_frame(v, high, letter, asked, stroke);
  const glm::vec2 centre = pixel(high) + moved;
  EXPECT_FLOAT_EQ(moved.x, asked.x);                    // only down
  const float above = 0.5f * letter + 0.5f * 1.41421356f * stroke;  // the letter's reach above its centre
  EXPECT_LE(centre.y + above, static_cast<float>(f.height));
  EXPECT_GT(centre.y + above, static_cast<float>(f.height) - 3.0f);  // (no further than needed)
  const glm::vec3 low(0.0f, 0.0f, -3.0f);  // below the bottom: the descender kept in too
  const glm::vec2 up = render::label_offset_in_frame(v, low, letter, asked, stroke);
  EXPECT_GE(pixel(low).y + up.y - (0.95f * letter + 0.5f * 1.41421356f * stroke), 0.0f);
  const glm::vec3 behind = 2.0f * v.eye;  // behind the eye
  EXPECT_EQ(render::label_offset_in_frame(v, behind, letter, asked, stroke), asked);
}


// The renderer draws and resolves only what changed (resolve_regions.hpp): frame after frame of a
// canvas whose parts move in every way the lecture's views move them, what it shows is exactly
// what a renderer drawing it afresh shows — while it resolves much less than the canvas.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <glad/gl.h>

#include "render/gl_types.hpp"
#include "render/overlays.hpp"
#include "render/renderer.hpp"
#include "render/resolve_regions.hpp"
#include "render_test_util.hpp"

using render_test::offscreen;

namespace {

constexpr int kTileW = 120, kTileH = 90, kW = 2 * kTileW, kH = 2 * kTileH;

// A single-sampled colour target of its own (a window's default framebuffer, or the reference).
struct Target {
  render::Renderbuffer colour;
  render::Framebuffer fbo;
  int width, height;
  Target(int w, int h) : width(w), height(h) {
    glBindRenderbuffer(GL_RENDERBUFFER, colour.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour.id());
    glClearColor(1, 0, 1, 1);  // magenta: whatever is not overwritten shows
    glClear(GL_COLOR_BUFFER_BIT);
  }
  std::vector<std::uint8_t> read(int x, int y, int w, int h) const {
    return render_test::read_rect(fbo.id(), x, y, w, h);
  }
};

std::vector<render::CanvasTile> canvas_of(const std::vector<render::FrameDesc>& f) {
  return {{&f[0], 0, kTileH}, {&f[1], kTileW, kTileH}, {&f[2], 0, 0}, {&f[3], kTileW, 0}};
}

// The same canvas drawn and resolved whole: by a renderer of its own, for which it is the first.
std::vector<std::uint8_t> drawn_afresh(const std::vector<render::FrameDesc>& f) {
  render::Renderer fresh;
  fresh.draw_canvas(kW, kH, 4, f[0].background, canvas_of(f));
  fresh.end_frame();
  return fresh.read_rgba().rgba;
}

render::FrameDesc tile() {
  render::FrameDesc f;
  f.width = kTileW;
  f.height = kTileH;
  f.grid = true;
  f.world_axes = false;
  f.camera.distance = 8.0;
  return f;
}

glm::dvec3 on_circle(double a) { return {1.2 * std::cos(a), 1.2 * std::sin(a), 0.3}; }

// Frame k of four tiles: a turning body leaving a growing trail; a still body before a moving
// ghost; a trail kept as its last ten points and one shifting by two; a still tile whose axes go
// and come back, whose rings appear every fourth frame, and whose camera turns at frame 5.
std::vector<render::FrameDesc> frames_at(int k) {
  std::vector<render::FrameDesc> f(4, tile());
  f[0].body = render::overlay::axis_rotation(2, 0.06 * k);
  f[0].trails.push_back({glm::vec4(0.9f, 0.3f, 0.5f, 1.0f), {}, 4.0f});
  for (int i = 0; i <= k + 1; ++i) f[0].trails.back().points.push_back(on_circle(0.1 * i));
  f[1].ghosts.push_back({render::overlay::axis_rotation(1, 0.08 * k), {0.55f, 0.55f, 0.6f}, 0.35f});
  f[1].ghosts.push_back({render::overlay::axis_rotation(0, 0.7), {0.2f, 0.4f, 0.9f}, 0.35f});
  f[2].trails.push_back({glm::vec4(0.2f, 0.4f, 0.9f, 1.0f), {}, 5.0f});
  for (int i = k; i < k + 10; ++i) f[2].trails.back().points.push_back(on_circle(0.2 * i));
  f[3].world_axes = true;
  f[3].body_axes = k % 3 != 2;              // parts that go and come back
  if (k % 4 == 3) f[3].gimbal = render::GimbalRings{{2, 1, 0}, true, {0.2 * k, 0.4, 0.1}, k == 7};
  if (k >= 5) f[3].camera.yaw_deg = -20.0;
  f[2].trails.push_back({glm::vec4(0.1f, 0.6f, 0.3f, 1.0f), {}, 3.0f});  // a second trail, shifting by 2
  for (int i = 2 * k; i < 2 * k + 6; ++i) f[2].trails.back().points.push_back(0.8 * on_circle(-0.25 * i));
  return f;
}

}  // namespace

TEST(PartialResolve, ShowsWhatAFullResolveShowsAndResolvesLess) {
  render::Renderer& r = offscreen().renderer();
  const Target window(kW + 10, kH + 10);
  for (int k = 0; k < 10; ++k) {
    const std::vector<render::FrameDesc> f = frames_at(k);
    r.draw_canvas(kW, kH, 4, f[0].background, canvas_of(f));
    r.resolve_into(window.fbo.id(), 4, 6);
    EXPECT_EQ(window.read(4, 6, kW, kH), drawn_afresh(f)) << "frame " << k;
    const long long resolved = r.resolved_pixels();
    if (k == 5 || k == 6) {  // a camera turned: all of it, straight into the window; then the copy refilled
      EXPECT_EQ(resolved, kW * kH) << "frame " << k;
    } else if (k >= 2) {  // (frame 0 resolves all into the window, frame 1 fills the copy)
      EXPECT_GT(resolved, 0) << "frame " << k;
      EXPECT_LT(resolved, kW * kH / 2) << "frame " << k;
    }
  }
  // Nothing drawn since: nothing resolved, the same picture.
  const std::vector<std::uint8_t> last = window.read(4, 6, kW, kH);
  r.resolve_into(window.fbo.id(), 4, 6);
  EXPECT_EQ(r.resolved_pixels(), 0);
  EXPECT_EQ(window.read(4, 6, kW, kH), last);
}

// Another canvas in between (its own size: new buffers) leaves nothing of the first one's copy to
// rely on: drawn again, it is drawn and resolved whole.
TEST(PartialResolve, ACanvasOfAnotherSizeInBetweenStartsAfresh) {
  render::Renderer& r = offscreen().renderer();
  const std::vector<render::FrameDesc> f = frames_at(1), g = frames_at(2);
  r.draw_canvas(kW, kH, 4, f[0].background, canvas_of(f));
  r.end_frame();
  r.draw_canvas(kW, kH, 4, f[0].background, canvas_of(f));
  r.end_frame();
  render::FrameDesc other = tile();
  r.draw_canvas(64, 48, 4, other.background, {{&other, 0, 0}});  // drawn, never resolved
  r.draw_canvas(kW, kH, 4, g[0].background, canvas_of(g));
  r.end_frame();
  EXPECT_EQ(r.resolved_pixels(), kW * kH);
  EXPECT_EQ(r.read_rgba().rgba, drawn_afresh(g));
}

TEST(PartialResolve, EndFrameKeepsReadRgbaExact) {
  render::Renderer& r = offscreen().renderer();
  for (int k = 0; k < 6; ++k) {
    const std::vector<render::FrameDesc> f = frames_at(k);
    r.draw_canvas(kW, kH, 4, f[0].background, canvas_of(f));
    r.end_frame();
    EXPECT_EQ(r.read_rgba().rgba, drawn_afresh(f)) << "frame " << k;
    if (k >= 2 && k != 5) {  // (at 5 a camera turned)
      EXPECT_LT(r.resolved_pixels(), kW * kH / 2) << "frame " << k;
    }
  }
}

namespace {

render::ScreenPart segment(std::uint64_t slot, double at, int x) {
  render::ScreenPart p;
  p.slot = slot;
  p.what[0] = at;
  p.rect = {x, 0, x + 5, 5};
  return p;
}

render::CanvasState one_tile(std::vector<render::ScreenPart> parts) {
  render::CanvasState s;
  s.backdrop.width = 100;
  s.backdrop.height = 10;
  s.backdrop.tiles.push_back({0, 0, 100, 10, {}, {}, false, 1.0f, {}, 0});
  s.parts.push_back(std::move(parts));
  return s;
}

}  // namespace

// A trail kept as its last points drops its first segment and gains one: only the two ends changed.
TEST(PartialResolve, ATrailShiftedByASegmentChangedOnlyAtItsEnds) {
  const std::uint64_t trail = std::uint64_t{6} << 56;  // screen_bounds.cpp's trail-segment kind, trail 0
  ASSERT_TRUE(render::is_trail_segment(trail));
  std::vector<render::ScreenPart> a, b;
  for (int k = 0; k < 6; ++k) a.push_back(segment(trail | static_cast<std::uint64_t>(k), k, 10 * k));
  for (int k = 0; k < 6; ++k) b.push_back(segment(trail | static_cast<std::uint64_t>(k), k + 1, 10 * (k + 1)));
  const auto changed = render::changed_between(one_tile(a), one_tile(b));
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_EQ(changed[0], (render::PixelRect{0, 0, 65, 5}));  // united: from the first of a to the last of b
  // Only the last one differs: only it.
  b = a;
  b.back().what[0] = 42.0;
  EXPECT_EQ(render::changed_between(one_tile(a), one_tile(b)), (std::vector<render::PixelRect>{{50, 0, 55, 5}}));
  // Nothing differs: nothing.
  EXPECT_TRUE(render::changed_between(one_tile(a), one_tile(a)).empty());
}

// Changes far apart in one tile (a turning body, its trail's two ends) are rectangles of their own,
// not one box holding all of them: less is drawn, resolved and shown.
TEST(PartialResolve, ChangesFarApartInATileAreRectanglesOfTheirOwn) {
  auto bar = [](std::uint64_t slot, double at, int x) {
    render::ScreenPart p;
    p.slot = slot;
    p.what[0] = at;
    p.rect = {x, 20, x + 10, 80};
    return p;
  };
  render::CanvasState a = one_tile({bar(1, 0, 0), bar(2, 0, 30)}), b = a;
  a.backdrop.width = b.backdrop.width = 400;
  a.backdrop.height = b.backdrop.height = 100;
  a.backdrop.tiles[0].width = b.backdrop.tiles[0].width = 400;
  a.backdrop.tiles[0].height = b.backdrop.tiles[0].height = 100;
  b.parts[0] = {bar(1, 1, 0), bar(2, 1, 300)};  // the first changed in place, the second moved far
  const std::vector<render::PixelRect> changed = render::changed_between(a, b);
  ASSERT_EQ(changed.size(), 2u);
  EXPECT_EQ(changed[0], (render::PixelRect{0, 20, 40, 80}));    // 1 and 2's old place: close, united
  EXPECT_EQ(changed[1], (render::PixelRect{300, 20, 310, 80}));  // 2's new place
}

TEST(PartialResolve, ClusteredRectanglesHoldAllAndDoNotOverlap) {
  using render::PixelRect;
  // Overlapping ones are united, whatever the cost; so are near ones; far ones are kept apart.
  EXPECT_EQ(render::cluster_rects({{0, 0, 100, 100}, {90, 90, 200, 200}}, 4), (std::vector<PixelRect>{{0, 0, 200, 200}}));
  EXPECT_EQ(render::cluster_rects({{0, 0, 10, 10}, {12, 0, 22, 10}}, 4), (std::vector<PixelRect>{{0, 0, 22, 10}}));
  EXPECT_EQ(render::cluster_rects({{0, 0, 100, 100}, {300, 0, 400, 100}}, 4).size(), 2u);
  EXPECT_TRUE(render::cluster_rects({{5, 5, 5, 9}}, 4).empty());  // (empty ones dropped)
  // Many scattered ones: at most the count asked for, none overlapping, every input inside one.
  std::vector<PixelRect> many;
  for (int k = 0; k < 60; ++k) many.push_back({(k * 137) % 900, (k * 71) % 500, (k * 137) % 900 + 20 + k % 7, (k * 71) % 500 + 15});
  for (std::size_t max : {1u, 2u, 4u, 9u}) {
    const std::vector<PixelRect> out = render::cluster_rects(many, max);
    EXPECT_LE(out.size(), max);
    for (std::size_t i = 0; i < out.size(); ++i)
      for (std::size_t j = i + 1; j < out.size(); ++j) EXPECT_TRUE(render::intersect(out[i], out[j]).empty()) << max;
    for (const PixelRect& r : many) {
      bool inside = false;
      for (const PixelRect& o : out) inside = inside || render::intersect(r, o) == r;
      EXPECT_TRUE(inside) << max;
    }
  }
}

// Drawn through several rectangles in a tile — a still body, a trail kept as its last points
// going round it, whose two ends are far apart, a ghost turning, over a grid (blended: a pixel
// drawn through two overlapping rectangles would show it) — the canvas is what a renderer drawing
// it afresh shows, and only the rectangles are resolved, less than the box holding them.
TEST(PartialResolve, SeveralRectanglesInATileShowWhatAFreshDrawingShows) {
  constexpr int w = 320, h = 160;
  auto frame_at = [&](int k) {
    render::FrameDesc f = tile();
    f.width = w;
    f.height = h;
    f.grid = true;
    f.camera.distance = 9.0;
    f.trails.push_back({glm::vec4(0.9f, 0.3f, 0.5f, 1.0f), {}, 4.0f});
    for (int i = k; i < k + 40; ++i) f.trails.back().points.push_back(2.5 * on_circle(0.11 * i));
    f.ghosts.push_back({render::overlay::axis_rotation(2, 0.1 * k), {0.55f, 0.55f, 0.6f}, 0.35f});
    return f;
  };
  const auto state_of = [](const render::FrameDesc& f) {
    render::CanvasState s;
    s.backdrop.width = f.width;
    s.backdrop.height = f.height;
    s.backdrop.tiles.push_back({0, 0, f.width, f.height, f.background, f.camera, f.grid, f.ui_scale, {}, 0});
    s.parts.push_back(render::screen_parts(f, offscreen().renderer().airplane()));
    return s;
  };
  render::Renderer& r = offscreen().renderer();
  int several = 0;
  for (int k = 0; k < 6; ++k) {
    const render::FrameDesc f = frame_at(k);
    r.draw_canvas(w, h, 4, f.background, {{&f, 0, 0}});
    r.end_frame();
    render::Renderer fresh;
    fresh.draw_canvas(w, h, 4, f.background, {{&f, 0, 0}});
    fresh.end_frame();
    EXPECT_EQ(r.read_rgba().rgba, fresh.read_rgba().rgba) << "frame " << k;
    if (k >= 2) {
      const std::vector<render::PixelRect> rects = render::changed_between(state_of(frame_at(k - 1)), state_of(f));
      long long area = 0;
      render::PixelRect box;
      for (const render::PixelRect& c : rects) area += c.area(), box = render::unite(box, c);
      EXPECT_EQ(r.resolved_pixels(), area) << "frame " << k;
      if (rects.size() >= 2) {
        ++several;
        EXPECT_LT(area, box.area()) << "frame " << k;
      }
    }
  }
  EXPECT_GE(several, 2);
}

// Three tiles behind the same moving ghost (the integration race's exact one) have their backdrop
// drawn once and copied (renderer.cpp draw_backdrops). Frame after frame, drawn in part or whole,
// the canvas is what it is with each tile's backdrop drawn on its own — here forced by giving two
// of them each another, invisible ghost (a zero matrix: no triangle has area), so they are no
// longer the same.
TEST(PartialResolve, TilesBehindTheSameGhostShowWhatEachDrawnAloneShows) {
  auto frames = [](int k, bool each_alone) {
    std::vector<render::FrameDesc> f(4, tile());
    for (int i = 0; i < 4; ++i) {
      f[static_cast<std::size_t>(i)].grid = true;  // (blended lines, and the ghost in two passes)
      f[static_cast<std::size_t>(i)].body = render::overlay::axis_rotation(i % 3, 0.05 * k * (i + 1));
    }
    for (int i = 1; i < 4; ++i) {
      render::FrameDesc& t = f[static_cast<std::size_t>(i)];
      t.ghosts.push_back({render::overlay::axis_rotation(2, 0.09 * k), {0.5f, 0.5f, 0.55f}, 0.25f});
      t.trails.push_back({glm::vec4(0.2f, 0.4f, 0.9f, 1.0f), {}, 4.0f});
      for (int p = k; p < k + 8; ++p) t.trails.back().points.push_back(on_circle(0.3 * p + i));
      if (each_alone && i > 1) t.ghosts.push_back({glm::dmat3(0.0), {0.1f * i, 0.0f, 0.0f}, 1.0f});
    }
    return f;
  };
  render::Renderer& r = offscreen().renderer();
  for (int k = 0; k < 6; ++k) {
    const std::vector<render::FrameDesc> shared = frames(k, false), alone = frames(k, true);
    r.draw_canvas(kW, kH, 4, shared[0].background, canvas_of(shared));
    EXPECT_EQ(r.backdrops_copied(), 2) << "frame " << k;  // tiles 2 and 3 from tile 1
    r.end_frame();
    if (k >= 2) {
      EXPECT_LT(r.resolved_pixels(), kW * kH) << "frame " << k;  // drawn in part
    }
    EXPECT_EQ(r.read_rgba().rgba, drawn_afresh(alone)) << "frame " << k;
    EXPECT_EQ(drawn_afresh(shared), drawn_afresh(alone)) << "frame " << k;
  }
}

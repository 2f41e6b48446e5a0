#include "render/screen_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "render/scene_sizes.hpp"
#include "render/view.hpp"

namespace render {
namespace {

using namespace sizes;

constexpr float kMarginPx = 2.0f;  // the rasterizer's rounding, and float error in the projection
constexpr float kNearW = 1e-3f;    // line.vert.glsl's: closer to the eye plane, lines are clipped
constexpr float kSqrt2 = 1.41421356f;

// Accumulates projected points into a box of pixels; any point behind the eye (or not finite)
// makes it the frame.
class ScreenBox {
 public:
  ScreenBox(const View& view, const FrameDesc& f) : view_(view), width_(f.width), height_(f.height) {}

  void whole() { whole_ = true; }

  // A world point and the pixels [lo_px, hi_px] about where it lands.
  void point(glm::vec3 p, glm::vec2 lo_px, glm::vec2 hi_px) {
    const glm::vec4 clip = view_.view_proj * glm::vec4(p, 1.0f);
    if (!(clip.w > kNearW)) {  // (NaN too)
      whole_ = true;
      return;
    }
    const glm::vec2 px = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * view_.viewport;
    if (!std::isfinite(px.x) || !std::isfinite(px.y)) {
      whole_ = true;
      return;
    }
    lo_ = glm::min(lo_, px + lo_px);
    hi_ = glm::max(hi_, px + hi_px);
  }
  void point(glm::vec3 p, float margin_px) { point(p, glm::vec2(-margin_px), glm::vec2(margin_px)); }

  // The cube of half-size `half` about `c`: holds the ball of that radius.
  void cube(glm::vec3 c, float half) {
    for (int k = 0; k < 8; ++k)
      point(c + half * glm::vec3(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1), 0.0f);
  }

  // A mesh carried through the linear map m: inside the hull of its hull points carried so.
  void mesh(const glm::dmat3& m, const Mesh& mesh) {
    const glm::mat3 mf(m);
    for (const glm::vec3& p : mesh.hull_points()) point(mf * p, 0.0f);
  }

  // An arrow from the origin along `dir`, `length` long (renderer.cpp's draw_arrow): inside the
  // hull of two cubes as wide as its head, at its foot and at its tip.
  void arrow(glm::vec3 dir, float length, float radius) {
    if (!(length > 1e-6f)) return;
    const float half = radius * kHeadRadius;
    cube(glm::vec3(0.0f), half);
    cube(glm::normalize(dir) * length, half);
  }

  // An axis letter (overlays.hpp's add_label): strokes in a box letter × 0.72 letter wide, its
  // centre at `offset` pixels from the anchor, the "y" descending to 0.95 of the letter below it.
  // A stroke's quad (line.vert.glsl) reaches half its width beyond the end and to each side: its
  // corners are √2 × that from the end, in x or y.
  void label(glm::vec3 anchor, float letter_px, glm::vec2 offset_px, float stroke_px) {
    // Where the renderer puts it: moved in from the frame's edge (the same function, so one rule).
    offset_px = label_offset_in_frame(view_, anchor, letter_px, offset_px, stroke_px);
    const float cap = 0.5f * kSqrt2 * stroke_px;
    const glm::vec2 grow(0.36f * letter_px + cap, cap);
    point(anchor, offset_px - glm::vec2(grow.x, 0.95f * letter_px + grow.y),
          offset_px + glm::vec2(grow.x, 0.5f * letter_px + grow.y));
  }

  PixelRect rect() const {
    const PixelRect frame{0, 0, width_, height_};
    if (whole_) return frame;
    if (lo_.x > hi_.x || lo_.y > hi_.y) return {};
    // (clamped to just outside the frame before the conversion: far points overflow an int)
    const auto edge = [](float v, int size) { return std::clamp(v, -1.0f, static_cast<float>(size) + 1.0f); };
    const PixelRect r{static_cast<int>(std::floor(edge(lo_.x - kMarginPx, width_))),
                      static_cast<int>(std::floor(edge(lo_.y - kMarginPx, height_))),
                      static_cast<int>(std::ceil(edge(hi_.x + kMarginPx, width_))) + 1,
                      static_cast<int>(std::ceil(edge(hi_.y + kMarginPx, height_))) + 1};
    return intersect(r, frame);
  }

 private:
  const View& view_;
  int width_, height_;
  bool whole_ = false;
  glm::vec2 lo_{std::numeric_limits<float>::max()}, hi_{std::numeric_limits<float>::lowest()};
};

// The kinds of part, in the order draw_canvas draws them (slots sort by kind, then index).
enum Kind : std::uint64_t { kGhost = 1, kBody, kBodyAxis, kWorldAxes, kGimbal, kTrailSegment };

std::uint64_t slot(Kind kind, std::size_t i = 0, std::size_t j = 0) {
  using U = std::uint64_t;
  return (static_cast<U>(kind) << 56) | (static_cast<U>(i) << 32) | static_cast<U>(j);
}

// Packs numbers into a part's `what`.
class What {
 public:
  explicit What(ScreenPart& p) : p_(p) {}
  What& operator<<(double v) {
    p_.what.at(n_++) = v;
    return *this;
  }
  What& operator<<(const glm::dmat3& m) {
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) *this << m[c][r];
    return *this;
  }
  template <int N, class T>
  What& operator<<(const glm::vec<N, T>& v) {
    for (int k = 0; k < N; ++k) *this << static_cast<double>(v[k]);
    return *this;
  }

 private:
  ScreenPart& p_;
  std::size_t n_ = 0;
};

void add_body_parts(std::vector<ScreenPart>& parts, const View& view, const FrameDesc& f, const Mesh& mesh) {
  const float s = drawn_scale(f.ui_scale);
  ScreenBox body(view, f);
  body.mesh(f.body, mesh);
  ScreenPart& b = parts.emplace_back(ScreenPart{slot(kBody), {}, body.rect()});
  What(b) << f.body << static_cast<double>(mesh.serial());
  if (!f.body_axes) return;
  for (int a = 0; a < 3; ++a) {  // an arrow along column a, its letter beside the tip
    const glm::vec3 column(f.body[a]);
    const float length = glm::length(column);
    ScreenBox axis(view, f);
    axis.arrow(column, kBodyAxisScale * length, kBodyAxisRadius);
    if (length >= 1e-6f)
      axis.label(column * kBodyAxisScale, kBodyLabelPx * s, kBodyLabelOffsetPx * s, kLabelStrokePx * s);
    ScreenPart& p = parts.emplace_back(ScreenPart{slot(kBodyAxis, static_cast<std::size_t>(a)), {}, axis.rect()});
    What(p) << f.body[a];
  }
}

void add_trail_parts(std::vector<ScreenPart>& parts, const View& view, const FrameDesc& f) {
  const float s = drawn_scale(f.ui_scale);
  for (std::size_t t = 0; t < f.trails.size(); ++t) {
    const Trail& trail = f.trails[t];
    // Quads (line.vert.glsl) extended half the width beyond each end and to each side: corners up
    // to √2 × half the width from the end, in x or y.
    const float cap = 0.5f * kSqrt2 * trail.width_px * s;
    for (std::size_t k = 0; k + 1 < trail.points.size(); ++k) {
      ScreenBox seg(view, f);
      seg.point(glm::vec3(trail.points[k]), cap);
      seg.point(glm::vec3(trail.points[k + 1]), cap);
      ScreenPart& p = parts.emplace_back(ScreenPart{slot(kTrailSegment, t, k), {}, seg.rect()});
      What(p) << trail.points[k] << trail.points[k + 1] << trail.color << static_cast<double>(trail.width_px);
    }
  }
}

}  // namespace

PixelRect unite(const PixelRect& a, const PixelRect& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

PixelRect intersect(const PixelRect& a, const PixelRect& b) {
  const PixelRect r{std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
  return r.empty() ? PixelRect{} : r;
}

// What draw_backdrop and draw_foreground (renderer.cpp) draw, part by part. (The grid depends on
// the still state only: not a part.)
std::vector<ScreenPart> screen_parts(const FrameDesc& f, const Mesh& mesh) {
  const View view = make_view(f);
  std::vector<ScreenPart> parts;
  for (std::size_t g = 0; g < f.ghosts.size(); ++g) {
    const Ghost& ghost = f.ghosts[g];
    ScreenBox b(view, f);
    b.mesh(ghost.body, mesh);
    ScreenPart& p = parts.emplace_back(ScreenPart{slot(kGhost, g), {}, b.rect()});
    What(p) << ghost.body << ghost.color << static_cast<double>(ghost.alpha) << static_cast<double>(mesh.serial());
  }
  add_body_parts(parts, view, f, mesh);
  if (f.world_axes) {  // on the unit axes, letters beside the tips: nothing but the still state
    const float s = drawn_scale(f.ui_scale);
    ScreenBox b(view, f);
    for (int a = 0; a < 3; ++a) {
      glm::vec3 e(0.0f);
      e[a] = 1.0f;
      b.arrow(e, kWorldAxisLength, kWorldAxisRadius);
      b.label(e * kWorldAxisLength, kWorldLabelPx * s, kWorldLabelOffsetPx * s, kLabelStrokePx * s);
    }
    parts.push_back(ScreenPart{slot(kWorldAxes), {}, b.rect()});
  }
  if (f.gimbal) {  // rings about the origin, a knob on each
    ScreenBox b(view, f);
    static_assert(kRingRadius[0] >= kRingRadius[1] && kRingRadius[0] >= kRingRadius[2], "the outer ring first");
    b.cube(glm::vec3(0.0f), static_cast<float>(kRingRadius[0]) * (1.0f + kRingTube) + kKnobRadius);
    ScreenPart& p = parts.emplace_back(ScreenPart{slot(kGimbal), {}, b.rect()});
    const GimbalRings& g = *f.gimbal;
    What(p) << static_cast<double>(g.axes[0]) << static_cast<double>(g.axes[1]) << static_cast<double>(g.axes[2])
            << (g.intrinsic ? 1.0 : 0.0) << g.angles_rad[0] << g.angles_rad[1] << g.angles_rad[2]
            << (g.locked ? 1.0 : 0.0);
  }
  add_trail_parts(parts, view, f);
  return parts;  // (appended in slot order)
}

bool is_trail_segment(std::uint64_t s) { return (s >> 56) == kTrailSegment; }
std::uint64_t trail_of(std::uint64_t s) { return (s >> 32) & 0xFFFFFFu; }

PixelRect bounds_of(const std::vector<ScreenPart>& parts) {
  PixelRect r;
  for (const ScreenPart& p : parts) r = unite(r, p.rect);
  return r;
}

}  // namespace render

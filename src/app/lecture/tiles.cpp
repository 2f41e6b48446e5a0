// Helpers shared by the views' tiles: the common starting frame and the small-multiples layout.
#include <algorithm>
#include <array>

#include "app/app.hpp"
#include "app/lecture/rotation_between.hpp"
#include "app/lecture/view.hpp"
#include "render/mesh_loader.hpp"
#include "render/scene_sizes.hpp"
#include "render/view.hpp"

namespace app::lecture {

void View::state(nlohmann::json& /*out*/) const {}

bool View::key(AppState& st, int key, bool shift) {
  for (const KeyBinding& b : bindings())
    for (const int k : b.keys)
      if (k == key) {
        b.run(st, shift);
        return true;
      }
  return false;
}

render::FrameDesc tile_frame(const AppState& st, int width, int height) {
  render::FrameDesc f = make_frame(st);
  f.body = glm::dmat3(1.0);
  f.width = std::max(width, 1);
  f.height = std::max(height, 1);
  f.ui_scale = st.ui_scale * st.content_scale;
  f.grid = false;
  f.world_axes = false;
  f.body_axes = true;
  f.gimbal.reset();
  f.trails.clear();
  f.ghosts.clear();
  // A tile is a fraction of the view: move the camera in so the airplane keeps a readable size.
  f.camera.distance = std::min(f.camera.distance, 5.2);
  return f;
}

double fit_distance(const render::FrameDesc& f, const std::vector<glm::dvec3>& points, double margin_px,
                    double top_margin_px) {
  // (margins capped to a share of the frame: on a small tile nothing would fit, and the distance grow without end)
  margin_px = std::min(margin_px, 0.25 * std::min(f.width, f.height));
  const double top = std::min(top_margin_px < 0.0 ? margin_px : top_margin_px, 0.35 * f.height);
  ViewProjection vp;
  vp.camera = f.camera;
  vp.width = f.width;
  vp.height = f.height;
  const auto fits = [&](double d) {
    vp.camera.distance = d;
    for (const glm::dvec3& p : points) {
      const glm::dvec2 q = vp.project(p);
      if (q.x < margin_px || q.x > f.width - margin_px || q.y < top || q.y > f.height - margin_px) return false;
    }
    return true;
  };
  // Bisection between a distance that fits (far enough) and one that does not (inside the points).
  double lo = 1.0, hi = 4.0;
  for (const glm::dvec3& p : points) lo = std::max(lo, glm::length(p) * 1.01);
  hi = std::max(hi, lo);
  for (int i = 0; i < 40 && !fits(hi); ++i) hi *= 1.5;
  if (fits(lo)) return lo;
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (lo + hi);
    (fits(mid) ? hi : lo) = mid;
  }
  return hi;
}

std::vector<PxRect> axis_label_rects(const render::FrameDesc& f) {
  ViewProjection vp;
  vp.camera = f.camera;
  vp.width = f.width;
  vp.height = f.height;
  using namespace render::sizes;
  const double s = drawn_scale(f.ui_scale);
  std::vector<PxRect> out;
  // add_label: strokes in a box 0.72 size wide, size tall (the 'y' descends 0.45 size further),
  // centred offset px (y up) from the tip, drawn 2.4 px wide.
  // The letter where the renderer puts it: moved in from the frame's edge (render::label_offset_in_frame).
  const render::View view = render::make_view(f);
  const auto add = [&](const glm::dvec3& tip, double size, glm::dvec2 asked, bool descender) {
    const glm::vec2 offset = render::label_offset_in_frame(view, glm::vec3(tip), static_cast<float>(size * s),
                                                           glm::vec2(asked * s), static_cast<float>(kLabelStrokePx * s));
    const glm::dvec2 c = vp.project(tip) + glm::dvec2(offset.x, -offset.y);
    const double half_stroke = 0.5 * kLabelStrokePx * s;
    const double hw = 0.36 * size * s + half_stroke + 1.0, top = 0.5 * size * s + half_stroke + 1.0;
    const double bottom = top + (descender ? 0.45 * size * s : 0.0);
    out.push_back({static_cast<float>(c.x - hw), static_cast<float>(c.y - top), static_cast<float>(c.x + hw),
                   static_cast<float>(c.y + bottom)});
  };
  if (f.body_axes)
    for (int a = 0; a < 3; ++a)
      if (glm::length(f.body[a]) >= 1e-6)
        add(f.body[a] * double{kBodyAxisScale}, kBodyLabelPx, glm::dvec2(kBodyLabelOffsetPx), a == 1);  // 'y' descends
  if (f.world_axes)
    for (int a = 0; a < 3; ++a) {
      glm::dvec3 e(0.0);
      e[a] = kWorldAxisLength;
      add(e, kWorldLabelPx, glm::dvec2(kWorldLabelOffsetPx), false);
    }
  return out;
}

PxRect body_rect(const render::FrameDesc& f) {
  static const std::array<glm::dvec3, 2> box = [] {  // the built-in airplane's extent (what the views draw)
    glm::dvec3 lo(1e9), hi(-1e9);
    for (const render::Vertex& v : render::builtin_airplane().vertices) {
      lo = glm::min(lo, glm::dvec3(v.position));
      hi = glm::max(hi, glm::dvec3(v.position));
    }
    return std::array<glm::dvec3, 2>{lo, hi};
  }();
  ViewProjection vp;
  vp.camera = f.camera;
  vp.width = f.width;
  vp.height = f.height;
  PxRect r{1e9f, 1e9f, -1e9f, -1e9f};
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 corner(box[c & 1].x, box[(c >> 1) & 1].y, box[(c >> 2) & 1].z);
    const glm::dvec2 p = vp.project(f.body * corner);
    r = {std::min(r.x0, static_cast<float>(p.x)), std::min(r.y0, static_cast<float>(p.y)),
         std::max(r.x1, static_cast<float>(p.x)), std::max(r.y1, static_cast<float>(p.y))};
  }
  return r;
}

void lay_out(std::vector<Tile>& tiles, int width, int height) {
  const int n = static_cast<int>(tiles.size());
  if (n == 0) return;
  const int cols = n == 1 ? 1 : 2;
  const int rows = (n + cols - 1) / cols;
  const int tw = std::max(width / cols, 1), th = std::max(height / rows, 1);
  for (int i = 0; i < n; ++i) {
    Tile& t = tiles[static_cast<std::size_t>(i)];
    const int c = i % cols, r = i / cols;
    t.x = c * tw;
    t.y = r * th;
    // The last column and row take the remainder: the tiles cover the view exactly (no clear).
    t.frame.width = c == cols - 1 ? width - t.x : tw;
    t.frame.height = r == rows - 1 ? height - t.y : th;
  }
}

}  // namespace app::lecture

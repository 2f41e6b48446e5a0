// Helpers shared by the views' tiles: the common starting frame and the small-multiples layout.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>

#include "app/app.hpp"
#include "app/lecture/rotation_between.hpp"
#include "app/lecture/view.hpp"
#include "render/mesh.hpp"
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
  // A tile is a fraction of the view: move the camera in so the airplane keeps a readable size
  // (a tile with Tile::fit gets the distance fitted to its picture instead).
  f.camera.distance = std::min(f.camera.distance, 5.2);
  return f;
}

void add_any_pose_fit(std::vector<FitPoint>& out, double radius, float ui_scale) {
  // (the 98 directions through a 5 × 5 × 5 grid's surface: no silhouette point more than ~13° from one)
  for (int i = 0; i < 125; ++i) {
    const glm::ivec3 g(i % 5 - 2, (i / 5) % 5 - 2, i / 25 - 2);
    if (std::max({std::abs(g.x), std::abs(g.y), std::abs(g.z)}) == 2)
      out.push_back({glm::normalize(glm::dvec3(g)) * radius, 4.0 * render::sizes::drawn_scale(ui_scale), true});
  }
}

namespace {

// The camera's axes for a frame (render::make_view: an orbit about the origin, +z up); they do not
// depend on the distance, only the eye's place along `back` does.
struct CameraAxes {
  glm::dvec3 back, right, up;  // back: from the origin towards the eye
  double tan_half = 0, aspect = 1;
};

CameraAxes camera_axes(const render::FrameDesc& f) {
  constexpr double kPi = 3.14159265358979323846;
  const double pitch = std::clamp(f.camera.pitch_deg, -89.9, 89.9) * kPi / 180.0, yaw = f.camera.yaw_deg * kPi / 180.0;
  CameraAxes c;
  c.back = glm::dvec3(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
  c.right = glm::normalize(glm::cross(-c.back, glm::dvec3(0, 0, 1)));
  c.up = glm::cross(c.right, -c.back);
  c.tan_half = std::tan(std::clamp(f.camera.fov_deg, 1.0, 170.0) * kPi / 360.0);
  c.aspect = static_cast<double>(std::max(f.width, 1)) / std::max(f.height, 1);
  return c;
}

// The airplane's outline points (render::bounding_points: their hull holds every vertex), and a few of
// them — the farthest in 26 directions — for fitting, where hundreds per body and pose would cost.
const std::vector<glm::dvec3>& airplane_points() {
  static const std::vector<glm::dvec3> points = [] {
    std::vector<glm::dvec3> out;
    for (const glm::vec3& p : render::bounding_points(render::builtin_airplane().vertices)) out.emplace_back(p);
    return out;
  }();
  return points;
}

const std::vector<glm::dvec3>& airplane_extremes() {
  static const std::vector<glm::dvec3> points = [] {
    std::vector<glm::dvec3> out;
    for (int i = 0; i < 27; ++i) {
      const glm::dvec3 d(i % 3 - 1, (i / 3) % 3 - 1, i / 9 - 1);
      if (i == 13) continue;  // (0, 0, 0)
      const auto far = std::max_element(airplane_points().begin(), airplane_points().end(),
                                         [&](const glm::dvec3& a, const glm::dvec3& b) { return glm::dot(a, d) < glm::dot(b, d); });
      if (std::find(out.begin(), out.end(), *far) == out.end()) out.push_back(*far);
    }
    return out;
  }();
  return points;
}

}  // namespace

namespace {

// A fit point seen from the frame's camera axes: its offsets right, up and towards the eye, and the
// room it needs on each side in normalized device units (a half-size each way is 1).
struct SeenPoint {
  double x, y, along, left, right, top, bottom;
};

std::vector<SeenPoint> seen_points(const render::FrameDesc& f, const CameraAxes& c, const std::vector<FitPoint>& points) {
  using namespace render::sizes;
  const double w = std::max(f.width, 1), h = std::max(f.height, 1), s = drawn_scale(f.ui_scale);
  // An axis letter's reach from its tip (add_label: its centre kBodyLabelOffsetPx right of and above
  // the tip, 0.72 × its size wide, the 'y' descending 0.45 × it below the baseline), with its stroke.
  const double right = (kBodyLabelOffsetPx.x + 0.36 * kBodyLabelPx + kLabelStrokePx) * s,
               up = (kBodyLabelOffsetPx.y + 0.5 * kBodyLabelPx + kLabelStrokePx) * s,
               down = std::max(0.95 * kBodyLabelPx - kBodyLabelOffsetPx.y + kLabelStrokePx, 0.0) * s;
  // (margins capped at a quarter of the frame: on a small tile the distance must not grow without end)
  const auto ndc = [](double px, double size) { return std::min(2.0 * px / size, 0.5); };
  std::vector<SeenPoint> out;
  out.reserve(points.size());
  for (const FitPoint& p : points) {
    const double m = p.margin_px, l = p.letter ? 1.0 : 0.0;
    out.push_back({glm::dot(p.p, c.right), glm::dot(p.p, c.up), glm::dot(p.p, c.back), ndc(m, w), ndc(m + l * right, w),
                   ndc(m + l * up, h), ndc(m + l * down, h)});
  }
  return out;
}

// Where the points reach across the frame (normalized device units, shift 0) with their margins.
struct Reach {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
};

Reach reach(const std::vector<SeenPoint>& pts, const CameraAxes& c, double d) {
  Reach r;
  for (const SeenPoint& p : pts) {
    const double z = std::max(d - p.along, 1e-6);
    const double x = p.x / (z * c.tan_half * c.aspect), y = p.y / (z * c.tan_half);
    r.x0 = std::min(r.x0, x - p.left);
    r.x1 = std::max(r.x1, x + p.right);
    r.y0 = std::min(r.y0, y - p.bottom);
    r.y1 = std::max(r.y1, y + p.top);
  }
  return r;
}

}  // namespace

render::Camera fit_camera(const render::FrameDesc& f, const std::vector<FitPoint>& points, double zoom) {
  render::Camera cam = f.camera;
  if (points.empty()) return cam;
  const CameraAxes c = camera_axes(f);
  const std::vector<SeenPoint> pts = seen_points(f, c, points);
  // The nearest distance at which what the points reach, centred by the lens shift, is no wider and
  // no taller than the frame (2 in normalized units): the reach shrinks as the camera backs away,
  // so bisection finds it. Never nearer than twice the farthest point's distance from the origin:
  // nearer, the perspective would swell the near wing (and the airplane's few outline points used
  // here would no longer bound its silhouette).
  double lo = 1.0;
  for (const FitPoint& p : points) lo = std::max(lo, glm::length(p.p) * 2.0);
  const auto fits = [&](double d) {
    const Reach r = reach(pts, c, d);
    return r.x1 - r.x0 <= 2.0 && r.y1 - r.y0 <= 2.0;
  };
  double hi = std::max(lo, 4.0);
  for (int i = 0; i < 40 && !fits(hi); ++i) hi *= 1.5;
  if (!fits(lo))
    for (int i = 0; i < 24; ++i) {
      const double mid = 0.5 * (lo + hi);
      (fits(mid) ? hi : lo) = mid;
    }
  else
    hi = lo;
  cam.distance = std::max(hi * zoom, 1.5);
  const Reach r = reach(pts, c, cam.distance);
  cam.shift = glm::dvec2(-0.5 * (r.x0 + r.x1), -0.5 * (r.y0 + r.y1));
  return cam;
}

void add_body_fit(std::vector<FitPoint>& out, const glm::dmat3& b, bool axes, float ui_scale) {
  using namespace render::sizes;
  const double s = drawn_scale(ui_scale);
  for (const glm::dvec3& p : airplane_extremes()) out.push_back({b * p, 6.0 * s});  // (the outline between them bulges a little)
  if (!axes) return;
  for (int a = 0; a < 3; ++a)  // (the arrow's head and a pixel or two, and its letter)
    if (glm::length(b[a]) >= 1e-6) out.push_back({b[a] * double{kBodyAxisScale}, 4.0 * s, true});
}

void add_frame_fit(std::vector<FitPoint>& out, const render::FrameDesc& f) {
  add_body_fit(out, f.body, f.body_axes, f.ui_scale);
  for (const render::Ghost& g : f.ghosts) add_body_fit(out, g.body, false, f.ui_scale);
  const double s = render::sizes::drawn_scale(f.ui_scale);
  for (const render::Trail& t : f.trails)
    for (const glm::dvec3& p : t.points) out.push_back({p, (0.5 * t.width_px + 4.0) * s});
  if (f.gimbal) add_any_pose_fit(out, render::sizes::kRingRadius[0], f.ui_scale);  // the rings lie on the outer ring's sphere
}

std::uint64_t new_fit_generation() {
  static std::atomic<std::uint64_t> next{1};
  return next++;
}

double zoom_factor(const AppState& st) {
  return std::clamp(st.scene.camera.distance / scene::Camera{}.distance, 0.25, 6.0);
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
  ViewProjection vp;
  vp.camera = f.camera;
  vp.width = f.width;
  vp.height = f.height;
  PxRect r{1e9f, 1e9f, -1e9f, -1e9f};
  for (const glm::dvec3& corner : airplane_points()) {  // (the hull's points: the silhouette's box, not the mesh box's)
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

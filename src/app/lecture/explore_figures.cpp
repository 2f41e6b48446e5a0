// The lecture's explore steps each with a figure of their own, drawn into Explore's one frame:
// the slide's claim in 3D, not only in the panel (drawn in lecture mode only, so a screenshot of
// Explore outside the lecture stays the frame `orientlab render` draws for its scene).
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "app/lecture/explore.hpp"
#include "app/lecture/host.hpp"
#include "app/panel_widgets.hpp"
#include "orient/axis_angle.hpp"
#include "orient/interpolate.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"
#include "render/scene_sizes.hpp"

namespace app::lecture {
namespace {

constexpr glm::vec4 kAxisColor{0.55f, 0.20f, 0.70f, 1.0f};    // r (the v-to-w view's purple)
constexpr glm::vec4 kVectorColor{0.92f, 0.47f, 0.0f, 1.0f};   // the quaternion's vector part v
constexpr glm::vec3 kStartGhost{0.55f, 0.55f, 0.60f};          // where the rotation started: the identity
constexpr double kArrow = 2.4;                                  // r and v drawn this long per unit (out of the fuselage)

// The arc `p` sweeps turning by `angle` about r (the slide's θ).
std::vector<glm::dvec3> angle_arc(const glm::dvec3& r, double angle, const glm::dvec3& p) {
  std::vector<glm::dvec3> out;
  for (int k = 0; k <= 48; ++k) {
    const auto q = orient::quat_from_axis_angle(orient::AxisAngle<double>{r, angle * k / 48.0});
    out.push_back(orient::rotate(q, orient::Vec3<double>(p)));
  }
  return out;
}

// The same from a point `radius` from r, square to it.
std::vector<glm::dvec3> angle_arc(const glm::dvec3& r, double angle, double radius) {
  const glm::dvec3 e = std::abs(r.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  return angle_arc(r, angle, radius * glm::normalize(glm::cross(r, e)));
}

glm::dmat3 matrix(const orient::Quat<double>& q) { return glm::dmat3(orient::matrix_from_quat(q)); }

void start_ghost(render::FrameDesc& f) { f.ghosts.push_back({glm::dmat3(1.0), kStartGhost, 0.22f}); }

// Example: the quarter turn played from the start's ghost — kTurnSeconds at constant speed (SLERP
// from the identity to q), held kHoldSeconds at q, again; a drag holds it at q (the arcball turns q).
constexpr double kTurnSeconds = 2.0, kHoldSeconds = 1.5;

double quarter_turn_share(const AppState& st) {
  const ViewHost* h = host_if_any(st);
  if (h == nullptr || st.arcball.dragging()) return 1.0;
  const double t = std::fmod(std::max(st.time - h->lecture.opened_at, 0.0), kTurnSeconds + kHoldSeconds);
  return std::min(t / kTurnSeconds, 1.0);
}


// A board step's narrower tile: the camera moved in or out (as a tile's is fitted) to keep `bodies`
// with their axis tips and the world axes' tips, each with its letter, in sight — about the origin,
// with no lens shift (each point's mirror image is fitted too): the grid and the world axes'
// origin stay where Explore draws them.
void fit_camera(render::FrameDesc& f, const std::vector<glm::dmat3>& bodies) {
  std::vector<FitPoint> points;
  for (const glm::dmat3& b : bodies) add_body_fit(points, b, true, f.ui_scale);
  const double margin = 4.0 * render::sizes::drawn_scale(f.ui_scale);
  for (int a = 0; a < 3; ++a)
    points.push_back({glm::dvec3(a == 0, a == 1, a == 2) * double{render::sizes::kWorldAxisLength}, margin, true});
  for (std::size_t i = 0, n = points.size(); i < n; ++i) points.push_back({-points[i].p, points[i].margin_px, points[i].letter});
  f.camera.distance = app::lecture::fit_camera(f, points).distance;
}


// The body s of the way from the identity to q, the nose's whole path faint and the part travelled
// bright, seen from above (looking down z, tilted a little towards −y): the nose's move from x to y
// lies almost square to the line of sight, not foreshortened.
void quarter_turn_figure(const AppState& st, const orient::Quat<double>& q, render::FrameDesc& f) {
  const orient::Quat<double> identity{1, 0, 0, 0};
  const double s = quarter_turn_share(st);
  start_ghost(f);
  f.body = matrix(orient::slerp(identity, q, s));
  const glm::dvec3 nose(1.25, 0, 0);
  render::Trail whole{glm::vec4(glm::vec3(kAxisColor), 0.3f), {}, 4.0f}, done{kAxisColor, {}, 6.0f};
  for (int k = 0; k <= 48; ++k) {
    whole.points.push_back(matrix(orient::slerp(identity, q, k / 48.0)) * nose);
    done.points.push_back(matrix(orient::slerp(identity, q, s * k / 48.0)) * nose);
  }
  f.trails.push_back(std::move(whole));
  f.trails.push_back(std::move(done));
  f.camera.yaw_deg = -100.0;
  f.camera.pitch_deg = 68.0;
  fit_camera(f, {glm::dmat3(1.0), matrix(q)});  // (the start and the end, the world axes: in sight all the way)
}

// Operations: the airplane at (q₁ + q₂)/‖q₁ + q₂‖, the ghosts of q₁ and q₂ (the board's colours).
void operations_figure(const AppState& st, render::FrameDesc& f) {
  const Operations o = operations(st);
  f.body = matrix(o.unit);
  f.ghosts.push_back({matrix(o.q1), glm::vec3(kOperandColor[0]), 0.45f});
  f.ghosts.push_back({matrix(o.q2), glm::vec3(kOperandColor[1]), 0.45f});
  fit_camera(f, {matrix(o.q1), matrix(o.q2), f.body});
}

// Normalization: the stored q, unit or not, through v' = q v q* (the conjugate, as the slide's
// formula q v q⁻¹ reads for a unit q) — every length scaled by ‖q‖² (the world axes beside it keep
// their length).
void normalization_figure(const AppState& st, render::FrameDesc& f) {
  f.body = sandwich_matrix(st.rep.quat());
  fit_camera(f, {f.body, matrix(st.rep.rotation())});
}

}  // namespace

glm::dmat3 sandwich_matrix(const orient::Quat<double>& q) {
  glm::dmat3 m(0.0);
  for (int i = 0; i < 3; ++i) {
    orient::Quat<double> e{0, 0, 0, 0};  // the basis vector e_i as a pure quaternion (0, e_i)
    (i == 0 ? e.x : i == 1 ? e.y : e.z) = 1.0;
    const orient::Quat<double> v = orient::hamilton(orient::hamilton(q, e), orient::conjugate(q));
    m[i] = glm::dvec3(v.x, v.y, v.z);
  }
  return m;
}

void normalize_stored_quaternion(AppState& st) {
  orient::Quat<double>& q = st.rep.quat();
  if (orient::norm(q) > 0.0) q = orient::normalized(q);  // q̂ = q / ‖q‖
}

bool has_board(Figure f) {
  return f == Figure::criteria || f == Figure::operations || f == Figure::normalization || f == Figure::vector_part;
}

Operations operations(const AppState& st) {
  Operations o;
  o.q1 = orient::quat_from_axis_angle(orient::AxisAngle<double>{{1, 0, 0}, std::acos(0.5)});  // 60° about x
  o.q2 = st.rep.rotation();
  o.sum = o.q1 + o.q2;  // the slide's (w₁ + w₂, x₁ + x₂, y₁ + y₂, z₁ + z₂)
  o.half = kOperationsScale * o.sum;  // a(w, x, y, z) = (aw, ax, ay, az)
  // (q₁ = −q₂ sums to zero: no direction to normalize, the airplane stays at q₂)
  o.unit = orient::norm(o.sum) > 1e-9 ? orient::normalized(o.sum) : o.q2;
  return o;
}

void caption_quarter_turn(const AppState& st, Tile& t) {
  const orient::Quat<double> q = st.rep.rotation(), now = orient::slerp({1, 0, 0, 0}, q, quarter_turn_share(st));
  const double phi = orient::axis_angle_from_quat(now).angle * 180.0 / 3.14159265358979323846;
  const double total = orient::axis_angle_from_quat(q).angle * 180.0 / 3.14159265358979323846;
  const auto zero = [](double v) { return std::abs(v) < 5e-3 ? 0.0 : v; };  // (no "-0.00")
  t.label = "q(φ) = (cos\u00a0φ/2, sin\u00a0φ/2\u00a0r)";
  char buf[160];
  ui::format(buf, sizeof buf, "φ\u00a0=\u00a0%.0f° of %.0f°:  q\u00a0=\u00a0(%.2f,\u00a0%.2f,\u00a0%.2f,\u00a0%.2f)%s", phi, total,
             zero(now.w), zero(now.x), zero(now.y), zero(now.z),
             std::abs(phi - 90.0) < 0.5 && std::abs(q.z - std::sqrt(0.5)) < 1e-9 ? "\u00a0=\u00a0(√2/2,\u00a00,\u00a00,\u00a0√2/2)" : "");
  t.note = buf;
  t.color = kAxisColor;
}

Figure slide_figure(const AppState& st) {
  const ViewHost* h = host_if_any(st);
  if (h == nullptr || !h->lecture.on) return Figure::none;
  return slides()[static_cast<std::size_t>(h->lecture.slide)].figure;
}

void add_slide_figure(const AppState& st, render::FrameDesc& f) {
  const orient::Quat<double> q = st.rep.rotation();
  const orient::AxisAngle<double> aa = orient::axis_angle_from_quat(q);
  const glm::dvec3 r = aa.axis;
  switch (slide_figure(st)) {
    case Figure::none:
      break;
    case Figure::basis:
      start_ghost(f);  // R's columns u, v, w: where the world's x, y, z (the ghost's axes) went
      break;
    case Figure::axis_angle:
      start_ghost(f);  // from the start, θ about r
      f.trails.push_back({kAxisColor, {-kArrow * r, kArrow * r}, 5.0f});
      f.trails.push_back({kAxisColor, angle_arc(r, aa.angle, 0.9), 4.0f});
      break;
    case Figure::vector_part:
      // q = (w, v): the vector part as an arrow from the centre (w = cos θ/2 is its scalar partner).
      f.trails.push_back({kVectorColor, {glm::dvec3(0.0), kArrow * glm::dvec3(q.x, q.y, q.z)}, 9.0f});
      fit_camera(f, {f.body});
      break;
    case Figure::normalization:
      normalization_figure(st, f);
      // q̂ = (cos θ/2, sin θ/2 r): v lies along r, shorter by sin θ/2; the half angle's arc beside θ's.
      f.trails.push_back({glm::vec4(glm::vec3(kAxisColor), 0.55f), {glm::dvec3(0.0), kArrow * r}, 3.0f});
      f.trails.push_back({kVectorColor, {glm::dvec3(0.0), kArrow * std::sin(aa.angle / 2) * r}, 8.0f});
      f.trails.push_back({kVectorColor, angle_arc(r, aa.angle / 2, 0.6), 4.0f});
      break;
    case Figure::quarter_turn:
      quarter_turn_figure(st, q, f);  // the nose from world x to world y
      break;
    case Figure::criteria:  // one orientation, large in its tile, beside the criteria
      fit_camera(f, {f.body});
      break;
    case Figure::operations:
      operations_figure(st, f);
      break;
  }
}

}  // namespace app::lecture

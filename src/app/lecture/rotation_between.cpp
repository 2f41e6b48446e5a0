// The rotation taking v to w: r = v × w, θ = arccos(v · w), drawn and applied; both tips draggable.
#include "app/lecture/rotation_between.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "app/lecture/host.hpp"
#include "app/panel_widgets.hpp"
#include "orient/axis_angle.hpp"
#include "orient/convert.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"
#include "orient/rotation_between.hpp"

namespace app::lecture {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr glm::vec4 kV{0.15f, 0.55f, 0.20f, 1.0f}, kW{0.85f, 0.33f, 0.10f, 1.0f}, kR{0.55f, 0.20f, 0.70f, 1.0f};

// The renderer's camera basis (render/view.cpp make_view): forward to the origin, right, up.
struct Basis {
  glm::dvec3 eye, forward, right, up;
  double tan_half, aspect;
};

Basis basis(const ViewProjection& vp) {
  Basis b;
  b.eye = vp.eye();
  b.forward = glm::normalize(-b.eye);
  b.right = glm::normalize(glm::cross(b.forward, glm::dvec3(0, 0, 1)));
  b.up = glm::cross(b.right, b.forward);
  b.tan_half = std::tan(std::clamp(vp.camera.fov_deg, 1.0, 170.0) * kPi / 360.0);
  b.aspect = static_cast<double>(vp.width) / std::max(vp.height, 1);
  return b;
}

// A small ring around a tip, facing the camera: the handle to grab.
std::vector<glm::dvec3> handle_ring(const glm::dvec3& tip, const glm::dvec3& eye, double radius) {
  const glm::dvec3 n = glm::normalize(eye - tip);
  const glm::dvec3 a = glm::normalize(glm::cross(n, std::abs(n.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0)));
  const glm::dvec3 b = glm::cross(n, a);
  std::vector<glm::dvec3> ring;
  for (int i = 0; i <= 24; ++i) {
    const double t = 2 * kPi * i / 24.0;
    ring.push_back(tip + radius * (std::cos(t) * a + std::sin(t) * b));
  }
  return ring;
}

bool on_far_side(const glm::dvec3& p, const glm::dvec3& eye) { return glm::dot(p, eye) < glm::dot(p, p); }

void vec_row(const char* name, const glm::dvec3& u, bool dragged = false) {
  ui::text("%s = (%+.3f, %+.3f, %+.3f)%s", name, ui::shown(u.x, 3), ui::shown(u.y, 3), ui::shown(u.z, 3),
           dragged ? "  ← drag" : "");
}

}  // namespace

glm::dvec3 ViewProjection::eye() const {
  const double pitch = std::clamp(camera.pitch_deg, -89.9, 89.9) * kPi / 180.0;
  const double yaw = camera.yaw_deg * kPi / 180.0;
  return std::max(camera.distance, 1e-3) *
         glm::dvec3(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
}

glm::dvec2 ViewProjection::project(const glm::dvec3& p) const {
  const Basis b = basis(*this);
  const glm::dvec3 d = p - b.eye;
  const double z = std::max(glm::dot(d, b.forward), 1e-9);
  const double nx = glm::dot(d, b.right) / (z * b.tan_half * b.aspect) + camera.shift.x,
               ny = glm::dot(d, b.up) / (z * b.tan_half) + camera.shift.y;  // (render::Camera::shift)
  return {(nx + 1.0) * 0.5 * width, (1.0 - ny) * 0.5 * height};
}

glm::dvec3 ViewProjection::on_sphere(glm::dvec2 px, double radius, bool back) const {
  const Basis b = basis(*this);
  const double nx = 2.0 * px.x / width - 1.0 - camera.shift.x, ny = 1.0 - 2.0 * px.y / height - camera.shift.y;
  const glm::dvec3 dir = glm::normalize(b.forward + nx * b.tan_half * b.aspect * b.right + ny * b.tan_half * b.up);
  // |eye + s dir|² = radius²: s² + 2 s (eye·dir) + |eye|² − radius² = 0.
  const double half_b = glm::dot(b.eye, dir), c = glm::dot(b.eye, b.eye) - radius * radius;
  const double disc = half_b * half_b - c;
  if (disc < 0) {  // a miss: the silhouette point (eye ray tangent: p · eye = r²) towards the cursor
    const glm::dvec3 e = glm::normalize(b.eye), closest = b.eye - half_b * dir;
    const glm::dvec3 u = glm::normalize(closest - glm::dot(closest, e) * e);
    const double a = radius * radius / glm::length(b.eye);
    return a * e + std::sqrt(std::max(radius * radius - a * a, 0.0)) * u;
  }
  const double s = -half_b + (back ? 1.0 : -1.0) * std::sqrt(disc);
  return b.eye + s * dir;
}

glm::dvec3 VToW::default_v() { return glm::normalize(glm::dvec3(-0.48, -0.70, 0.53)); }
glm::dvec3 VToW::default_w() { return glm::normalize(glm::dvec3(0.85, 0.06, 0.53)); }

orient::Quat<double> default_v_to_w() { return orient::quat_from_axis_angle(VToW{}.rotation()); }

orient::AxisAngle<double> VToW::rotation() const {
  return orient::rotation_between(orient::Vec3<double>(v), orient::Vec3<double>(w));
}

int VToW::pick(const ViewProjection& vp, glm::dvec2 px) const {
  const double dv = glm::length(vp.project(kTip * v) - px), dw = glm::length(vp.project(kTip * w) - px);
  return dw <= dv ? 1 : 0;
}

void VToW::drag(int which, const ViewProjection& vp, glm::dvec2 px) {
  const glm::dvec3& u = which == 0 ? v : w;
  set(which, vp.on_sphere(px, kTip, on_far_side(kTip * u, vp.eye())));
}

void VToW::set(int which, const glm::dvec3& u) {
  const double n = glm::length(u);
  if (!(n > 1e-6) || !std::isfinite(n)) return;
  (which == 0 ? v : w) = u / n;
}

ViewProjection RotationBetweenView::projection(const AppState& st) const {
  // The tile as drawn: below its caption strip, above lecture mode's caption band.
  const std::vector<Tile> drawn = view_tiles(st);
  const render::FrameDesc f = drawn.empty() ? tile_frame(st, st.layout.view_width, tiles_height(st)) : drawn.front().frame;
  ViewProjection vp;
  vp.camera = f.camera;
  vp.camera.distance = st.model.scene().camera.distance;  // as tiles() draws it
  vp.width = f.width;
  vp.height = f.height;
  return vp;
}

void RotationBetweenView::sync_rotation(AppState& st) {
  const orient::Quat<double> q = orient::quat_from_axis_angle(m.rotation());
  st.model.jump_to(q);
  synced_ = st.model.rep().rotation();
}

bool RotationBetweenView::set_up(AppState& st, const ViewSetup& setup) {
  if (!std::holds_alternative<RotationBetweenSetup>(setup)) return View::set_up(st, setup);
  m = VToW{};  // v, w, r, θ all in sight
  return true;
}

void RotationBetweenView::enter(AppState& st) {
  // Start with the default w (100° from v), unless the orientation already moves v somewhere.
  const glm::dvec3 rv = glm::dmat3(orient::matrix_from_quat(st.model.rep().rotation())) * m.v;
  if (glm::length(rv - m.v) < 1e-6) {
    m = VToW{};
    st.model.set_rotation(default_v_to_w());
  }
  m.set(1, glm::dmat3(orient::matrix_from_quat(st.model.rep().rotation())) * m.v);
  st.model.catch_up();
  synced_ = st.model.rep().rotation();
  dragging_ = -1;
}

void RotationBetweenView::update(AppState& st) {
  const bool dragging = st.model.arcball().dragging();
  const ViewProjection vp = projection(st);
  const double ratio = st.layout.pixel_ratio > 0 ? st.layout.pixel_ratio : 1.0;
  const std::vector<Tile> drawn = view_tiles(st);
  const glm::dvec2 at = drawn.empty() ? glm::dvec2(0.0) : glm::dvec2(drawn.front().x, drawn.front().y);  // the tile's corner
  const glm::dvec2 px = st.model.cursor() * ratio - at;
  tip_window_px_[0] = (vp.project(VToW::kTip * m.v) + at) / ratio;  // before this frame's drag: where a press lands
  tip_window_px_[1] = (vp.project(VToW::kTip * m.w) + at) / ratio;
  if (dragging && dragging_ < 0) {  // a drag starts: which tip does it move?
    dragging_ = drag_target == DragTarget::NearestTip ? m.pick(vp, px) : (drag_target == DragTarget::V ? 0 : 1);
    back_ = on_far_side(VToW::kTip * (dragging_ == 0 ? m.v : m.w), vp.eye());
  }
  if (dragging_ >= 0) {  // the tip follows the cursor; the arcball's own turn is replaced by (r, θ)
    m.set(dragging_, vp.on_sphere(px, VToW::kTip, back_));
    sync_rotation(st);
    if (!dragging) {  // released (the arcball ended this frame): no fling
      dragging_ = -1;
      st.model.stop_spin();
    }
    return;
  }
  // Someone else turned the app's orientation (a slide, R reset, a fling): w follows, w = R v.
  if (orient::angle_between(st.model.rep().rotation(), synced_) > 1e-9) {
    m.set(1, glm::dmat3(orient::matrix_from_quat(st.model.rep().rotation())) * m.v);
    synced_ = st.model.rep().rotation();
  }
}

std::vector<std::string> RotationBetweenView::mouse_hints() const {
  std::vector<std::string> m = View::mouse_hints();
  m.insert(m.begin(), "drag a tip: move v or w");
  return m;
}

void RotationBetweenView::panel(AppState& st) {
  ui::heading("The rotation taking v to w");
  ui::explain("Press near a tip and drag: v (green) or w (orange) follows the cursor over the sphere. "
              "The axis is r = v × w (purple), the angle θ = arccos(v · w), and the airplane turns by "
              "(r, θ) from the grey ghost. The arcball turns about such an r at every mouse step, but "
              "by 2θ (Shoemake's w v⁻¹): so a drag's turn depends only on where it started and where it is.");
  ImGui::TextUnformatted("drag moves");
  int target = static_cast<int>(drag_target);
  ImGui::SameLine();
  ImGui::RadioButton("nearest tip", &target, 0);
  ImGui::SameLine();
  ImGui::RadioButton("v", &target, 1);
  ImGui::SameLine();
  ImGui::RadioButton("w", &target, 2);
  drag_target = static_cast<DragTarget>(target);
  for (int k = 0; k < 2; ++k) {  // typed values: the other vector stays
    const glm::dvec3& u = k == 0 ? m.v : m.w;
    float f[3] = {static_cast<float>(u.x), static_cast<float>(u.y), static_cast<float>(u.z)};
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.7f);
    if (ui::drag_float3(k == 0 ? "v" : "w", f, 0.01f, -1.0f, 1.0f, "%.2f")) {
      m.set(k, glm::dvec3(f[0], f[1], f[2]));
      sync_rotation(st);
    }
  }
  const orient::AxisAngle<double> aa = m.rotation();
  const glm::dvec3 cr = glm::cross(m.v, m.w);
  ImGui::PushFont(st.fonts.numbers);
  vec_row("v     ", m.v, dragging_ == 0);
  vec_row("w     ", m.w, dragging_ == 1);
  vec_row("v × w ", cr);
  vec_row("r     ", glm::dvec3(aa.axis));
  ui::text("v · w  = %+.4f   θ = %.1f°", ui::shown(glm::dot(m.v, m.w), 4), aa.angle * kRadToDeg);
  ImGui::PopFont();
  ui::explain("v and w are unit vectors. ‖v × w‖ = sin θ, so r is v × w normalized; parallel vectors (θ = 0) have no axis and "
              "opposite ones (θ = 180°) any axis perpendicular to v — orientlab handles both.");
}

std::vector<Tile> RotationBetweenView::tiles(const AppState& st, int width, int height) const {
  const double L = VToW::kTip;
  const orient::AxisAngle<double> aa = m.rotation();
  std::vector<Tile> out(1);
  Tile& t = out[0];
  t.frame = tile_frame(st, width, height);
  t.frame.camera.distance = st.model.scene().camera.distance;
  t.frame.body = glm::dmat3(orient::matrix_from_axis_angle(aa));
  t.frame.body_axes = false;  // v, w and r are the arrows here
  t.frame.ghosts.push_back({glm::dmat3(1.0), glm::vec3(0.55f, 0.55f, 0.6f), 0.22f});
  // Trails 0–2: v, w, r (the tests read them in this order); the dragged one drawn thicker.
  t.frame.trails.push_back({kV, {glm::dvec3(0.0), L * m.v}, dragging_ == 0 ? 10.0f : 7.0f});
  t.frame.trails.push_back({kW, {glm::dvec3(0.0), L * m.w}, dragging_ == 1 ? 10.0f : 7.0f});
  t.frame.trails.push_back({kR, {-L * glm::dvec3(aa.axis), L * glm::dvec3(aa.axis)}, 5.0f});
  render::Trail arc{glm::vec4(0.2f, 0.2f, 0.25f, 0.8f), {}, 4.0f};
  for (int i = 0; i <= 48; ++i) {
    const double a = aa.angle * i / 48.0;
    arc.points.push_back(L * glm::dmat3(orient::matrix_from_axis_angle(orient::AxisAngle<double>{aa.axis, a})) * m.v);
  }
  t.frame.trails.push_back(std::move(arc));
  // The handles: a ring around each tip, facing the camera.
  ViewProjection vp;
  vp.camera = t.frame.camera;
  const glm::dvec3 eye = vp.eye();
  t.frame.trails.push_back({kV, handle_ring(L * m.v, eye, 0.09), 3.0f});
  t.frame.trails.push_back({kW, handle_ring(L * m.w, eye, 0.09), 3.0f});
  t.label = "r = v × w,  θ = arccos(v · w)";
  t.color = kR;
  char buf[128];
  ui::format(buf, sizeof buf, "drag a tip: v green, w orange; r purple: θ = %.1f°", aa.angle * kRadToDeg);
  t.note = buf;
  lay_out(out, width, height);
  return out;
}

void RotationBetweenView::state(nlohmann::json& out) const {
  const orient::AxisAngle<double> aa = m.rotation();
  out["v"] = {m.v.x, m.v.y, m.v.z};
  out["w"] = {m.w.x, m.w.y, m.w.z};
  out["r"] = {aa.axis.x, aa.axis.y, aa.axis.z};
  out["theta_deg"] = aa.angle * kRadToDeg;
  out["drag_target"] = static_cast<int>(drag_target);
  out["v_tip_px"] = {tip_window_px_[0].x, tip_window_px_[0].y};  // window coordinates (for xdotool)
  out["w_tip_px"] = {tip_window_px_[1].x, tip_window_px_[1].y};
}

}  // namespace app::lecture

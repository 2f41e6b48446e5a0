// The quaternion algebra view: composition order, negation, inverse, q v q⁻¹ and q → R, live.
#include "app/lecture/quaternion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "app/lecture/host.hpp"
#include "app/panel_widgets.hpp"
#include "orient/axis_angle.hpp"
#include "orient/convert.hpp"
#include "orient/costs.hpp"
#include "orient/interpolate.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"

namespace app::lecture {
using namespace quaternion_parts;

namespace quaternion_parts {

render::Camera facing_axis(const render::Camera& usual, const orient::Quat<double>& q) {
  constexpr double kRad = 3.14159265358979323846 / 180.0;
  render::Camera c = usual;
  const double p = c.pitch_deg * kRad, y = c.yaw_deg * kRad;
  const glm::dvec3 eye0(std::cos(p) * std::cos(y), std::cos(p) * std::sin(y), std::sin(p));
  glm::dvec3 r(q.x, q.y, q.z);  // sin(θ/2)·r: no axis for the identity (and ±q the same)
  if (glm::length(r) < 1e-6) return c;
  r = glm::normalize(r);
  if (glm::dot(r, eye0) < 0.0) r = -r;
  const glm::dvec3 eye = glm::normalize(3.0 * r + eye0);  // (mostly along r, a little of the usual tilt)
  c.pitch_deg = std::clamp(std::asin(std::clamp(eye.z, -1.0, 1.0)) / kRad, -75.0, 75.0);
  c.yaw_deg = std::atan2(eye.y, eye.x) / kRad;
  return c;
}

std::vector<glm::dvec3> arc(const orient::Quat<double>& q, bool shortest, const glm::dvec3& p) {
  std::vector<glm::dvec3> out;
  for (int i = 0; i <= 64; ++i)
    out.push_back(glm::dmat3(orient::matrix_from_quat(orient::slerp({1, 0, 0, 0}, q, i / 64.0, shortest))) * p);
  return out;
}

}  // namespace quaternion_parts

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr const char* kAxisNames[3] = {"x", "y", "z"};
constexpr double kRest = 1.2;  // s: the rest after both rotations

orient::Quat<double> about(int axis, double deg) {
  glm::dvec3 a(0.0);
  a[axis] = 1.0;
  return orient::quat_from_axis_angle(orient::AxisAngle<double>{a, deg * kDeg});
}

void quat_text(const char* name, const orient::Quat<double>& q) { ui::text_fitted(quat_line(name, q), " ="); }

// The rotation about a coordinate axis as a matrix, independently of the quaternion path.
orient::Mat3<double> matrix_about(int axis, double deg) {
  glm::dvec3 a(0.0);
  a[axis] = 1.0;
  return orient::matrix_from_axis_angle(orient::AxisAngle<double>{a, deg * kDeg});
}

// q or −q, whichever is nearer `like` (so the matrix path's quaternion prints with the same sign).
orient::Quat<double> signed_like(const orient::Quat<double>& q, const orient::Quat<double>& like) {
  return orient::dot(q, like) < 0 ? orient::negate(q) : q;
}

}  // namespace

orient::Quat<double> QuaternionView::q1() const { return about(axis1, deg1); }
orient::Quat<double> QuaternionView::q2() const { return about(axis2, deg2); }

std::string quat_line(const char* name, const orient::Quat<double>& q) {
  char buf[128];
  ui::format(buf, sizeof buf, "%s = (%+.3f, %+.3f, %+.3f, %+.3f)", name, q.w, q.x, q.y, q.z);
  return buf;
}

CompositionFigures QuaternionView::composition() const {
  CompositionFigures f;
  f.q1 = q1();
  f.q2 = q2();
  f.q2q1 = orient::hamilton(f.q2, f.q1);  // first q₁, then q₂ (slide "Quaternion Composition")
  f.q1q2 = orient::hamilton(f.q1, f.q2);
  const orient::Mat3<double> r1 = matrix_about(axis1, deg1), r2 = matrix_about(axis2, deg2);
  f.q2q1_matrix = signed_like(orient::quat_from_matrix(r2 * r1), f.q2q1);
  f.q1q2_matrix = signed_like(orient::quat_from_matrix(r1 * r2), f.q1q2);
  f.difference_deg = orient::angle_between(f.q2q1, f.q1q2) / kDeg;
  f.lines = {quat_line("q₁   ", f.q1), quat_line("q₂   ", f.q2), quat_line("q₂q₁ ", f.q2q1),
             quat_line("q₁q₂ ", f.q1q2), quat_line("R₂R₁ ", f.q2q1_matrix), quat_line("R₁R₂ ", f.q1q2_matrix)};
  char buf[96];
  ui::format(buf, sizeof buf, "q₂q₁ and q₁q₂ differ by %.1f°", f.difference_deg);
  f.lines.emplace_back(buf);
  return f;
}

orient::Quat<double> QuaternionView::partial(const orient::Quat<double>& a, const orient::Quat<double>& b, double s) {
  const orient::Quat<double> id{1, 0, 0, 0};
  if (s <= 1.0) return orient::slerp(id, a, std::clamp(s, 0.0, 1.0));
  return orient::hamilton(orient::slerp(id, b, std::clamp(s - 1.0, 0.0, 1.0)), a);  // first a, then b: b·a
}

void QuaternionView::update(AppState& st) {
  if (!playing) return;
  s += st.dt / 1.5;  // 1.5 s per rotation
  if (s > 2.0 + kRest / 1.5) s = 0.0;
}

std::vector<KeyBinding> QuaternionView::bindings() {
  // (the two orders play; the vector layouts are still pictures, slide 16's columns cycled)
  if (layout == Layout::to_matrix)
    return {{{GLFW_KEY_C}, "C / Shift+C: next / previous column of R",
             [this](AppState&, bool shift) { term_column = (term_column + (shift ? 2 : 1)) % 3; }}};
  if (layout == Layout::two_step) return {};
  return {{{GLFW_KEY_SPACE}, playing ? "Space: pause" : "Space: play", [this](AppState&, bool) { playing = !playing; }},
          {{GLFW_KEY_HOME}, "Home: from the start", [this](AppState&, bool) { s = 0.0; }}};
}

void QuaternionView::panel(AppState& st) {
  ui::heading("Quaternion composition");
  ui::explain("First q₁, then q₂ is the product q₂q₁ (right to left). Top left applies q₁ then q₂; top "
              "right q₂ then q₁ — order matters. The ghost in each is the rotation applied first.");
  for (int k = 0; k < 2; ++k) {
    ImGui::PushID(k);
    int& axis = k == 0 ? axis1 : axis2;
    double& deg = k == 0 ? deg1 : deg2;
    ui::text_colored(k == 0 ? ImVec4(kFirst.r, kFirst.g, kFirst.b, 1) : ImVec4(kSecond.r, kSecond.g, kSecond.b, 1),
                       "q%s", k == 0 ? "₁" : "₂");
    ImGui::SameLine();
    for (int a = 0; a < 3; ++a) {
      ImGui::SameLine();
      ImGui::RadioButton(kAxisNames[a], &axis, a);
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
    static const double kMin = -180, kMax = 180;
    double shown_deg = ui::shown(deg, "%.0f°");
    if (ImGui::SliderScalar("##deg", ImGuiDataType_Double, &shown_deg, &kMin, &kMax, "%.0f°")) deg = shown_deg;
    ImGui::PopID();
  }
  const CompositionFigures fig = composition();
  const orient::Quat<double> ba = fig.q2q1;
  ImGui::PushFont(st.fonts.numbers);
  for (std::size_t i = 0; i < 4; ++i) ui::text_fitted(fig.lines[i], " =");
  ImGui::PopFont();
  ui::formula(st.fonts.numbers, "q₂q₁ = (w₁w₂ − v₁·v₂, w₁v₂ + w₂v₁ + v₂×v₁)");
  const orient::OpCounts c = orient::counted_costs()[3].compose;
  ui::text("counted: %lld multiplications, %lld additions", c.mul, c.add);
  ui::explain("the matrix path, R₂R₁ and R₁R₂ back to quaternions:");
  ImGui::PushFont(st.fonts.numbers);
  for (std::size_t i = 4; i < 6; ++i) ui::text_fitted(fig.lines[i], " =");
  ImGui::PopFont();
  ui::text_colored(fig.difference_deg > 0.01 ? ui::kWarn : ui::kMuted, "%s", fig.lines[6].c_str());

  ui::heading("Negation and inverse");
  quat_text("q₂q₁ ", ba);
  quat_text("−q₂q₁", orient::negate(ba));
  ui::explain("Bottom left: q and −q are the same rotation — θ about r, or 360° − θ about −r (the two arcs).");
  const orient::Quat<double> inv = orient::conjugate(ba), prod = orient::hamilton(ba, inv);
  quat_text("q⁻¹  ", inv);
  quat_text("q q⁻¹", prod);
  ui::explain("For a unit quaternion q⁻¹ = (w, −v): negate the axis. Inverting is free.");

  panel_anchor(st, kFocusRotateVector);  // slides "Rotating Vectors…" and "…to Rotational Matrix" point here
  ui::heading("Rotating a vector: v' = q v q⁻¹");
  float vf[3] = {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.7f);
  if (ui::drag_float3("v", vf, 0.01f, -2.0f, 2.0f, "%.2f")) v = glm::dvec3(vf[0], vf[1], vf[2]);
  const orient::Quat<double> qv{0.0, v.x, v.y, v.z};
  const orient::Quat<double> step1 = orient::hamilton(ba, qv), step2 = orient::hamilton(step1, inv);
  ImGui::PushFont(st.fonts.numbers);
  quat_text("v     ", qv);
  quat_text("q v   ", step1);
  quat_text("q v q⁻¹", step2);
  const orient::Mat3<double> R = orient::matrix_from_quat(ba);
  const glm::dvec3 rv = glm::dmat3(R) * v;
  ui::text("R =  %+.3f %+.3f %+.3f\n     %+.3f %+.3f %+.3f\n     %+.3f %+.3f %+.3f", R[0][0], R[1][0], R[2][0],
              R[0][1], R[1][1], R[2][1], R[0][2], R[1][2], R[2][2]);
  ui::text_fitted(ui::str("R v = (%+.3f, %+.3f, %+.3f)", rv.x, rv.y, rv.z), " =");
  ImGui::PopFont();
  ui::explain("The scalar part of q v q⁻¹ is 0 and its vector part is R v, R from the slide's formula "
              "(1 − 2y² − 2z², 2xy − 2wz, …). Bottom right: v (green) and v' = q v q⁻¹.");
  if (ImGui::Button(playing ? "pause  (Space)" : "play  (Space)")) playing = !playing;
}

std::vector<Tile> QuaternionView::tiles(const AppState& st, int width, int height) const {
  switch (layout) {
    case Layout::two_step: return two_step_tiles(st, width, height);
    case Layout::to_matrix: return matrix_tiles(st, width, height);
    case Layout::algebra: break;
  }
  return algebra_tiles(st, width, height);
}

std::vector<Tile> QuaternionView::algebra_tiles(const AppState& st, int width, int height) const {
  const orient::Quat<double> a = q1(), b = q2(), ba = orient::hamilton(b, a);
  std::vector<Tile> out(4);
  // 1 and 2: the two orders, animated; the ghost shows the first rotation alone.
  const orient::Quat<double> firsts[2] = {a, b}, seconds[2] = {b, a};
  // Each tile fitted to its own order's every moment (the ghost included), so playing does not zoom
  // and neither airplane is shrunk to the other's sweep.
  std::vector<FitPoint> orders[2];
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i <= 16; ++i)
      add_body_fit(orders[k], glm::dmat3(orient::matrix_from_quat(partial(firsts[k], seconds[k], i / 8.0))), true,
                   st.ui_scale * st.content_scale);
  for (int k = 0; k < 2; ++k) {
    Tile& t = out[static_cast<std::size_t>(k)];
    t.frame = tile_frame(st, width, height);
    t.frame.body = glm::dmat3(orient::matrix_from_quat(partial(firsts[k], seconds[k], s)));
    t.frame.ghosts.push_back({glm::dmat3(orient::matrix_from_quat(firsts[k])), glm::vec3(k == 0 ? kFirst : kSecond), 0.25f});
    t.label = k == 0 ? "q₂q₁: first q₁, then q₂" : "q₁q₂: first q₂, then q₁";
    t.color = k == 0 ? kFirst : kSecond;
    t.fit = orders[k];
    const orient::Quat<double> final = orient::hamilton(seconds[k], firsts[k]);
    // The step's numbers in the view: q₁, q₂ and the product this tile applies (no-break spaces
    // inside each quaternion: a line breaks between them, never inside one).
    char buf[256];
    ui::format(buf, sizeof buf,
               "q₁\u00a0=\u00a0(%+.2f,\u00a0%+.2f,\u00a0%+.2f,\u00a0%+.2f)  q₂\u00a0=\u00a0(%+.2f,\u00a0%+.2f,\u00a0%+.2f,\u00a0%+.2f)\n"
               "%s\u00a0=\u00a0(%+.2f,\u00a0%+.2f,\u00a0%+.2f,\u00a0%+.2f)",
               a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z, k == 0 ? "q₂q₁" : "q₁q₂", final.w, final.x, final.y, final.z);
    t.note = buf;
  }
  // 3: q and −q — one orientation, two arcs of the nose: θ about r and 360° − θ about −r.
  {
    Tile& t = out[2];
    t.frame = tile_frame(st, width, height);
    t.frame.body = glm::dmat3(orient::matrix_from_quat(ba));
    const glm::dvec3 nose{1.12, 0, 0};
    t.frame.trails.push_back({kSecond, arc(ba, true, nose), 5.0f});
    t.frame.trails.push_back({kNeg, arc(orient::negate(ba), false, nose), 5.0f});
    const orient::AxisAngle<double> aa = orient::axis_angle_from_quat(ba);
    add_frame_fit(t.fit, t.frame);
    t.label = "q and −q: the same rotation";
    t.color = kNeg;
    char buf[128];
    ui::format(buf, sizeof buf, "blue %.0f° about r, purple %.0f° about −r", aa.angle / kDeg, 360.0 - aa.angle / kDeg);
    t.note = buf;
  }
  // 4: v and v' = q v q⁻¹, and v's path as q turns it.
  {
    Tile& t = out[3];
    t.frame = tile_frame(st, width, height);
    t.frame.body = glm::dmat3(orient::matrix_from_quat(ba));
    t.frame.body_axes = false;
    const glm::dvec3 vr = orient::rotate(ba, orient::Vec3<double>(v));
    t.frame.trails.push_back({kVec, {glm::dvec3(0.0), 1.5 * v}, 7.0f});
    t.frame.trails.push_back({kFirst, {glm::dvec3(0.0), 1.5 * vr}, 7.0f});
    const std::vector<glm::dvec3> path = arc(ba, true, 1.5 * v);
    t.frame.trails.push_back({glm::vec4(0.3f, 0.3f, 0.35f, 0.6f), path, 3.0f});
    add_frame_fit(t.fit, t.frame);  // the arrows, their path and the airplane
    t.label = "v' = q v q⁻¹";
    t.color = kVec;
    char buf[128];
    ui::format(buf, sizeof buf, "v\u00a0=\u00a0(%.1f,\u00a0%.1f,\u00a0%.1f) green\nv'\u00a0=\u00a0q\u00a0v\u00a0q⁻¹\u00a0=\u00a0(%.1f,\u00a0%.1f,\u00a0%.1f) orange",
               v.x, v.y, v.z, vr.x, vr.y, vr.z);
    t.note = buf;
  }
  lay_out(out, width, height);
  out[3].frame.camera = facing_axis(out[3].frame.camera, ba);  // (its distance: Tile::fit)
  return out;
}

void QuaternionView::state(nlohmann::json& out) const {
  const orient::Quat<double> a = q1(), b = q2(), ba = orient::hamilton(b, a), ab = orient::hamilton(a, b);
  out["q2q1"] = {ba.w, ba.x, ba.y, ba.z};
  out["q1q2"] = {ab.w, ab.x, ab.y, ab.z};
  out["order_difference_deg"] = orient::angle_between(ba, ab) / kDeg;
}

}  // namespace app::lecture

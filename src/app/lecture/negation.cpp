// The negation view: q and −q side by side, one orientation reached two ways (negation.hpp).
#include "app/lecture/negation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "app/panel_widgets.hpp"
#include "orient/axis_angle.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"

namespace app::lecture {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr glm::vec4 kQColor{0.10f, 0.35f, 0.85f, 1.0f}, kNegColor{0.55f, 0.20f, 0.70f, 1.0f};
constexpr glm::vec3 kStartGhost{0.55f, 0.55f, 0.60f};
constexpr double kAxisLength = 1.7;        // r drawn this far each side of the centre (out of the fuselage)
constexpr double kPitchDeg = 50.0;         // from above: the nose's circles about a near-vertical r open up
const glm::dvec3 kNose{1.12, 0.0, 0.0};    // just past the airplane's nose tip

glm::dmat3 matrix(const orient::Quat<double>& q) { return glm::dmat3(orient::matrix_from_quat(q)); }

// An arrowhead at `tip` pointing along `dir`: lines from the tip to a ring around the shaft (a cone
// that reads from any side), `len` long.
void add_arrowhead(std::vector<render::Trail>& out, glm::vec4 c, const glm::dvec3& tip, const glm::dvec3& dir, double len) {
  const glm::dvec3 d = glm::normalize(dir);
  const glm::dvec3 e = glm::normalize(glm::cross(d, std::abs(d.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
  const glm::dvec3 f = glm::cross(d, e), base = tip - len * d;
  render::Trail ring{c, {}, 3.0f};
  for (int k = 0; k <= 12; ++k) {
    const double a = 2 * kPi * k / 12.0;
    const glm::dvec3 p = base + 0.38 * len * (std::cos(a) * e + std::sin(a) * f);
    ring.points.push_back(p);
    if (k < 12) out.push_back({c, {tip, p}, 3.0f});
  }
  out.push_back(std::move(ring));
}

// The nose's path turning by `a` from the start, over [0, s] of the turn.
std::vector<glm::dvec3> nose_path(const AngleAbout& a, double s) {
  std::vector<glm::dvec3> out;
  for (int k = 0; k <= 96; ++k) out.push_back(matrix(NegationView::turned(a, s * k / 96.0)) * kNose);
  return out;
}

// One tile: the body s of the way through its turn, the start's ghost, the axis through the body
// with its head, the nose's whole path faint and the part travelled bright, its head where it goes.
Tile turn_tile(const AppState& st, int width, int height, const AngleAbout& a, double s, glm::vec4 c) {
  Tile t;
  t.frame = tile_frame(st, width, height);
  t.frame.body = matrix(NegationView::turned(a, s));
  t.frame.camera.pitch_deg = kPitchDeg;
  t.frame.ghosts.push_back({glm::dmat3(1.0), kStartGhost, 0.22f});
  auto& tr = t.frame.trails;
  tr.push_back({c, {-kAxisLength * a.r, kAxisLength * a.r}, 5.0f});
  add_arrowhead(tr, c, kAxisLength * a.r, a.r, 0.32);
  tr.push_back({glm::vec4(glm::vec3(c), 0.3f), nose_path(a, 1.0), 3.0f});
  const std::vector<glm::dvec3> done = nose_path(a, std::max(s, 1e-3));
  tr.push_back({c, done, 6.0f});
  add_arrowhead(tr, c, done.back(), done.back() - done[done.size() - 2], 0.2);
  t.color = c;
  return t;
}

std::string quat_text(const char* name, const orient::Quat<double>& q) {
  char buf[128];
  ui::format(buf, sizeof buf, "%s\u00a0=\u00a0(%.2f,\u00a0%.2f,\u00a0%.2f,\u00a0%.2f)", name, q.w == 0 ? 0.0 : q.w,
             q.x == 0 ? 0.0 : q.x, q.y == 0 ? 0.0 : q.y, q.z == 0 ? 0.0 : q.z);  // (no "-0.00")
  return buf;
}

std::string axis_text(const char* name, const glm::dvec3& r) {
  char buf[96];
  ui::format(buf, sizeof buf, "%s\u00a0=\u00a0(%.2f,\u00a0%.2f,\u00a0%.2f)", name, r.x == 0 ? 0.0 : r.x, r.y == 0 ? 0.0 : r.y,
             r.z == 0 ? 0.0 : r.z);
  return buf;
}

}  // namespace

AngleAbout angle_about(const orient::Quat<double>& q) {
  // q = (cos θ/2, sin θ/2 r): θ/2 = atan2(‖v‖, w) in [0, π], so θ in [0, 2π] (slide "Quaternions").
  const glm::dvec3 v(q.x, q.y, q.z);
  const double s = glm::length(v);
  AngleAbout a;
  a.theta = 2.0 * std::atan2(s, q.w);
  if (s > 1e-12) a.r = v / s;
  return a;
}

orient::Quat<double> NegationView::turned(const AngleAbout& a, double s) {
  return orient::quat_from_axis_angle(orient::AxisAngle<double>{a.r, std::clamp(s, 0.0, 1.0) * a.theta});
}

void NegationView::update(AppState& st) {
  q_ = st.rep.rotation();
  if (st.arcball.dragging()) {  // a drag turns the pose itself: show it reached, and hold it (Space plays again)
    s = 1.0;
    playing = false;
  }
  if (!playing) return;
  s += st.dt / kTurnSeconds;
  if (s > 1.0 + kRestSeconds / kTurnSeconds) s = 0.0;
}

std::vector<KeyBinding> NegationView::bindings() {
  return {{{GLFW_KEY_SPACE}, playing ? "Space: pause" : "Space: play", [this](AppState&, bool) { playing = !playing; }},
          {{GLFW_KEY_HOME}, "Home: from the start", [this](AppState&, bool) { s = 0.0; }}};
}

std::vector<std::string> NegationView::mouse_hints() const {
  std::vector<std::string> m = View::mouse_hints();
  m.insert(m.begin(), "drag: turn q");
  return m;
}

void NegationView::panel(AppState& st) {
  ui::heading("q and −q: the same rotation");
  ui::explain("q = (cos θ/2, sin θ/2 r) turns by θ about r. Its negation −q = (cos(2π − θ)/2, sin(2π − θ)/2 · (−r)) "
              "turns by 2π − θ about −r: the other way round, to the same orientation. Left: q from the start's "
              "ghost; right: −q. A drag turns q.");
  const orient::Quat<double> q = st.rep.rotation(), n = orient::negate(q);
  const AngleAbout a = angle_about(q), b = angle_about(n);
  ImGui::PushFont(st.fonts.numbers);
  ui::text_fitted(quat_text("q", q), "=");
  ui::text("θ = %.1f°", a.theta * 180.0 / kPi);
  ui::text_fitted(axis_text("r", a.r), "=");
  ui::text_fitted(quat_text("−q", n), "=");
  ui::text("360° − θ = %.1f°", b.theta * 180.0 / kPi);
  ui::text_fitted(axis_text("−r", b.r), "=");
  ImGui::PopFont();
  ui::explain("R(q) = R(−q): every entry of the matrix (slide \"Quaternion to Rotational Matrix\") is a product of "
              "two of q's components, so negating all four changes none. Interpolation cares: SLERP to −q_B takes "
              "the long way (the interpolation race, N).");
  if (ImGui::Button(playing ? "pause  (Space)" : "play  (Space)")) playing = !playing;
}

std::vector<Tile> NegationView::tiles(const AppState& st, int width, int height) const {
  const orient::Quat<double> q = st.rep.rotation();
  const AngleAbout a = angle_about(q), b = angle_about(orient::negate(q));
  std::vector<Tile> out{turn_tile(st, width, height, a, s, kQColor), turn_tile(st, width, height, b, s, kNegColor)};
  out[0].label = "q: θ about r";
  out[1].label = "−q: 360° − θ about −r";
  char buf[256];
  ui::format(buf, sizeof buf, "%s\nθ\u00a0=\u00a0%.0f°   %s", quat_text("q", q).c_str(), a.theta * 180.0 / kPi,
             axis_text("r", a.r).c_str());
  out[0].note = buf;
  ui::format(buf, sizeof buf, "%s\n360°\u00a0−\u00a0θ\u00a0=\u00a0%.0f°   %s", quat_text("−q", orient::negate(q)).c_str(),
             b.theta * 180.0 / kPi, axis_text("−r", b.r).c_str());
  out[1].note = buf;
  // One fit for both, over the whole turn: the same airplane at the same size, no zoom while playing.
  std::vector<FitPoint> fit;
  for (const AngleAbout& turn : {a, b}) {
    Tile whole = turn_tile(st, width, height, turn, 1.0, kQColor);
    add_frame_fit(fit, whole.frame);
    for (int k = 0; k <= 8; ++k) add_body_fit(fit, matrix(turned(turn, k / 8.0)), true, whole.frame.ui_scale);
  }
  for (Tile& t : out) t.fit = fit;
  lay_out(out, width, height);
  return out;
}

void NegationView::state(nlohmann::json& out) const {
  const orient::Quat<double> n = orient::negate(q_);
  const AngleAbout a = angle_about(q_), b = angle_about(n);
  out["q"] = {q_.w, q_.x, q_.y, q_.z};
  out["neg_q"] = {n.w, n.x, n.y, n.z};
  out["theta_deg"] = a.theta * 180.0 / kPi;
  out["neg_theta_deg"] = b.theta * 180.0 / kPi;
  out["r"] = {a.r.x, a.r.y, a.r.z};
  out["neg_r"] = {b.r.x, b.r.y, b.r.z};
  out["s"] = s;
}

}  // namespace app::lecture

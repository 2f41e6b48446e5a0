// The integration race: panel, animation and tiles (the maths is in integration_model.cpp).
#include "app/lecture/integration.hpp"

#include <algorithm>
#include <string>
#include <string_view>
#include <cmath>
#include <cstdio>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "app/panel_widgets.hpp"
#include "app/lecture/plot.hpp"
#include "orient/euler_sequence.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"
#include "render/scene_sizes.hpp"

namespace app::lecture {
namespace {

constexpr glm::vec4 kColor[4] = {{0.25f, 0.25f, 0.30f, 1.0f},   // exact
                                 {0.85f, 0.33f, 0.10f, 1.0f},   // matrix
                                 {0.10f, 0.35f, 0.85f, 1.0f},   // quaternion
                                 {0.15f, 0.55f, 0.20f, 1.0f}};  // Euler
ImU32 u32(glm::vec4 c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a)); }
constexpr glm::vec4 kOmegaColor{0.55f, 0.20f, 0.70f, 1.0f};  // ω(t): purple (no body part is)
const glm::dvec3 kNose{1.12, 0.0, 0.0};
constexpr std::size_t kTrail = 240;

}  // namespace

void IntegrationView::apply_preset(AppState& st, int i) {
  const auto& p = omega_presets();
  if (i < 0 || i >= static_cast<int>(p.size())) return;
  preset = i;
  const OmegaPreset& o = p[static_cast<std::size_t>(i)];
  race.omega = o.omega;
  race.h = o.h;
  race.wobble = o.wobble;
  race.period = o.period;
  race.precession = o.precession;
  open_varying_ = race.time_varying() ? 1 : 0;
  race.seq = st.rep.sequence();
  race.reset(orient::Quat<double>{1, 0, 0, 0});
  for (auto& t : trail_) t.clear();
  step_debt_ = 0.0;
}

void IntegrationView::enter(AppState& st) {
  if (!entered_) apply_preset(st, 0);
  entered_ = true;
}

void IntegrationView::update(AppState& st) {
  race.seq = st.rep.sequence();
  if (const float ui = st.ui_scale * st.content_scale; !fit_cache_matches(ui))
    fit_cache_ = {race.profile(), race.start(), ui, race_fit(ui), new_fit_generation()};
  if (!playing) return;
  // Fixed steps of simulated time: the frame's wall-clock dt buys steps of h (the remainder carried
  // to the next frame), and every step — not every frame — adds its sample to the plots and its
  // point to the trails and may end the run. So the picture after T simulated seconds is the same
  // at 60 fps or at 10 (only how often it is drawn differs). 1e-9: 240 × (50/60) is 200 steps, not 199.
  step_debt_ += st.dt * steps_per_second;
  const int n = std::min(static_cast<int>(step_debt_ + 1e-9), 400);
  step_debt_ = n == 400 ? 0.0 : std::max(step_debt_ - n, 0.0);  // a stall: drop the backlog, no spiral
  for (int k = 0; k < n; ++k) {
    race.step(1);
    const glm::dvec3 tips[4] = {glm::dmat3(orient::matrix_from_quat(race.exact())) * kNose,
                                glm::dmat3(race.matrix()) * kNose, glm::dmat3(race.quat_body()) * kNose,
                                glm::dmat3(race.euler_body()) * kNose};
    for (int i = 0; i < 4; ++i) {
      trail_[i].push_back(tips[i]);
      if (trail_[i].size() > kTrail) trail_[i].pop_front();
    }
    // Bounded: restart once the unnormalized matrix has grown to ~2× (the airplane would leave its tile).
    if (race.time() >= max_time || race.last().matrix_drift > 3.0f) {
      race.reset();  // the same settings (an edited ω or h is kept)
      for (auto& t : trail_) t.clear();
    }
  }
}

std::vector<KeyBinding> IntegrationView::bindings() {
  return {{{GLFW_KEY_SPACE}, playing ? "Space: pause" : "Space: play", [this](AppState&, bool) { playing = !playing; }},
          {{GLFW_KEY_HOME}, "Home: restart", [this](AppState&, bool) {
             race.reset();
             for (auto& t : trail_) t.clear();
           }},
          {{GLFW_KEY_M}, race.reorthonormalize ? "M: matrix unrenormalized" : "M: re-orthonormalize matrix",
           [this](AppState&, bool) { race.reorthonormalize = !race.reorthonormalize; }},
          {{GLFW_KEY_Q}, race.normalize ? "Q: quaternion unnormalized" : "Q: normalize quaternion",
           [this](AppState&, bool) { race.normalize = !race.normalize; }},
          {{GLFW_KEY_P}, "P / Shift+P: next / previous ω", [this](AppState& st, bool shift) {
             const int n = static_cast<int>(omega_presets().size());
             apply_preset(st, (preset + (shift ? n - 1 : 1)) % n);
           }}};
}

void IntegrationView::panel(AppState& st) {
  ui::heading("Numerical integration");
  ui::explain("First-order steps of h, all three fed the same ω(t). Matrix and quaternion drift off the "
              "rotations unless renormalized; Euler angles blow up near the singularity. Grey ghost: exact.");
  const auto& presets = omega_presets();
  // The preset's name in the box, its figures on the line below: whole, the two cut the name off in
  // a 1024 px projector's panel ("past the singularity  ω = (0.05, 1…").
  const std::string_view name = presets[static_cast<std::size_t>(preset)].name;
  const std::size_t split = name.find("  ");
  const std::string title(name.substr(0, split));
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
  if (ImGui::BeginCombo("##omega_preset", title.c_str())) {
    for (int i = 0; i < static_cast<int>(presets.size()); ++i)
      if (ImGui::Selectable(presets[static_cast<std::size_t>(i)].name, i == preset)) apply_preset(st, i);
    ImGui::EndCombo();
  }
  if (split != std::string_view::npos) ui::text("%s", std::string(name.substr(split + 2)).c_str());
  omega_controls(st);
  ui::slider_value("##h", race.h, 0.001, 0.2, "step h = %.3f s", ImGui::GetContentRegionAvail().x,
                   ImGuiSliderFlags_Logarithmic);
  ImGui::Checkbox("re-orthonormalize R  (M)", &race.reorthonormalize);
  ui::same_line_if_fits(ui::checkbox_width("normalize q  (Q)"));
  ImGui::Checkbox("normalize q  (Q)", &race.normalize);
  // The buttons as wide as their text, the rest for the steps/s slider and its value beside it.
  const float button = ImGui::CalcTextSize("pause  (Space)").x + 2 * ImGui::GetStyle().FramePadding.x;
  if (ImGui::Button(playing ? "pause  (Space)" : "play  (Space)", ImVec2(button, 0))) playing = !playing;
  ImGui::SameLine();
  if (ImGui::Button("restart  (Home)")) key(st, GLFW_KEY_HOME, false);
  // (below if the slider and its value, at the slider's narrowest, do not fit beside the buttons)
  const float sps_text = ImGui::CalcTextSize(ui::str("%.0f steps/s", steps_per_second).c_str()).x;
  ui::same_line_if_fits(sps_text + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::GetFrameHeight() * 2.0f);
  ui::slider_value("##sps", steps_per_second, 5.0, 400.0, "%.0f steps/s", ImGui::GetContentRegionAvail().x,
                   ImGuiSliderFlags_Logarithmic);
  const glm::dvec3 wn = race.omega_now();
  ui::text("t = %.2f s   %ld steps", race.time(), race.steps());
  const std::string omega_now = ui::str("ω(t) = (%.2f, %.2f, %.2f)", wn.x, wn.y, wn.z);
  ui::same_line_if_fits(ImGui::CalcTextSize(omega_now.c_str()).x, ImGui::CalcTextSize("   ").x);
  ImGui::TextUnformatted(omega_now.c_str());

  // Drift off the rotations (log scale) and the angle error against the exact rotation.
  std::vector<PlotSeries> drift(2), error(3);
  drift[0] = {{}, u32(kColor[1]), "‖RᵀR − I‖"};
  drift[1] = {{}, u32(kColor[2]), "| ‖q‖ − 1 |"};
  error[0] = {{}, u32(kColor[1]), "matrix"};
  error[1] = {{}, u32(kColor[2]), "quaternion"};
  error[2] = {{}, u32(kColor[3]), "Euler"};
  float top = 1.0f;
  for (const IntegrationSample& s : race.history()) {
    drift[0].values.push_back(s.matrix_drift);
    drift[1].values.push_back(s.quat_drift);
    error[0].values.push_back(s.matrix_error);
    error[1].values.push_back(s.quat_error);
    error[2].values.push_back(s.euler_error);
    top = std::max({top, s.matrix_error, s.quat_error, s.euler_error});
  }
  // Axes that stay put while the race runs (growing_span; a full history drops a quarter at once):
  // a step then redraws only its sample, but when an axis moves.
  const int span = growing_span(static_cast<int>(race.history().size()), static_cast<int>(IntegrationRace::kHistory));
  char x_range[48] = "";
  if (const auto& hist = race.history(); hist.size() >= 2) {  // (spaced as recorded: h may have been edited)
    const double spacing = (hist.back().t - hist.front().t) / static_cast<double>(hist.size() - 1);
    ui::format(x_range, sizeof x_range, "%.3g … %.3g s", hist.front().t, hist.front().t + (span - 1) * spacing);
  }
  PlotOptions po;
  po.x_span = span;
  po.x_range = x_range;
  po.log10 = true;
  po.y_min = -16.0f;
  po.y_max = 1.0f;
  po.height_em = 4.0f;
  po.y_label = "drift off the rotations (log scale) against time";
  multi_plot("drift", drift, po);
  PlotOptions pe;
  pe.y_min = 0.0f;
  pe.x_span = span;
  pe.x_range = x_range;
  pe.y_max = std::min(nice_top(top * 1.05f), 180.0f);
  pe.height_em = 4.0f;
  pe.y_label = "angle from the exact rotation (°) against time";
  multi_plot("error", error, pe);
  const IntegrationSample& s = race.last();
  char buf[200];
  ui::format(buf, sizeof buf, "Euler %s: middle angle %.1f° from the lock now, closest %.2f°, worst error %.1f°",
                orient::to_string(race.seq).c_str(), s.euler_lock_distance, race.closest_lock_deg(),
                race.max_euler_error_deg());
  ui::explain(buf);
  if (race.euler_blew_up()) ui::text_colored(ui::kAlarm, "Euler integrator blew up at t = %.2f s (E singular)", race.euler_blow_up_time());
}

// ω₀, the wobble of its rate and the precession of its axis: ω(t) = Ω + exp(tΩ)(|ω₀| + A sin 2πt/T) u.
void IntegrationView::omega_controls(AppState& st) {
  const float full = ImGui::GetContentRegionAvail().x;
  float w[3] = {static_cast<float>(race.omega.x), static_cast<float>(race.omega.y), static_cast<float>(race.omega.z)};
  ImGui::SetNextItemWidth(full * 0.7f);
  if (ui::drag_float3("ω₀ rad/s", w, 0.01f, -5.0f, 5.0f, "%.2f")) race.omega = glm::dvec3(w[0], w[1], w[2]);
  // The time-varying part folds away for a constant ω (the panel then fits a 720-pixel screen);
  // it opens by itself whenever a preset makes ω vary.
  if (open_varying_ >= 0) ImGui::SetNextItemOpen(open_varying_ == 1, ImGuiCond_Always);
  open_varying_ = -1;
  if (!ImGui::TreeNode("varying ω(t): wobble ± A, precession Ω")) {
    if (race.time_varying()) ui::text_colored(ui::kWarn, "ω varies: A = %.2f, |Ω| = %.2f", race.wobble, glm::length(race.precession));
    ui::formula(st.fonts.numbers, race.time_varying() ? "exact: exp(tΩ)·exp(φ(t) u)" : "ω = ω₀ constant: exact = exp(ω t)");
    return;
  }
  float a = static_cast<float>(race.wobble), T = static_cast<float>(race.period);
  ImGui::SetNextItemWidth(full * 0.3f);
  if (ImGui::SliderFloat("± A", &a, 0.0f, 3.0f, "%.2f rad/s")) race.wobble = a;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(full * 0.3f);
  if (ImGui::SliderFloat("period T", &T, 0.5f, 20.0f, "%.1f s", ImGuiSliderFlags_Logarithmic)) race.period = T;
  float p[3] = {static_cast<float>(race.precession.x), static_cast<float>(race.precession.y),
                static_cast<float>(race.precession.z)};
  ImGui::SetNextItemWidth(full * 0.7f);
  if (ui::drag_float3("Ω precession", p, 0.01f, -3.0f, 3.0f, "%.2f")) race.precession = glm::dvec3(p[0], p[1], p[2]);
  if (race.time_varying()) {
    ui::formula(st.fonts.numbers, "ω(t) = Ω + exp(tΩ)(|ω₀| + A sin 2πt/T) u");
    ui::explain("u = ω₀/|ω₀|. Exact: exp(tΩ)·exp(φ(t) u), φ = |ω₀|t + (AT/2π)(1 − cos 2πt/T).");
  } else {
    ui::formula(st.fonts.numbers, "ω = ω₀ constant: exact = exp(ω t)");
  }
  ImGui::TreePop();
}

// The exact tile shows ω(t) itself: a line from the centre along ω, long enough to clear the body
// and the path its tip has drawn — a cone when ω precesses, a line when only its rate wobbles.
glm::dvec3 IntegrationView::omega_tip(const float w[3]) {
  const glm::dvec3 v(w[0], w[1], w[2]);
  const double len = glm::length(v);
  return len > 1e-9 ? v * (std::min(1.25 + 0.2 * len, 1.75) / len) : v;
}

void IntegrationView::add_omega_arrow(render::FrameDesc& f) const {
  const auto tip = omega_tip;
  render::Trail path{kOmegaColor * glm::vec4(1, 1, 1, 0.5f), {}, 2.5f};
  const auto& hist = race.history();
  const std::size_t from = hist.size() > kTrail ? hist.size() - kTrail : 0;
  for (std::size_t i = from; i < hist.size(); ++i) path.points.push_back(tip(hist[i].omega));
  if (path.points.size() >= 2) f.trails.push_back(std::move(path));
  f.trails.push_back({kOmegaColor, {glm::dvec3(0.0), tip(race.last().omega)}, 8.0f});
}

// What the four tiles fit their camera to, one scale for all: for a constant ω the exact answer's
// whole turn exp(ω s)·q₀ (the orbit every method stays near), any pose when ω varies; and where ω's
// arrow reaches (its tip along the whole run ω(t), t ∈ [0, max_time], when ω varies). The points
// depend only on ω(t) and q₀, never on the time, so the camera holds still while the race runs and
// the damage-tracked window redraws only what moved. A drifting matrix grows out of that, as it should.
std::vector<FitPoint> IntegrationView::race_fit(float ui_scale) const {
  std::vector<FitPoint> fit;
  const double s = render::sizes::drawn_scale(ui_scale);
  const auto add_tip = [&](const glm::dvec3& w) {
    const float f[3] = {static_cast<float>(w.x), static_cast<float>(w.y), static_cast<float>(w.z)};
    fit.push_back({omega_tip(f), 6.0 * s});
  };
  const double rate = glm::length(race.omega);
  if (race.time_varying() || rate < 1e-9) {
    add_any_pose_fit(fit, render::sizes::kBodyAxisScale, ui_scale);
    const orient::PrecessingSpin<double> p = race.profile();
    for (double t = 0.0; t <= max_time; t += 0.1) add_tip(glm::dvec3(p(t)));  // (ω's path, as add_omega_arrow draws it)
    return fit;
  }
  constexpr int kPoses = 72;
  const glm::dvec3 axis = race.omega / rate;
  for (int k = 0; k < kPoses; ++k) {
    const double a = 2.0 * 3.14159265358979323846 * k / kPoses;
    const orient::Quat<double> turn{std::cos(a / 2), std::sin(a / 2) * axis.x, std::sin(a / 2) * axis.y, std::sin(a / 2) * axis.z};
    add_body_fit(fit, glm::dmat3(orient::matrix_from_quat(orient::hamilton(turn, race.start()))), true, ui_scale);
  }
  add_tip(race.omega);
  return fit;
}

bool IntegrationView::fit_cache_matches(float ui_scale) const {
  const orient::PrecessingSpin<double> p = race.profile(), &c = fit_cache_.profile;
  const orient::Quat<double> q = race.start(), &cq = fit_cache_.start;
  return fit_cache_.generation != 0 && fit_cache_.ui_scale == ui_scale && p.spin == c.spin && p.wobble == c.wobble &&
         p.period == c.period && p.precession == c.precession && q.w == cq.w && q.x == cq.x && q.y == cq.y && q.z == cq.z;
}

std::vector<Tile> IntegrationView::tiles(const AppState& st, int width, int height) const {
  std::vector<Tile> out(4);
  const IntegrationSample& s = race.last();
  const glm::dmat3 exact(orient::matrix_from_quat(race.exact()));
  const glm::dmat3 bodies[4] = {exact, glm::dmat3(race.matrix()), glm::dmat3(race.quat_body()),
                                glm::dmat3(race.euler_body())};
  const char* labels[4] = {race.time_varying() ? "exact  exp(tΩ)·exp(φ(t) u)" : "exact  exp(ω t)", "matrix  R ← R + h[ω]×R", "quaternion  q ← q + ½hωq",
                           "Euler angles  a ← a + hE⁻¹ω"};
  char notes[4][128];
  const glm::dvec3 wn = race.omega_now();
  ui::format(notes[0], sizeof notes[0], "t = %.2f s   ω (purple) = (%+.1f, %+.1f, %+.1f)", race.time(), wn.x, wn.y,
                wn.z);
  ui::format(notes[1], sizeof notes[1], "‖RᵀR − I‖ %.2e   error %.2f°%s", s.matrix_drift, s.matrix_error,
                race.reorthonormalize ? "   (re-orthonormalized)" : "");
  ui::format(notes[2], sizeof notes[2], "| ‖q‖ − 1 | %.2e   error %.2f°%s", s.quat_drift, s.quat_error,
                race.normalize ? "   (normalized)" : "");
  ui::format(notes[3], sizeof notes[3], "error %.2f°   %.1f° from gimbal lock%s", s.euler_error,
                s.euler_lock_distance, race.euler_blew_up() ? "   BLEW UP" : "");
  // (the cached points while ω(t) is the one they were sampled for; a setting changed since the last
  // update: sampled afresh, compared by the host)
  const float ui = st.ui_scale * st.content_scale;
  const bool cached = fit_cache_matches(ui);
  const std::vector<FitPoint> fresh = cached ? std::vector<FitPoint>{} : race_fit(ui);
  const std::vector<FitPoint>& fit = cached ? fit_cache_.points : fresh;
  for (int i = 0; i < 4; ++i) {
    Tile& t = out[static_cast<std::size_t>(i)];
    t.frame = tile_frame(st, width, height);
    t.frame.body = bodies[i];
    if (i > 0) t.frame.ghosts.push_back({exact, glm::vec3(0.5f, 0.5f, 0.55f), 0.25f});
    render::Trail tr;
    tr.points.assign(trail_[i].begin(), trail_[i].end());
    tr.color = kColor[i];
    tr.width_px = 4.0f;
    if (tr.points.size() >= 2) t.frame.trails.push_back(std::move(tr));
    if (i == 0) add_omega_arrow(t.frame);
    t.fit = fit;
    t.fit_generation = cached ? fit_cache_.generation : 0;
    t.label = labels[i];
    t.note = notes[i];
    t.color = kColor[i];
  }
  lay_out(out, width, height);
  return out;
}

void IntegrationView::state(nlohmann::json& out) const {
  const IntegrationSample& s = race.last();
  out["t"] = race.time();
  out["steps"] = race.steps();
  out["h"] = race.h;
  out["normalize"] = race.normalize;
  out["reorthonormalize"] = race.reorthonormalize;
  out["steps_per_second"] = steps_per_second;
  out["omega"] = {race.omega.x, race.omega.y, race.omega.z};
  out["wobble"] = race.wobble;
  out["period"] = race.period;
  out["precession"] = {race.precession.x, race.precession.y, race.precession.z};
  out["time_varying"] = race.time_varying();
  const glm::dvec3 wn = race.omega_now();
  out["omega_now"] = {wn.x, wn.y, wn.z};
  out["matrix_drift"] = s.matrix_drift;
  out["quat_drift"] = s.quat_drift;
  out["error_deg"] = {{"matrix", s.matrix_error}, {"quaternion", s.quat_error}, {"euler", s.euler_error}};
  out["euler_closest_lock_deg"] = race.closest_lock_deg();
  out["euler_blew_up"] = race.euler_blew_up();
  out["samples"] = race.history().size();  // one per step (fixed steps of simulated time)
  out["trail_points"] = trail_[0].size();
}

}  // namespace app::lecture

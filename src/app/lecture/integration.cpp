// The integration race: panel, animation and tiles (the maths is in integration_model.cpp).
#include "app/lecture/integration.hpp"

#include <algorithm>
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

namespace app::lecture {
namespace {

constexpr glm::vec4 kColor[4] = {{0.25f, 0.25f, 0.30f, 1.0f},   // exact
                                 {0.85f, 0.33f, 0.10f, 1.0f},   // matrix
                                 {0.10f, 0.35f, 0.85f, 1.0f},   // quaternion
                                 {0.15f, 0.55f, 0.20f, 1.0f}};  // Euler
ImU32 u32(glm::vec4 c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a)); }
const glm::dvec3 kNose{1.12, 0.0, 0.0};
constexpr std::size_t kTrail = 240;

}  // namespace

void IntegrationView::apply_preset(AppState& st, int i) {
  const auto& p = omega_presets();
  if (i < 0 || i >= static_cast<int>(p.size())) return;
  preset = i;
  race.omega = p[static_cast<std::size_t>(i)].omega;
  race.h = p[static_cast<std::size_t>(i)].h;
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
  if (!playing) return;
  step_debt_ += st.dt * steps_per_second;
  const int n = std::min(static_cast<int>(step_debt_), 400);
  step_debt_ -= n;
  if (n <= 0) return;
  race.step(n);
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

bool IntegrationView::key(AppState& st, int k, bool /*shift*/) {
  switch (k) {
    case GLFW_KEY_SPACE: playing = !playing; return true;
    case GLFW_KEY_HOME: race.reset(); for (auto& t : trail_) t.clear(); return true;
    case GLFW_KEY_M: race.reorthonormalize = !race.reorthonormalize; return true;
    case GLFW_KEY_Q: race.normalize = !race.normalize; return true;
    default: (void)st; return false;
  }
}

void IntegrationView::panel(AppState& st) {
  ui::heading("Numerical integration");
  ui::explain("Spin at a constant angular velocity ω with first-order steps of h in each representation. "
              "Matrix and quaternion drift off the rotations unless renormalized; Euler angles race and "
              "blow up near the singularity. The grey ghost is the exact answer exp(ω t).");
  const auto& presets = omega_presets();
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
  if (ImGui::BeginCombo("##omega_preset", presets[static_cast<std::size_t>(preset)].name)) {
    for (int i = 0; i < static_cast<int>(presets.size()); ++i)
      if (ImGui::Selectable(presets[static_cast<std::size_t>(i)].name, i == preset)) apply_preset(st, i);
    ImGui::EndCombo();
  }
  float w[3] = {static_cast<float>(race.omega.x), static_cast<float>(race.omega.y), static_cast<float>(race.omega.z)};
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.7f);
  if (ImGui::DragFloat3("ω rad/s", w, 0.01f, -5.0f, 5.0f, "%.2f")) race.omega = glm::dvec3(w[0], w[1], w[2]);
  float h = static_cast<float>(race.h);
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.7f);
  if (ImGui::SliderFloat("step h (s)", &h, 0.001f, 0.2f, "%.3f", ImGuiSliderFlags_Logarithmic)) race.h = h;
  ImGui::Checkbox("re-orthonormalize R  (M)", &race.reorthonormalize);
  ImGui::SameLine();
  ImGui::Checkbox("normalize q  (Q)", &race.normalize);
  const float third = (ImGui::GetContentRegionAvail().x - 2 * ImGui::GetStyle().ItemSpacing.x) / 3.0f;
  if (ImGui::Button(playing ? "pause  (Space)" : "play  (Space)", ImVec2(third, 0))) playing = !playing;
  ImGui::SameLine();
  if (ImGui::Button("restart  (Home)", ImVec2(third, 0))) key(st, GLFW_KEY_HOME, false);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(third);
  float sps = static_cast<float>(steps_per_second);
  if (ImGui::SliderFloat("##sps", &sps, 5.0f, 400.0f, "%.0f steps/s", ImGuiSliderFlags_Logarithmic)) steps_per_second = sps;
  ImGui::Text("t = %.2f s   %ld steps", race.time(), race.steps());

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
  PlotOptions po;
  po.log10 = true;
  po.y_min = -16.0f;
  po.y_max = 1.0f;
  po.height_em = 4.5f;
  po.y_label = "drift off the rotations (log scale) against time";
  multi_plot("drift", drift, po);
  PlotOptions pe;
  pe.y_min = 0.0f;
  pe.y_max = std::min(top * 1.1f, 180.0f);
  pe.height_em = 4.5f;
  pe.y_label = "angle from the exact rotation (°) against time";
  multi_plot("error", error, pe);
  const IntegrationSample& s = race.last();
  char buf[200];
  std::snprintf(buf, sizeof buf, "Euler %s: middle angle %.1f° from the lock now, closest %.2f°, worst error %.1f°",
                orient::to_string(race.seq).c_str(), s.euler_lock_distance, race.closest_lock_deg(),
                race.max_euler_error_deg());
  ui::explain(buf);
  if (race.euler_blew_up()) ImGui::TextColored(ui::kAlarm, "Euler integrator blew up at t = %.2f s (E singular)", race.euler_blow_up_time());
}

std::vector<Tile> IntegrationView::tiles(const AppState& st, int width, int height) const {
  std::vector<Tile> out(4);
  const IntegrationSample& s = race.last();
  const glm::dmat3 exact(orient::matrix_from_quat(race.exact()));
  const glm::dmat3 bodies[4] = {exact, glm::dmat3(race.matrix()), glm::dmat3(race.quat_body()),
                                glm::dmat3(race.euler_body())};
  const char* labels[4] = {"exact  exp(ω t)", "matrix  R ← R + h[ω]×R", "quaternion  q ← q + ½hωq",
                           "Euler angles  a ← a + hE⁻¹ω"};
  char notes[4][128];
  std::snprintf(notes[0], sizeof notes[0], "t = %.2f s, %ld steps of %.3f s", race.time(), race.steps(), race.h);
  std::snprintf(notes[1], sizeof notes[1], "‖RᵀR − I‖ %.2e   error %.2f°%s", s.matrix_drift, s.matrix_error,
                race.reorthonormalize ? "   (re-orthonormalized)" : "");
  std::snprintf(notes[2], sizeof notes[2], "| ‖q‖ − 1 | %.2e   error %.2f°%s", s.quat_drift, s.quat_error,
                race.normalize ? "   (normalized)" : "");
  std::snprintf(notes[3], sizeof notes[3], "error %.2f°   %.1f° from gimbal lock%s", s.euler_error,
                s.euler_lock_distance, race.euler_blew_up() ? "   BLEW UP" : "");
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
  out["omega"] = {race.omega.x, race.omega.y, race.omega.z};
  out["matrix_drift"] = s.matrix_drift;
  out["quat_drift"] = s.quat_drift;
  out["error_deg"] = {{"matrix", s.matrix_error}, {"quaternion", s.quat_error}, {"euler", s.euler_error}};
  out["euler_closest_lock_deg"] = race.closest_lock_deg();
  out["euler_blew_up"] = race.euler_blew_up();
}

}  // namespace app::lecture

// The interpolation race with more than two keys: piecewise SLERP beside SQUAD, the same t
// over the whole chain, and their angular speed and velocity at the keys.
// The maths is in interpolation_model.cpp and orient/interpolate.hpp (squad_keys).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>
#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "app/lecture/host.hpp"
#include "app/lecture/interpolation.hpp"
#include "app/lecture/plot.hpp"
#include "app/panel_widgets.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"
#include "render/scene_sizes.hpp"

namespace app::lecture {
namespace {

constexpr glm::vec4 kColor[2] = {{0.10f, 0.35f, 0.85f, 1.0f},   // piecewise SLERP: blue, as SLERP
                                 {0.80f, 0.40f, 0.00f, 1.0f}};  // SQUAD: dark orange
ImU32 u32(glm::vec4 c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a)); }
const glm::dvec3 kNose{1.12, 0.0, 0.0};

bool same(const std::vector<orient::Quat<double>>& a, const std::vector<orient::Quat<double>>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].w != b[i].w || a[i].x != b[i].x || a[i].y != b[i].y || a[i].z != b[i].z) return false;
  return true;
}

double max_of(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }

}  // namespace

void InterpolationView::apply_chain_preset(int i) {
  const auto& p = chain_presets();
  if (i < 0 || i >= static_cast<int>(p.size())) return;
  chain_preset = i;
  chain = p[static_cast<std::size_t>(i)].keys;
  t = 0.0;
  hold_ = 0.0;
}

const InterpolationView::ChainFigures& InterpolationView::chain_figures() const {
  if (!same(chain, cached_chain_) || chain_figures_.curves[0].deg_per_t.empty()) {
    for (SplineMethod m : kSplineMethods) {
      chain_figures_.curves[static_cast<std::size_t>(m)] = spline_speed_curve(m, chain, 200);
      chain_figures_.jumps[static_cast<std::size_t>(m)] = velocity_jumps(m, chain);
    }
    cached_chain_ = chain;
  }
  return chain_figures_;
}

// A drag turns the key nearest the current t (scrub to a key, then drag it), as keys A / B do.
bool InterpolationView::chain_drag(AppState& st, bool dragging) {
  if (!chain_mode || chain.size() < 2) return false;
  const double n = static_cast<double>(chain.size() - 1);
  if (dragging && chain_drag_key_ < 0) {
    chain_drag_key_ = std::clamp(static_cast<int>(std::lround(t * n)), 0, static_cast<int>(n));
    st.model.jump_to(chain[static_cast<std::size_t>(chain_drag_key_)]);
  }
  if (dragging) {
    chain[static_cast<std::size_t>(chain_drag_key_)] = st.model.rep().rotation();
    chain_preset = -1;
    t = chain_drag_key_ / n;
  } else {
    chain_drag_key_ = -1;
  }
  return true;
}

void InterpolationView::chain_panel(AppState& st) {
  ui::explain("Through more keys (each segment an equal share of t), piecewise SLERP's angular velocity "
              "jumps at every key: a kink in the trail, a step in the plot. SQUAD bends smoothly through "
              "the same keys; on a segment q₁ → q₂, h from 0 to 1:");
  ui::formula(st.fonts.numbers, "squad = slerp(a, b, 2h(1 − h))");
  ui::formula(st.fonts.numbers, "a = slerp(q₁, q₂, h),  b = slerp(s₁, s₂, h)");
  ui::formula(st.fonts.numbers, "s₂ = q₂ exp(−(log(q₂⁻¹q₃) + log(q₂⁻¹q₁))/4)");
  const auto& presets = chain_presets();
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
  if (ImGui::BeginCombo("##chain", chain_preset >= 0 ? presets[static_cast<std::size_t>(chain_preset)].name : "keys turned by hand")) {
    for (int i = 0; i < static_cast<int>(presets.size()); ++i)
      if (ImGui::Selectable(presets[static_cast<std::size_t>(i)].name, i == chain_preset)) apply_chain_preset(i);
    ImGui::EndCombo();
  }
  const float half = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) / 2.0f;
  if (ImGui::Button(playing ? "pause  (Space)" : "play  (Space)", ImVec2(half, 0))) playing = !playing;
  ImGui::SameLine();
  ui::slider_value("##dur", duration, 1.0, 12.0, "%.0f s a segment", half);
  if (ui::slider_value("##t", t, 0.0, 1.0, "t = %.3f  (← →)", ImGui::GetContentRegionAvail().x)) playing = false;
  ui::explain("A drag turns the key nearest t.");

  panel_anchor(st, kFocusChainPlot);  // the SQUAD step points at the plot and the ω-jump table
  const ChainFigures& f = chain_figures();
  std::vector<PlotSeries> series;
  float top = 1.0f;
  for (SplineMethod m : kSplineMethods) {
    const SpeedCurve& c = f.curves[static_cast<std::size_t>(m)];
    top = std::max(top, static_cast<float>(c.max));
    series.push_back({c.deg_per_t, u32(kColor[static_cast<int>(m)]), spline_name(m)});
  }
  PlotOptions po;
  po.y_min = 0.0f;
  po.y_max = top * 1.15f;
  po.cursor = static_cast<float>(t);
  po.height_em = 6.5f;
  char label[96];
  ui::format(label, sizeof label, "angular speed (° per unit t); a key every %.3g of t",
                1.0 / static_cast<double>(std::max<std::size_t>(chain.size(), 2) - 1));
  po.y_label = label;
  multi_plot("chain_speed", series, po);
  if (ImGui::BeginTable("chain_ratios", 3, ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_BordersInnerH)) {
    ImGui::TableSetupColumn("method");
    ImGui::TableSetupColumn("speed °/t");  // (short: a 1024 px projector's panel clipped the cells)
    ImGui::TableSetupColumn("ω jump");
    ImGui::TableHeadersRow();
    for (SplineMethod m : kSplineMethods) {
      const std::size_t i = static_cast<std::size_t>(m);
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      const glm::vec4 col = kColor[i];
      ui::text_colored(ImVec4(col.r, col.g, col.b, 1), "%s", spline_name(m));
      ImGui::TableNextColumn();
      ui::text("%.0f … %.0f", f.curves[i].min, f.curves[i].max);
      ImGui::TableNextColumn();
      ui::text("≤ %.1f %%", 100.0 * max_of(f.jumps[i]));
    }
    ImGui::EndTable();
  }
  ui::explain("speed: min … max in ° per unit t. ω jump: |ω\u00a0after\u00a0−\u00a0ω\u00a0before| at a key over the mean "
              "speed; 0: continuous (C¹).");
}

const std::vector<FitPoint>& InterpolationView::chain_fit(float ui_scale) const {
  FitCache& c = chain_fit_;
  if (c.ui_scale == ui_scale && same(c.chain, chain)) return c.points;  // (~300 spline evaluations: not every frame)
  c = FitCache{{}, chain, false, ui_scale, {}};
  const double s = render::sizes::drawn_scale(ui_scale);
  for (SplineMethod m : kSplineMethods) {
    for (int i = 0; i <= 48; ++i)
      add_body_fit(c.points, glm::dmat3(orient::matrix_from_quat(spline_at(m, chain, i / 48.0))), true, ui_scale);
    for (const glm::dvec3& p : spline_nose_path(m, chain, 1.0, 97, kNose)) c.points.push_back({p, 5.0 * s});
  }
  return c.points;
}

std::vector<Tile> InterpolationView::chain_tiles(const AppState& st, int width, int height) const {
  std::vector<Tile> out;
  const ChainFigures& f = chain_figures();
  for (SplineMethod m : kSplineMethods) {
    const std::size_t i = static_cast<std::size_t>(m);
    const glm::vec4 col = kColor[i];
    Tile tile;
    tile.frame = tile_frame(st, width, height);
    // Two tall tiles: the camera as close as the whole chain allows — both methods' axis tips
    // (their letters beside them) and nose paths at every t inside the narrow tiles (the wing's
    // "y" left the tile) — so playing it does not zoom.
    tile.fit = chain_fit(tile.frame.ui_scale);
    tile.frame.body = glm::dmat3(orient::matrix_from_quat(spline_at(m, chain, t)));
    for (const orient::Quat<double>& k : chain)
      tile.frame.ghosts.push_back({glm::dmat3(orient::matrix_from_quat(k)), glm::vec3(0.55f, 0.55f, 0.6f), 0.12f});
    render::Trail full{glm::vec4(glm::vec3(col), 0.28f), spline_nose_path(m, chain, 1.0, 241, kNose), 3.0f};
    render::Trail done{col, spline_nose_path(m, chain, t, 241, kNose), 5.0f};
    tile.frame.trails = {std::move(full), std::move(done)};
    tile.label = spline_name(m);
    tile.color = col;
    const int s = std::clamp(static_cast<int>(std::lround(t * 199.0)), 0, 199);
    char buf[128];
    ui::format(buf, sizeof buf, "%zu keys   %.0f °/t now   ω jumps up to %.1f %% at a key", chain.size(),
                  f.curves[i].deg_per_t[static_cast<std::size_t>(s)], 100.0 * max_of(f.jumps[i]));
    tile.note = buf;
    out.push_back(std::move(tile));
  }
  lay_out(out, width, height);
  return out;
}

void InterpolationView::chain_state(nlohmann::json& out) const {
  const ChainFigures& f = chain_figures();
  nlohmann::json& c = out["chain"];
  c["keys"] = chain.size();
  for (SplineMethod m : kSplineMethods) {
    const std::size_t i = static_cast<std::size_t>(m);
    c[spline_name(m)] = {{"min", f.curves[i].min}, {"max", f.curves[i].max}, {"max_velocity_jump", max_of(f.jumps[i])}};
  }
}

}  // namespace app::lecture

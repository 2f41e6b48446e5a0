// The interpolation race: panel, animation and tiles (the maths is in interpolation_model.cpp).
#include "app/lecture/interpolation.hpp"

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
#include "app/lecture/plot.hpp"
#include "orient/euler_sequence.hpp"
#include "orient/quaternion.hpp"
#include "render/scene_sizes.hpp"

namespace app::lecture {
namespace {

// The slide's weights of the keys at t, q(t) = w_A·A + w_B·B (shown as w_A, w_B) (B on A's side when the race takes the
// shortest way): SLERP's w_A = sin((1−t)θ)/sin θ, w_B = sin(tθ)/sin θ with cos θ = A·B; LERP's 1 − t
// and t, which NLERP then divides by the result's norm (orient/interpolate.hpp computes q(t)).
struct Weights {
  const char* formula = nullptr;  // the slide's formula, as the tile shows it (its β is the race's t)
  double a = 0, b = 0;
  double theta = 0;  // θ = arccos(A·B), radians
};

Weights weights(Method m, const InterpolationKeys& k, double t) {
  double d = orient::dot(k.a, k.b);
  if (k.shortest) d = std::abs(d);
  const double theta = std::acos(std::clamp(d, -1.0, 1.0));
  if (m == Method::Slerp && std::sin(theta) > 1e-9)
    return {"q = (sin((1−β)θ) A + sin(βθ) B) / sin θ",
            std::sin((1.0 - t) * theta) / std::sin(theta), std::sin(t * theta) / std::sin(theta), theta};
  if (m == Method::Nlerp) {
    const double norm = std::sqrt((1 - t) * (1 - t) + t * t + 2 * (1 - t) * t * d);  // ‖(1−β)A + βB‖
    return {"q = ((1−β) A + β B) / ‖(1−β) A + β B‖", (1 - t) / norm, t / norm, theta};
  }
  return {};
}

}  // namespace
namespace {

ImU32 u32(glm::vec4 c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a)); }

bool same(const orient::Quat<double>& a, const orient::Quat<double>& b) {
  return a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z;
}

const glm::dvec3 kNose{1.12, 0.0, 0.0};  // just past the airplane's nose tip

// A short dash across the path at t = 0, 0.1, …, 1 of a path sampled at t = i/100: a dot on the trail.
std::vector<render::Trail> equal_t_ticks(const std::vector<glm::dvec3>& path, glm::vec4 col) {
  std::vector<render::Trail> out;
  if (path.size() != 101) return out;
  const glm::vec4 dark(glm::vec3(col) * 0.55f, 1.0f);
  for (std::size_t i = 0; i <= 100; i += 10) {
    const glm::dvec3 along = path[std::min<std::size_t>(i + 1, 100)] - path[i == 0 ? 0 : i - 1];
    const double len = glm::length(along);
    const glm::dvec3 d = len > 1e-9 ? along * (0.008 / len) : glm::dvec3(0.0);  // (short: a dot, not a dash)
    out.push_back({dark, {path[i] - d, path[i] + d}, 10.0f});
  }
  return out;
}

}  // namespace

// A method's axis tips (their letters beside them) and nose path at every t inside its tile, so
// playing it does not zoom and no label leaves the tile; matrix lerp beside SLERP (pair) share one
// fit, so the squash reads against SLERP's airplane at the same scale.
const std::vector<FitPoint>& InterpolationView::race_fit(Method method, float ui_scale) const {
  FitCache& c = race_fit_[static_cast<std::size_t>(method)];
  if (c.ui_scale == ui_scale && c.pair == pair && same(c.keys.a, keys.a) && same(c.keys.b, keys.b) &&
      c.keys.shortest == keys.shortest && c.keys.seq == keys.seq)
    return c.points;
  c = FitCache{keys, {}, pair, ui_scale, {}};
  const double s = render::sizes::drawn_scale(ui_scale);
  for (Method m : kMethods) {
    if (pair ? m != Method::MatrixLerp && m != Method::Slerp : m != method) continue;
    for (int i = 0; i <= 16; ++i) add_body_fit(c.points, glm::dmat3(body_at(m, keys, i / 16.0)), true, ui_scale);
    for (const glm::dvec3& p : nose_path(m, keys, 1.0, 49, kNose)) c.points.push_back({p, 5.0 * s});
  }
  return c.points;
}


void InterpolationView::apply_preset(int i) {
  const auto& p = key_presets();
  if (i < 0 || i >= static_cast<int>(p.size())) return;
  preset = i;
  keys.a = p[static_cast<std::size_t>(i)].a;
  keys.b = p[static_cast<std::size_t>(i)].b;
  t = 0.0;
  hold_ = 0.0;
}

void InterpolationView::enter(AppState& st) {
  if (!entered_) apply_preset(0);
  if (chain.empty()) apply_chain_preset(0);
  entered_ = true;
  keys.seq = st.rep.sequence();
}

const std::array<SpeedCurve, 4>& InterpolationView::curves() const {
  const bool changed = !cache_valid_ || !same(keys.a, cached_keys_.a) || !same(keys.b, cached_keys_.b) ||
                       keys.shortest != cached_keys_.shortest || keys.seq != cached_keys_.seq;
  if (changed) {
    for (Method m : kMethods) curves_[static_cast<std::size_t>(m)] = speed_curve(m, keys, 101);
    cached_keys_ = keys;
    cache_valid_ = true;
  }
  return curves_;
}

void InterpolationView::update(AppState& st) {
  keys.seq = st.rep.sequence();  // the Euler lerp uses the sequence selected in the app
  // A drag in the 3D view turns the chosen key: the app's arcball turns its orientation, which
  // starts at the key and is copied back into it while the drag lasts.
  const bool dragging = st.arcball.dragging();
  if (!chain_drag(st, dragging)) {
    orient::Quat<double>& k = drag_key == 0 ? keys.a : keys.b;
    if (dragging && !was_dragging_) {
      st.rep.set_rotation(k);
      st.shown = st.shown_target = st.rep.rotation();
    }
    if (dragging) {
      k = st.rep.rotation();
      preset = -1;
      t = drag_key == 0 ? 0.0 : 1.0;  // show the key being turned
    }
  }
  was_dragging_ = dragging;
  if (!playing || dragging) return;
  if (t >= 1.0) {
    hold_ += st.dt;
    if (hold_ >= kHoldAtEnd) {
      t = 0.0;
      hold_ = 0.0;
    }
    return;
  }
  // Two keys: `duration` from A to B; a chain: `duration` a segment.
  const double span = chain_mode ? duration * static_cast<double>(std::max<std::size_t>(chain.size(), 2) - 1) : duration;
  t = std::min(1.0, t + st.dt / std::max(span, 0.1));
}

std::vector<KeyBinding> InterpolationView::bindings() {
  std::vector<KeyBinding> b{
      {{GLFW_KEY_SPACE}, playing ? "Space: pause" : "Space: play", [this](AppState&, bool) { playing = !playing; }},
      {{GLFW_KEY_LEFT}, "", [this](AppState&, bool) { playing = false; t = std::max(0.0, t - 0.05); }},
      {{GLFW_KEY_RIGHT}, "← →: step t", [this](AppState&, bool) { playing = false; t = std::min(1.0, t + 0.05); }},
      {{GLFW_KEY_HOME}, "Home: t = 0", [this](AppState&, bool) { t = 0.0; hold_ = 0.0; }}};
  if (!chain_mode) {  // (the chain's keys are turned by dragging)
    b.push_back({{GLFW_KEY_A}, "", [this](AppState& st, bool) { keys.a = st.rep.rotation(); preset = -1; }});
    b.push_back({{GLFW_KEY_B}, "A / B: key ← current", [this](AppState& st, bool) { keys.b = st.rep.rotation(); preset = -1; }});
    b.push_back({{GLFW_KEY_N}, keys.shortest ? "N: the long way" : "N: shortest arc",
                 [this](AppState&, bool) { keys.shortest = !keys.shortest; }});
  }
  b.push_back({{GLFW_KEY_K}, chain_mode ? "K: two keys" : "K: more keys", [this](AppState&, bool) {
                 chain_mode = !chain_mode;
                 t = 0.0;
                 hold_ = 0.0;
               }});
  return b;
}

std::vector<std::string> InterpolationView::mouse_hints() const {
  std::vector<std::string> m = View::mouse_hints();
  m.insert(m.begin(), chain_mode ? "drag: turn the key nearest t" : drag_key == 0 ? "drag: turn key A" : "drag: turn key B");
  return m;
}

void InterpolationView::panel(AppState& st) {
  ui::heading("Interpolating rotations");
  if (ImGui::Checkbox("more keys: piecewise SLERP vs SQUAD  (K)", &chain_mode)) t = hold_ = 0.0;
  if (chain_mode) {
    chain_panel(st);
    return;
  }
  ui::explain("Four ways from key A to key B at the same t. Matrix lerp is not a rotation (the slide's "
              "\"NO!\"), Euler lerp depends on the sequence, NLERP speeds up in the middle, SLERP keeps a "
              "constant angular speed along the great arc.");
  ImGui::Checkbox("only matrix lerp beside SLERP, larger", &pair);
  ImGui::Checkbox("SLERP beside its arc figure", &arc_figure);
  const auto& presets = key_presets();
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
  if (ImGui::BeginCombo("##preset", preset >= 0 ? presets[static_cast<std::size_t>(preset)].name : "keys set by hand")) {
    for (int i = 0; i < static_cast<int>(presets.size()); ++i)
      if (ImGui::Selectable(presets[static_cast<std::size_t>(i)].name, i == preset)) apply_preset(i);
    ImGui::EndCombo();
  }
  const float half = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) / 2.0f;
  if (ImGui::Button("A ← current  (A)", ImVec2(half, 0))) key(st, GLFW_KEY_A, false);
  ImGui::SameLine();
  if (ImGui::Button("B ← current  (B)", ImVec2(half, 0))) key(st, GLFW_KEY_B, false);
  ImGui::TextUnformatted("drag turns");
  ImGui::SameLine();
  ImGui::RadioButton("key A", &drag_key, 0);
  ImGui::SameLine();
  ImGui::RadioButton("key B", &drag_key, 1);

  if (ImGui::Button(playing ? "pause  (Space)" : "play  (Space)", ImVec2(half, 0))) playing = !playing;
  ImGui::SameLine();
  ui::slider_value("##dur", duration, 1.0, 12.0, "%.0f s A→B", half);
  if (ui::slider_value("##t", t, 0.0, 1.0, "t = %.3f  (← →)", ImGui::GetContentRegionAvail().x)) playing = false;
  ImGui::Checkbox("shortest arc  (N)", &keys.shortest);
  char buf[160];
  ui::format(buf, sizeof buf, "arc %.0f°%s", arc_angle(keys) * 180.0 / 3.14159265358979, keys.shortest ? "" : ": −q_B, the long way");
  ui::same_line_if_fits(ImGui::CalcTextSize(buf).x);
  ui::text_colored(keys.shortest ? ui::kMuted : ui::kWarn, "%s", buf);
  if (ImGui::IsItemHovered() || !keys.shortest)
    ui::explain("q and −q are the same rotation. Using −q_B turns by 360° − θ the other way round "
                "(slide \"Quaternion Negation\"): SLERP and NLERP take the long way.");

  // Angular speed against t, per method, with the measured max/min ratio.
  panel_anchor(st, kFocusSpeedPlot);  // slide "SLERP" points at the plot and the max/min table
  const auto& cs = curves();
  std::vector<PlotSeries> series;
  // The y range fits the rotations' curves; matrix lerp's (its nearest rotation's) speed can peak
  // far higher and is clipped at the top rather than flattening NLERP's bump.
  float top = 1.0f;
  for (Method m : kMethods) {
    const SpeedCurve& c = cs[static_cast<std::size_t>(m)];
    if (m != Method::MatrixLerp) top = std::max(top, static_cast<float>(c.max));
    series.push_back({c.deg_per_t, u32(kMethodColor[static_cast<int>(m)]), method_name(m)});
  }
  top = std::max(top * 1.15f, static_cast<float>(cs[static_cast<std::size_t>(Method::Slerp)].mean) * 1.6f);
  PlotOptions po;
  po.y_min = 0.0f;
  po.y_max = top;
  po.cursor = static_cast<float>(t);
  po.height_em = 6.5f;
  po.y_label = "angular speed (° per unit t) against t";
  multi_plot("speed", series, po);
  // A clipped curve's flat top would read as "constant speed": say that it leaves the plot.
  const double matrix_peak = cs[static_cast<std::size_t>(Method::MatrixLerp)].max;
  if (matrix_peak > top) ui::text_colored(ui::kWarn, "matrix lerp leaves the plot: peak %.0f°", matrix_peak);
  if (ImGui::BeginTable("ratios", 3, ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_BordersInnerH)) {
    ImGui::TableSetupColumn("method");
    ImGui::TableSetupColumn("speed min…max");
    ImGui::TableSetupColumn("max/min");
    ImGui::TableHeadersRow();
    for (Method m : kMethods) {
      const SpeedCurve& c = cs[static_cast<std::size_t>(m)];
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      const glm::vec4 col = kMethodColor[static_cast<int>(m)];
      ui::text_colored(ImVec4(col.r, col.g, col.b, 1), "%s", method_name(m));
      ImGui::TableNextColumn();
      ui::text("%.0f … %.0f °", c.min, c.max);
      ImGui::TableNextColumn();
      if (std::isfinite(c.ratio)) ui::text("%.3f", c.ratio);
      else ImGui::TextUnformatted("∞");
    }
    ImGui::EndTable();
  }
  const std::string seq = orient::to_string(keys.seq);
  ui::format(buf, sizeof buf, "Euler lerp in %s (the sequence selected under Explore). Matrix lerp's speed is that of "
                "its nearest rotation.", seq.c_str());
  ui::explain(buf);
}

std::vector<Tile> InterpolationView::tiles(const AppState& st, int width, int height) const {
  if (chain_mode) return chain_tiles(st, width, height);
  std::vector<Tile> out;
  const auto& cs = curves();
  for (Method m : kMethods) {
    if (pair && m != Method::MatrixLerp && m != Method::Slerp) continue;
    if (arc_figure && !pair && m != Method::Slerp) continue;
    Tile tile;
    tile.frame = tile_frame(st, width, height);
    tile.fit = race_fit(m, tile.frame.ui_scale);
    tile.frame.body = glm::dmat3(body_at(m, keys, t));
    const glm::vec4 col = kMethodColor[static_cast<int>(m)];
    // The keys as ghosts: A greyish, B tinted with the method's colour. Not beside matrix lerp
    // alone: the keys are full-size airplanes at the same place and would cover the squashed one;
    // the trails' ends show the keys (matrix lerp's nose on the chord, SLERP's on the arc).
    if (!pair) {
      tile.frame.ghosts.push_back({glm::dmat3(body_at(m, keys, 0.0)), glm::vec3(0.55f, 0.55f, 0.6f), 0.22f});
      tile.frame.ghosts.push_back({glm::dmat3(body_at(m, keys, 1.0)), glm::vec3(col), 0.22f});
    }
    // The nose tip's path: the whole way faint, the part travelled bright, and a tick at every
    // tenth of t — equal-t ticks evenly spaced along SLERP's arc, bunched at NLERP's ends (slide
    // "Quaternion Interpolations": its speed is not constant, faster in the middle).
    render::Trail full;
    full.points = nose_path(m, keys, 1.0, 101, kNose);
    full.color = glm::vec4(glm::vec3(col), 0.28f);
    full.width_px = 3.0f;
    render::Trail done;
    done.points = nose_path(m, keys, t, 101, kNose);
    done.color = col;
    done.width_px = 5.0f;
    std::vector<render::Trail> ticks = equal_t_ticks(full.points, col);
    tile.frame.trails = {std::move(full), std::move(done)};
    if (!pair) tile.frame.trails.insert(tile.frame.trails.end(), ticks.begin(), ticks.end());
    tile.label = method_name(m);
    tile.color = col;
    char buf[256];
    if (m == Method::MatrixLerp) {
      const Squash s = squash_at(m, keys, t);
      ui::format(buf, sizeof buf, "det %.2f   ‖MᵀM − I‖ %.2f%s", s.det, s.orthonormality_error,
                    s.orthonormality_error > 0.05 ? "  not a rotation" : "");
    } else {
      const SpeedCurve& c = cs[static_cast<std::size_t>(m)];
      const int i = std::clamp(static_cast<int>(std::lround(t * 100.0)), 0, 100);
      // NLERP and SLERP: the slide's formula and its live weights (the step's point in the view).
      if (const Weights w = weights(m, keys, t); w.formula != nullptr)
        ui::format(buf, sizeof buf, "%s\nβ\u00a0%.2f   θ\u00a0%.0f°   w_A\u00a0%.2f   w_B\u00a0%.2f   max/min\u00a0%.2f", w.formula, t,
                   w.theta * 180.0 / 3.14159265358979, w.a, w.b, c.ratio);
      else
        ui::format(buf, sizeof buf, "%.0f °/t now   max/min %.2f", c.deg_per_t[static_cast<std::size_t>(i)], c.ratio);
    }
    tile.note = buf;
    out.push_back(std::move(tile));
  }
  lay_out(out, width, height);
  if (arc_figure && !pair) out[0].frame.width = std::max(1, static_cast<int>(width * kArcTileShare));  // (draw_board: the rest)
  return out;
}

void InterpolationView::state(nlohmann::json& out) const {
  const auto& cs = curves();
  out["t"] = t;
  out["playing"] = playing;
  out["shortest"] = keys.shortest;
  out["arc_deg"] = arc_angle(keys) * 180.0 / 3.14159265358979;
  out["keys"] = {{"a", {keys.a.w, keys.a.x, keys.a.y, keys.a.z}}, {"b", {keys.b.w, keys.b.x, keys.b.y, keys.b.z}}};
  for (Method m : kMethods) {
    const SpeedCurve& c = cs[static_cast<std::size_t>(m)];
    out["speed"][method_name(m)] = {{"min", c.min}, {"max", c.max}, {"max_deviation", c.max_deviation}};
  }
  out["matrix_lerp_det_now"] = squash_at(Method::MatrixLerp, keys, t).det;
  out["pair"] = pair;
  out["arc_figure"] = arc_figure;
  out["chain_mode"] = chain_mode;
  if (chain_mode) chain_state(out);
}

}  // namespace app::lecture

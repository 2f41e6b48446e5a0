// The comparison view: the compare table with bars, and the four formats side by side.
#include "app/lecture/comparison.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iterator>

#include <imgui.h>
#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "app/panel_widgets.hpp"
#include "orient/axis_angle.hpp"
#include "orient/convert.hpp"
#include "orient/euler.hpp"
#include "orient/quat_matrix.hpp"
#include "render/scene_sizes.hpp"

namespace app::lecture {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
constexpr glm::vec4 kRepColor[4] = {{0.85f, 0.33f, 0.10f, 1.0f}, {0.15f, 0.55f, 0.20f, 1.0f},
                                    {0.55f, 0.20f, 0.70f, 1.0f}, {0.10f, 0.35f, 0.85f, 1.0f}};

// One criterion: a value per representation (absent: "—"), how to print it; smaller is better.
struct Row {
  const char* name;
  std::function<std::optional<double>(const measure::RepresentationFigures&)> value;
  const char* format;
};

const std::vector<Row>& rows() {
  static const std::vector<Row> r{
      {"numbers", [](const measure::RepresentationFigures& f) { return std::optional<double>(f.numbers); }, "%.0f"},
      {"compose ops",
       [](const measure::RepresentationFigures& f) {
         return std::optional<double>(static_cast<double>(f.compose.counted.mul + f.compose.counted.add));
       },
       "%.0f"},
      {"compose ns", [](const measure::RepresentationFigures& f) { return std::optional<double>(f.compose.ns); }, "%.1f"},
      {"rotate ops",
       [](const measure::RepresentationFigures& f) {
         return std::optional<double>(static_cast<double>(f.rotate.counted.mul + f.rotate.counted.add));
       },
       "%.0f"},
      {"rotate ns", [](const measure::RepresentationFigures& f) { return std::optional<double>(f.rotate.ns); }, "%.1f"},
      {"→ matrix ops",
       [](const measure::RepresentationFigures& f) {
         return std::optional<double>(static_cast<double>(f.to_matrix.mul + f.to_matrix.add));
       },
       "%.0f"},
      {"interp. dev. %",
       [](const measure::RepresentationFigures& f) {
         return f.interpolation.speed_deviation ? std::optional<double>(*f.interpolation.speed_deviation * 100.0)
                                                : std::nullopt;
       },
       "%.1f"},
      {"integr. error °",
       [](const measure::RepresentationFigures& f) {
         return f.integration.angle_error ? std::optional<double>(*f.integration.angle_error * kRadToDeg) : std::nullopt;
       },
       "%.3g"},
      {"integr. drift",
       [](const measure::RepresentationFigures& f) { return f.integration.drift; }, "%.2g"},
  };
  return r;
}

}  // namespace

void ComparisonView::measure() {
#ifdef __EMSCRIPTEN__
  // The browser page runs on one thread, which has no second thread to measure on: it measures at
  // once, holding that frame for the timing budget.
  result_ = std::make_shared<const measure::Comparison>(measure::measure_comparison(0.2));
#else
  if (pending_.valid()) return;
  pending_ = std::async(std::launch::async, [] { return measure::measure_comparison(0.2); });
#endif
}

void ComparisonView::wait() {
  if (pending_.valid()) result_ = std::make_shared<const measure::Comparison>(pending_.get());
}

bool ComparisonView::set_up(AppState& st, const ViewSetup& setup) {
  const auto* c = std::get_if<ComparisonSetup>(&setup);
  if (!c) return View::set_up(st, setup);
  table_in_view = c->table_in_view;
  return true;
}

void ComparisonView::enter(AppState& st) {
  table_in_view = false;  // (the comparison step sets it)
  // Goldens (the offscreen lecture frames: no window, --fixed-dt 1/60) must give the same pixels
  // every run: counted figures only, the measured ns left out. The window measures, under
  // --fixed-dt too: a docs figure (scripts/lecture-screenshots.sh) shows this machine's real
  // times — only those digits vary run to run — and measures at once, blocking the step's first
  // frame for the timing budget, so the table is complete at the same frame count every run.
  timed_ = st.options.comparison_times && (!st.options.fixed_dt || st.window != nullptr);
  if (st.options.fixed_dt && !result_)
    result_ = std::make_shared<const measure::Comparison>(measure::measure_comparison(timed_ ? 0.2 : 0.0));
  if (!result_) measure();
}

void ComparisonView::update(AppState& /*st*/) {
  if (pending_.valid() && pending_.wait_for(std::chrono::seconds(0)) == std::future_status::ready)
    result_ = std::make_shared<const measure::Comparison>(pending_.get());
}

void ComparisonView::panel(AppState& st) {
  ui::heading("Comparing the four formats");
  ui::explain("The lecture's criteria, measured now on this machine by the same code as `orientlab compare`: "
              "operations counted by running the library on a counting scalar, times from a timing loop. "
              "Each bar is scaled to its row's largest value — shorter is better. ops = multiplications + "
              "additions; dev. = max |speed/mean − 1|; error = angle from the exact spin.");
  if (!result_) {
    ui::text_colored(ui::kWarn, "measuring on this machine…");
    return;
  }
  const measure::Comparison& c = *result_;
  const int n = static_cast<int>(c.reps.size());
  if (ImGui::BeginTable("compare", n + 1, ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_SizingStretchProp)) {
    // The criteria's column as wide as its longest name (stretched, a 1024 px projector's panel cut
    // them: "interp. dev. 9", "axis-a…"); the four value columns share the rest.
    float names = ImGui::CalcTextSize("criterion").x;
    for (const Row& r : rows()) names = std::max(names, ImGui::CalcTextSize(r.name).x);
    ImGui::TableSetupColumn("criterion", ImGuiTableColumnFlags_WidthFixed, names);
    static const char* kShort[4] = {"matrix", "Euler", "axis-ang.", "quat"};  // compare's order
    for (int i = 0; i < n; ++i)
      ImGui::TableSetupColumn(n == 4 ? kShort[i] : c.reps[static_cast<std::size_t>(i)].title.c_str(), 0, 1.0f);
    ImGui::TableHeadersRow();
    for (const Row& r : rows()) {
      double top = 0;
      for (const auto& f : c.reps)
        if (auto v = r.value(f)) top = std::max(top, std::abs(*v));
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(r.name);
      for (int i = 0; i < n; ++i) {
        ImGui::TableNextColumn();
        const auto v = r.value(c.reps[static_cast<std::size_t>(i)]);
        if (!v || (!timed_ && std::strstr(r.name, " ns") != nullptr)) {
          ui::text_colored(ui::kMuted, "—");
          continue;
        }
        // The bar under the number (behind it, it hid digits): this criterion's value relative to its worst.
        const ImVec2 p = ImGui::GetCursorScreenPos();
        const float w = ImGui::GetContentRegionAvail().x, h = ImGui::GetTextLineHeight();
        const float frac = top > 0 ? static_cast<float>(std::abs(*v) / top) : 0.0f;
        const glm::vec4 col = kRepColor[i % 4];
        const float bar = std::max(2.0f, h * 0.16f);
        ui::text(r.format, ui::shown(*v, r.format));
        ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(p.x, p.y + h), ImVec2(p.x + w * frac, p.y + h + bar),
                                                  ImGui::ColorConvertFloat4ToU32(ImVec4(col.r, col.g, col.b, 0.85f)));
        ImGui::Dummy(ImVec2(0.0f, bar));
      }
    }
    ImGui::EndTable();
  }
  char timing[64];
  ui::format(timing, sizeof timing, "Timing loops: %.2f s.", c.setup.timing_seconds);
  char buf[320];
  ui::format(buf, sizeof buf,
                "Interpolation: %.0f° between the keys, %d samples (quaternion: SLERP). Integration: ω = (%.1f, %.1f, %.1f) "
                "rad/s, %d steps of %.2f s, not renormalized. %s",
                c.setup.interpolate_angle * kRadToDeg, c.setup.speed_samples, ui::shown(c.setup.omega[0], 1),
                ui::shown(c.setup.omega[1], 1), ui::shown(c.setup.omega[2], 1), c.setup.steps, c.setup.dt,
                timed_ ? timing : "Times: not measured in reproducible (golden) frames.");
  ui::explain(buf);
  if (timed_ && ImGui::Button("measure again")) measure();
  (void)st;
}

std::vector<std::string> ComparisonView::mouse_hints() const {
  std::vector<std::string> m = View::mouse_hints();
  m.insert(m.begin(), "drag: turn");
  return m;
}

namespace {

// What the lecture says of each format beyond the measured rows (slides "Euler Angles", "Quaternion
// Negation", "Interpolating Rotations", "Quaternion Interpolations" and the criteria's integration):
// a word a format, in compare's order (matrix, Euler, axis-angle, quaternion); `bad` draws it red.
struct Quality {
  const char* name;
  const char* cells[4];
  bool bad[4];
};
constexpr Quality kQualities[] = {
    {"singular at", {"none", "lock", "θ = 0", "none"}, {false, true, true, false}},
    {"values a pose", {"1", "many", "2", "2: ±q"}, {false, true, false, false}},
    {"interpolation", {"NO!", "uneven", "uneven", "SLERP"}, {true, true, true, false}},
    {"drift repair", {"re-orth.", "—", "—", "renorm."}, {false, false, false, false}},
};

}  // namespace

float ComparisonView::draw_table(ImDrawList* dl, ImFont* font, float size, float x0, float y0, float x1, float y1) const {
  if (!result_) return 0.0f;
  const measure::Comparison& c = *result_;
  const int n = static_cast<int>(c.reps.size());
  static const char* kShort[4] = {"matrix", "Euler", "axis-ang.", "quat"};  // compare's order
  float names = font->CalcTextSizeA(size, 1e9f, 0.0f, "criterion").x;
  for (const Row& r : rows()) names = std::max(names, font->CalcTextSizeA(size, 1e9f, 0.0f, r.name).x);
  if (n == 4)
    for (const Quality& q : kQualities) names = std::max(names, font->CalcTextSizeA(size, 1e9f, 0.0f, q.name).x);
  const float gap = size * 0.6f, col = (x1 - x0 - names - gap) / static_cast<float>(std::max(n, 1));
  const float row_h = size * 1.6f, bar = std::max(2.0f, size * 0.14f);
  const ImU32 ink = IM_COL32(25, 25, 30, 255), muted = IM_COL32(120, 120, 130, 255);
  const std::size_t all_rows = rows().size() + (n == 4 ? std::size(kQualities) : 0);
  const float bottom = std::min(y0 + row_h * (1.0f + static_cast<float>(all_rows)), y1 + row_h * 0.5f);
  dl->AddRectFilled(ImVec2(x0 - gap * 0.5f, y0 - gap * 0.5f), ImVec2(x1 + gap * 0.5f, bottom + gap * 0.5f),
                    IM_COL32(255, 255, 255, 235), gap * 0.5f);
  float y = y0;
  dl->AddText(font, size, ImVec2(x0, y), muted, "criterion");
  for (int i = 0; i < n; ++i) {
    const glm::vec4 k = kRepColor[i % 4];
    dl->AddText(font, size, ImVec2(x0 + names + gap + col * static_cast<float>(i), y),
                ImGui::ColorConvertFloat4ToU32(ImVec4(k.r, k.g, k.b, 1.0f)), n == 4 ? kShort[i] : c.reps[static_cast<std::size_t>(i)].title.c_str());
  }
  for (const Row& r : rows()) {
    y += row_h;
    if (y + row_h > y1 + row_h * 0.5f) break;  // (a tiny window: the rows that fit)
    dl->AddText(font, size, ImVec2(x0, y), ink, r.name);
    double top = 0;
    for (const auto& f : c.reps)
      if (auto v = r.value(f)) top = std::max(top, std::abs(*v));
    for (int i = 0; i < n; ++i) {
      const float x = x0 + names + gap + col * static_cast<float>(i);
      const auto v = r.value(c.reps[static_cast<std::size_t>(i)]);
      if (!v || (!timed_ && std::strstr(r.name, " ns") != nullptr)) {
        dl->AddText(font, size, ImVec2(x, y), muted, "—");
        continue;
      }
      char buf[32];
      ui::format(buf, sizeof buf, r.format, ui::shown(*v, r.format));
      dl->AddText(font, size, ImVec2(x, y), ink, buf);
      // The bar under the number, scaled to the row's worst value (as in the panel's table).
      const glm::vec4 k = kRepColor[i % 4];
      const float frac = top > 0 ? static_cast<float>(std::abs(*v) / top) : 0.0f;
      dl->AddRectFilled(ImVec2(x, y + size * 1.2f), ImVec2(x + (col - gap) * frac, y + size * 1.2f + bar),
                        ImGui::ColorConvertFloat4ToU32(ImVec4(k.r, k.g, k.b, 0.85f)));
    }
  }
  // The lecture's qualitative rows, one word a format (compare's four, in its order).
  if (n == 4)
    for (const Quality& q : kQualities) {
      if (y + 2.0f * row_h > y1 + row_h * 0.5f) break;
      y += row_h;
      dl->AddText(font, size, ImVec2(x0, y), ink, q.name);
      for (int i = 0; i < n; ++i)
        dl->AddText(font, size, ImVec2(x0 + names + gap + col * static_cast<float>(i), y), q.bad[i] ? IM_COL32(190, 60, 30, 255) : ink,
                    q.cells[i]);
    }
  return y + row_h - y0;
}

std::vector<Tile> ComparisonView::tiles(const AppState& st, int width, int height) const {
  // The same orientation in the four formats, each with its stored numbers.
  const orient::Quat<double> q = st.model.rep().rotation();
  const orient::Mat3<double> m = orient::matrix_from_quat(q);
  const orient::Euler<double> e = orient::euler_from_quat(q, orient::EulerSequence{}).euler;
  const orient::AxisAngle<double> a = orient::axis_angle_from_quat(q);
  const char* names[4] = {"matrix: 9 numbers", "Euler ZYX: 3 numbers", "axis-angle: 3 + 1 numbers", "quaternion: 4 numbers"};
  char notes[4][160];
  // (the three columns, each held together by no-break spaces: the note wraps between them)
  ui::format(notes[0], sizeof notes[0],
             "u\u00a0(%+.2f\u00a0%+.2f\u00a0%+.2f)  v\u00a0(%+.2f\u00a0%+.2f\u00a0%+.2f)  w\u00a0(%+.2f\u00a0%+.2f\u00a0%+.2f)",
             ui::shown(m[0][0], 2), ui::shown(m[0][1], 2), ui::shown(m[0][2], 2), ui::shown(m[1][0], 2), ui::shown(m[1][1], 2),
             ui::shown(m[1][2], 2), ui::shown(m[2][0], 2), ui::shown(m[2][1], 2), ui::shown(m[2][2], 2));
  ui::format(notes[1], sizeof notes[1], "(%.1f°, %.1f°, %.1f°)", ui::shown(e.angles[0] * kRadToDeg, 1),
             ui::shown(e.angles[1] * kRadToDeg, 1), ui::shown(e.angles[2] * kRadToDeg, 1));
  ui::format(notes[2], sizeof notes[2], "r\u00a0(%+.2f\u00a0%+.2f\u00a0%+.2f)  θ\u00a0%.1f°", ui::shown(a.axis.x, 2),
             ui::shown(a.axis.y, 2), ui::shown(a.axis.z, 2), a.angle * kRadToDeg);
  ui::format(notes[3], sizeof notes[3], "(%+.3f, %+.3f, %+.3f, %+.3f)", ui::shown(q.w, 3), ui::shown(q.x, 3),
             ui::shown(q.y, 3), ui::shown(q.z, 3));
  const orient::Mat3<double> bodies[4] = {m, orient::matrix_from_euler(e), orient::matrix_from_axis_angle(a), m};
  std::vector<Tile> out(4);
  for (int i = 0; i < 4; ++i) {
    Tile& t = out[static_cast<std::size_t>(i)];
    t.frame = tile_frame(st, width, height);
    t.frame.body = glm::dmat3(bodies[i]);
    t.label = names[i];
    t.note = notes[i];
    t.color = kRepColor[i];
    add_any_pose_fit(t.fit, render::sizes::kBodyAxisScale, t.frame.ui_scale);  // any pose a drag gives: no zoom while dragging
  }
  if (table_in_view) {  // the quaternion's tile alone at the left, the table beside it (draw_table)
    Tile t = std::move(out[3]);
    t.x = t.y = 0;
    t.frame.width = std::max(static_cast<int>(width * kTableTileShare), 1);
    t.frame.height = std::max(height, 1);
    return {std::move(t)};
  }
  lay_out(out, width, height);
  return out;
}

void ComparisonView::state(nlohmann::json& out) const {
  out["measured"] = result_ != nullptr;
  out["times_shown"] = timed_;  // false only in the offscreen (golden) frames
  if (!result_) return;
  for (const auto& f : result_->reps)
    out["reps"][f.key] = {{"numbers", f.numbers},
                          {"compose_mul", f.compose.counted.mul},
                          {"compose_add", f.compose.counted.add},
                          {"compose_ns", f.compose.ns}};
}

}  // namespace app::lecture

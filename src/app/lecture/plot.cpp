#include "app/lecture/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cfloat>
#include <cstdio>

#include "app/panel_widgets.hpp"

namespace app::lecture {

int growing_span(int n, int cap) {
  int span = 32;
  while (span < n && span < cap) span *= 2;
  return std::min(span, std::max(cap, 2));
}

float nice_top(float v) {
  if (!(v > 0.0f) || !std::isfinite(v)) return 1.0f;
  const float decade = std::pow(10.0f, std::floor(std::log10(v)));
  for (const float m : {1.0f, 2.0f, 5.0f, 10.0f})
    if (m * decade >= v) return m * decade;
  return 10.0f * decade;
}

void plot_box(ImDrawList* dl, ImFont* font, float tick_size, float line_size, ImVec2 p0, ImVec2 p1,
              const std::vector<PlotSeries>& series, const PlotOptions& o) {
  const float w = p1.x - p0.x, h = p1.y - p0.y;
  dl->AddRectFilled(p0, p1, IM_COL32(255, 255, 255, 255));
  dl->AddRect(p0, p1, IM_COL32(150, 150, 160, 255));
  const float span = std::max(o.y_max - o.y_min, 1e-12f);
  auto y_of = [&](float v) {
    if (o.log10) v = std::log10(std::max(v, 1e-30f));
    const float f = std::clamp((v - o.y_min) / span, 0.0f, 1.0f);
    return p1.y - f * (h - 2.0f) - 1.0f;
  };
  // Tick labels: the y range's ends.
  char buf[48];
  const ImU32 muted = ImGui::GetColorU32(ui::kMuted);
  if (o.log10) ui::format(buf, sizeof buf, "1e%+.0f", o.y_max);
  else ui::format(buf, sizeof buf, "%.3g", o.y_max);
  dl->AddText(font, tick_size, ImVec2(p0.x + 3, p0.y + 1), muted, buf);
  if (o.log10) ui::format(buf, sizeof buf, "1e%+.0f", o.y_min);
  else ui::format(buf, sizeof buf, "%.3g", o.y_min);
  dl->AddText(font, tick_size, ImVec2(p0.x + 3, p1.y - tick_size - 1), muted, buf);
  // Segments of a whole number of ImGui units wide: ImGui anti-aliases those with its line texture,
  // 2 triangles each, where a fractional width takes 6 — the plots were about half of the panel's
  // triangles on llvmpipe. Separate segments, not one polyline: a polyline's mitred joints spike
  // where a noisy curve (the drift plots' log scale) turns back on itself.
  const float thick = std::max(2.0f, std::round(line_size * 0.11f));
  for (const PlotSeries& s : series) {
    const int n = static_cast<int>(s.values.size());
    if (n < 2) continue;
    const float last = static_cast<float>(std::max(o.x_span, n) - 1);  // the x axis's last sample
    ImVec2 from(p0.x, y_of(s.values[0]));
    for (int i = 1; i < n; ++i) {
      const ImVec2 to(p0.x + w * static_cast<float>(i) / last,
                      y_of(s.values[static_cast<std::size_t>(i)]));
      dl->AddLine(from, to, s.color, thick);
      from = to;
    }
  }
  if (o.x_range && *o.x_range) {  // (over the curves: one lying along the bottom would hide it)
    const float tw = font->CalcTextSizeA(tick_size, FLT_MAX, 0.0f, o.x_range).x;
    dl->AddText(font, tick_size, ImVec2(p1.x - tw - 3, p1.y - tick_size - 1), muted, o.x_range);
  }
  if (o.cursor >= 0)
    dl->AddLine(ImVec2(p0.x + w * std::clamp(o.cursor, 0.0f, 1.0f), p0.y),
                ImVec2(p0.x + w * std::clamp(o.cursor, 0.0f, 1.0f), p1.y), IM_COL32(40, 40, 48, 160), 1.5f);
}

void multi_plot(const char* id, const std::vector<PlotSeries>& series, const PlotOptions& o) {
  ImGui::PushID(id);
  if (o.y_label && *o.y_label) ui::explain(o.y_label);  // (muted, wrapped on a narrow panel)
  const float w = ImGui::GetContentRegionAvail().x;
  const float h = ImGui::GetFontSize() * o.height_em;
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(w, h));
  plot_box(ImGui::GetWindowDrawList(), ImGui::GetFont(), ImGui::GetFontSize() * 0.8f, ImGui::GetFontSize(), p0,
           ImVec2(p0.x + w, p0.y + h), series, o);
  // Legend: coloured labels on one wrapped line.
  bool first = true;
  for (const PlotSeries& s : series) {
    if (!first) ImGui::SameLine();
    first = false;
    ui::text_colored(ImGui::ColorConvertU32ToFloat4(s.color), "■ %s", s.label.c_str());
  }
  if (o.x_label && *o.x_label) ui::explain(o.x_label);
  ImGui::PopID();
}

}  // namespace app::lecture

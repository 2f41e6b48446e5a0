// Slide "Quaternion Interpolations: SLERP", right of the SLERP tile: the plane q_A and q_B span in
// 4D, with the great arc from q_A to q_B beside the chord, SLERP's points at t = 0, 0.1, …, 1 evenly
// spaced on the arc and NLERP's (LERP's evenly spaced points on the chord, pushed out onto the circle)
// bunched at the ends, the angle θ between the keys marked; under it the two methods' angular speed
// against t — SLERP's flat, NLERP's humped. Live: it follows the keys (A, B, a drag) and t.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <imgui.h>

#include "app/app.hpp"
#include "app/lecture/host.hpp"
#include "app/lecture/interpolation.hpp"
#include "app/lecture/plot.hpp"
#include "app/panel_widgets.hpp"

namespace app::lecture {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr ImU32 kInk = IM_COL32(25, 25, 30, 255), kFaint = IM_COL32(150, 150, 160, 255);

ImU32 color(Method m, float alpha = 1.0f) {
  const glm::vec4 c = kMethodColor[static_cast<int>(m)];
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, alpha));
}

// Text of the board: one font and size (at least in_view_text_px), each line recorded where drawn.
struct Type {
  AppState& st;
  ImDrawList* dl;
  ImFont* font;
  float size;
  ImVec2 extent(const std::string& s) const { return font->CalcTextSizeA(size, 1e9f, 0.0f, s.c_str()); }
  void text(ImVec2 at, ImU32 c, const std::string& s, const char* what) const {
    dl->AddText(font, size, at, c, s.c_str());
    const ImVec2 e = extent(s);
    host(st).view_texts.push_back({what, {at.x, at.y, at.x + e.x, at.y + e.y}, size, true});
  }
};

// The plane's coordinates drawn with the bisector of q_A and q_B upright: q_A left, q_B right, the
// origin below, `scale` pixels per unit, `origin` in window coordinates.
struct PlaneView {
  double theta = 0;
  float scale = 1;
  ImVec2 origin;
  ImVec2 at(glm::dvec2 p) const {
    const double turn = kPi / 2 + theta / 2;  // (x, −y) turned by this: q_A at 90° + θ/2, q_B at 90° − θ/2
    const double x = p.x * std::cos(turn) + p.y * std::sin(turn), y = p.x * std::sin(turn) - p.y * std::cos(turn);
    return {origin.x + scale * static_cast<float>(x), origin.y - scale * static_cast<float>(y)};
  }
};

glm::dvec2 on_circle(double phi) { return {std::cos(phi), std::sin(phi)}; }

// The arc (with the NLERP dots just outside it) and the origin inside [x0, x1] × [y0, y1], less
// `label` at the sides for the keys' names: the scale that fits.
PlaneView fit_plane(double theta, float x0, float y0, float x1, float y1, float label) {
  PlaneView v{theta, 1.0f, {0, 0}};
  float lo_x = 0, hi_x = 0, lo_y = 0, hi_y = 0;  // the unit drawing's extent about the origin
  for (int i = 0; i <= 32; ++i) {
    const ImVec2 p = v.at(1.1 * on_circle(theta * i / 32.0));
    lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x), lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
  }
  const float left = x0 + label, right = x1 - label;
  v.scale = std::max(1.0f, std::min((right - left) / (hi_x - lo_x), (y1 - y0) / std::max(hi_y - lo_y, 1e-3f)));
  v.origin = ImVec2((left + right) / 2 - v.scale * (lo_x + hi_x) / 2, (y0 + y1) / 2 - v.scale * (lo_y + hi_y) / 2);
  return v;
}

// The figure in the plane.
void plane_figure(const Type& ty, const PlaneView& v, const ArcPlane& a) {
  ImDrawList* dl = ty.dl;
  const float dot = ty.size * 0.22f;
  const ImU32 slerp = color(Method::Slerp), nlerp = color(Method::Nlerp);
  // The keys' rays, the angle θ between them near the origin, the chord, the great arc.
  const ImVec2 o = v.at({0, 0}), qa = v.at(on_circle(0)), qb = v.at(on_circle(a.theta));
  dl->AddLine(o, qa, kFaint, 1.5f);
  dl->AddLine(o, qb, kFaint, 1.5f);
  for (int i = 0; i <= 24; ++i) dl->PathLineTo(v.at(0.18 * on_circle(a.theta * i / 24.0)));
  dl->PathStroke(kInk, 0, 2.0f);
  dl->AddLine(qa, qb, nlerp, 3.0f);
  for (int i = 0; i <= 48; ++i) dl->PathLineTo(v.at(on_circle(a.theta * i / 48.0)));
  dl->PathStroke(slerp, 0, 4.0f);
  // NLERP: each of LERP's evenly spaced chord points pushed out along its ray to the circle (its
  // dot just outside the arc); SLERP's dots on the arc itself.
  for (std::size_t i = 0; i < a.lerp.size(); ++i) {
    dl->AddLine(v.at(a.lerp[i]), v.at(1.1 * a.nlerp[i]), color(Method::Nlerp, 0.45f), 1.5f);
    dl->AddCircle(v.at(a.lerp[i]), dot * 0.8f, nlerp, 12, 2.0f);
    dl->AddCircleFilled(v.at(1.1 * a.nlerp[i]), dot, nlerp);
    dl->AddCircleFilled(v.at(a.slerp[i]), dot, slerp);
  }
  dl->AddCircleFilled(v.at(1.1 * a.nlerp_now), dot * 1.9f, nlerp);  // where each method is now
  dl->AddCircleFilled(v.at(a.slerp_now), dot * 1.9f, slerp);
  dl->AddCircleFilled(o, dot * 0.8f, kInk);
  const float gap = ty.size * 0.35f;
  const ImVec2 ea = ty.extent("q_A"), eb = ty.extent("q_B");
  ty.text(ImVec2(qa.x - ea.x - gap * 1.5f, qa.y - ea.y / 2), kInk, "q_A", "arc: q_A");
  ty.text(ImVec2(qb.x + gap * 1.5f, qb.y - eb.y / 2), kInk, "q_B", "arc: q_B");
  char buf[48];
  ui::format(buf, sizeof buf, "θ = %.0f°", a.theta * 180.0 / kPi);
  ty.text(ImVec2(o.x + gap * 2.0f, o.y - ty.extent(buf).y * 0.35f), kInk, buf, "arc: θ");
}

// Angular speed against t, SLERP's and NLERP's, on one axis from 0; the cursor at t.
void speed_plot(const Type& ty, const std::array<SpeedCurve, 4>& cs, double t, float x0, float y0, float x1, float y1) {
  const SpeedCurve& s = cs[static_cast<std::size_t>(Method::Slerp)];
  const SpeedCurve& n = cs[static_cast<std::size_t>(Method::Nlerp)];
  const float line = ty.size * 1.25f;
  ty.text(ImVec2(x0, y0), kInk, "angular speed against t", "speed plot: the axis");
  PlotOptions po;
  po.y_min = 0.0f;
  po.y_max = std::round(static_cast<float>(std::max(n.max, s.max)) * 1.2f);  // (the hump high in the box)
  po.cursor = static_cast<float>(t);
  const ImVec2 p0(x0, y0 + line), p1(x1, y1 - line * 1.1f);
  plot_box(ty.dl, ty.font, ty.size, ty.size, p0, p1,
           {{n.deg_per_t, color(Method::Nlerp), "NLERP"}, {s.deg_per_t, color(Method::Slerp), "SLERP"}}, po);
  host(ty.st).view_texts.push_back({"speed plot", {p0.x, p0.y, p1.x, p1.y}, ty.size, true});
  char buf[64];
  ui::format(buf, sizeof buf, "SLERP  max/min %.2f", s.ratio);
  const float y = y1 - line;
  ty.text(ImVec2(x0, y), color(Method::Slerp), buf, "speed plot: SLERP");
  const float after = x0 + ty.extent(buf).x + ty.size;
  ui::format(buf, sizeof buf, "NLERP  max/min %.2f", n.ratio);
  ty.text(ImVec2(std::max(after, x1 - ty.extent(buf).x), y), color(Method::Nlerp), buf, "speed plot: NLERP");
}

}  // namespace

void InterpolationView::draw_board(AppState& st, ImDrawList* dl, const std::vector<Tile>& tiles) const {
  if (!arc_figure || pair || chain_mode || tiles.empty()) return;
  ImFont* text = st.fonts.text ? st.fonts.text : ImGui::GetFont();
  ImFont* caption = st.fonts.caption ? st.fonts.caption : text;
  const float ratio = st.layout.pixel_ratio > 0 ? st.layout.pixel_ratio : 1.0f;
  const float size = std::max(text->FontSize, in_view_text_px(st)), m = size * 0.8f;
  const Type ty{st, dl, size > text->FontSize ? caption : text, size};  // (the larger raster, scaled down)
  const float x0 = static_cast<float>(tiles[0].frame.width) / ratio + m, x1 = static_cast<float>(st.layout.view_width) / ratio - m;
  const float y0 = m, y1 = static_cast<float>(tiles_height(st)) / ratio - m;
  const float line = size * 1.25f;
  // The legend, the plane's figure, then the speeds (the plot takes 40 % of the board's height).
  ty.text(ImVec2(x0, y0), color(Method::Slerp), "● SLERP: equal angles on the arc", "arc: SLERP");
  ty.text(ImVec2(x0, y0 + line), color(Method::Nlerp), "● NLERP: the chord's, pushed out", "arc: NLERP");
  const float plot_top = y1 - std::max((y1 - y0) * 0.32f, line * 4.5f);
  const ArcPlane a = arc_plane(keys, t);
  // (θ's label right of the origin: as wide as the keys' names leave room for, at θ's widest, 180°)
  const float label = std::max(ty.extent("q_A").x, ty.extent("θ = 180°").x / 2) + size * 0.6f;
  plane_figure(ty, fit_plane(a.theta, x0, y0 + line * 2.3f, x1, plot_top - line * 0.4f, label), a);
  speed_plot(ty, curves(), t, x0, plot_top, x1, y1);
}

}  // namespace app::lecture

// The boards of the Explore steps whose claim is a table of numbers: the five criteria with the
// four formats' counted answers (slide "Criteria for Orientation Formats"), q₁, q₂, q₁ + q₂ and
// a·q as 4-vectors (slide "Quaternion Operations"), the table of 1, i, j, k (slide "Quaternions"), and ‖q‖ with its Normalize and the half angle
// on the unit circle (slide "Unit Quaternions as Rotations"). Drawn over the 3D view right of Explore's tile
// in large type (at least in_view_text_px), every row recorded in the host's view_texts.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <imgui.h>

#include "app/app.hpp"
#include "app/lecture/explore.hpp"
#include "app/lecture/host.hpp"
#include "app/panel_widgets.hpp"
#include "orient/costs.hpp"

namespace app::lecture {
namespace {

constexpr ImU32 kInk = IM_COL32(25, 25, 30, 255), kMuted = IM_COL32(105, 105, 118, 255);
// The four formats' colours (the comparison view's), in the lecture's order.
constexpr std::array<ImU32, 4> kFormatColor = {IM_COL32(217, 84, 26, 255), IM_COL32(38, 140, 51, 255),
                                               IM_COL32(140, 51, 179, 255), IM_COL32(26, 89, 217, 255)};
constexpr std::array<const char*, 4> kFormatName = {"matrix", "Euler", "axis-angle", "quaternion"};

ImU32 u32(glm::vec4 c) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a)); }

// Where a board is drawn and in what: the area (window coordinates), the font and its size.
struct Board {
  ImDrawList* dl;
  ImFont* font;
  float size;
  float x0, y0, x1, y1;
  float width(const char* s) const { return font->CalcTextSizeA(size, 1e9f, 0.0f, s).x; }
  void text(float x, float y, ImU32 c, const char* s) const { dl->AddText(font, size, ImVec2(x, y), c, s); }
};

void record(AppState& st, const char* what, const Board& b, float y0, float y1) {
  host(st).view_texts.push_back({what, {b.x0, y0, b.x1, y1}, b.size, true});
}

void background(const Board& b, float bottom) {
  const float pad = b.size * 0.4f;
  b.dl->AddRectFilled(ImVec2(b.x0 - pad, b.y0 - pad), ImVec2(b.x1 + pad, bottom + pad), IM_COL32(255, 255, 255, 235), pad);
}

// The counted cost as multiplications / additions (subtractions with them); the divisions and
// elementary functions some formats need on top are the board's footnote.
std::string cost(const orient::OpCounts& c) {
  char buf[48];
  ui::format(buf, sizeof buf, "%lld / %lld", c.mul, c.add);
  return buf;
}

// One criterion: the lecture's question and the four formats' answers (none: not a number, the
// slides that measure it instead).
struct Criterion {
  const char* question;
  std::array<std::string, 4> answers;
  const char* elsewhere = nullptr;
};

std::array<Criterion, 5> criteria() {
  static const auto costs = orient::counted_costs();
  std::array<Criterion, 5> c{{{"Storage: how many numbers?", {}},
                              {"Forming new orientations (mul / add)", {}},
                              {"Rotating a vector (mul / add)", {}},
                              {"Interpolation", {}, "see slides 17–21 (matrix lerp: NO!)"},
                              {"Numeric integration", {}, "see slides 22–23 (drift)"}}};
  for (std::size_t i = 0; i < 4; ++i) {
    // (axis-angle as the lecture counts it: the unit axis r and the angle θ)
    c[0].answers[i] = i == 2 ? "3 + 1" : std::to_string(costs[i].numbers_stored);
    c[1].answers[i] = cost(costs[i].compose);
    c[2].answers[i] = cost(costs[i].rotate);
  }
  return c;
}

void criteria_board(AppState& st, Board b) {
  const auto rows = criteria();
  const float col = (b.x1 - b.x0) / 4.0f;
  float widest = 0;  // the widest cell, the header's names included: the type shrinks to fit (not below the least size)
  for (const char* n : kFormatName) widest = std::max(widest, b.width(n));
  for (const Criterion& r : rows)
    for (const std::string& a : r.answers) widest = std::max(widest, b.width(a.c_str()));
  const float least = in_view_text_px(st);
  if (widest > col * 0.94f) b.size = std::max(least, b.size * col * 0.94f / widest);
  const float line = b.size * 1.3f;
  background(b, b.y0 + line * 12.2f);
  float y = b.y0;
  for (std::size_t i = 0; i < 4; ++i) b.text(b.x0 + col * static_cast<float>(i), y, kFormatColor[i], kFormatName[i]);
  record(st, "criteria: the formats", b, y, y + line);
  y += line * 1.2f;
  for (const Criterion& r : rows) {
    const float top = y;
    b.text(b.x0, y, kInk, r.question);
    y += line;
    if (r.elsewhere != nullptr) b.text(b.x0 + b.size, y, kMuted, r.elsewhere);
    else
      for (std::size_t i = 0; i < 4; ++i) b.text(b.x0 + col * static_cast<float>(i), y, kFormatColor[i], r.answers[i].c_str());
    y += line;
    record(st, r.question, b, top, y);
  }
  b.text(b.x0, y, kMuted, "Euler, axis-angle: + sin, cos, atan2, ÷");
  record(st, "criteria: the footnote", b, y, y + line);
}

// One row of the Operations board: a quaternion's name, its colour and the 4-vector.
struct QuatRow {
  const char* name;
  ImU32 color;
  orient::Quat<double> q;
};

void operations_board(AppState& st, Board b) {
  const Operations o = operations(st);
  const std::array<QuatRow, 5> rows{{{"q₁", u32(kOperandColor[0]), o.q1},
                                     {"q₂", u32(kOperandColor[1]), o.q2},
                                     {"q₁ + q₂", IM_COL32(120, 40, 160, 255), o.sum},
                                     {"½(q₁ + q₂)", kMuted, o.half},
                                     {"normalized", kInk, o.unit}}};
  float names = 0;
  for (const QuatRow& r : rows) names = std::max(names, b.width(r.name));
  const float gap = b.size * 0.6f, col = (b.x1 - b.x0 - names - gap) / 5.0f;
  const float line = b.size * 1.25f, bar = b.size * 0.42f, row_h = line + bar + b.size * 0.45f;
  double top = 1.0;  // the bars' scale: the largest component on the board
  bool negative = false;  // (then each bar starts at its cell's middle, negative to the left)
  for (const QuatRow& r : rows)
    for (const double c : {r.q.w, r.q.x, r.q.y, r.q.z}) {
      top = std::max(top, std::abs(c));
      negative = negative || c < -1e-12;
    }
  background(b, b.y0 + line * 1.1f + row_h * 5.0f + line * 2.2f);
  float y = b.y0;
  const char* heads[5] = {"w", "x", "y", "z", "‖q‖"};
  for (int k = 0; k < 5; ++k) b.text(b.x0 + names + gap + col * static_cast<float>(k), y, kMuted, heads[k]);
  record(st, "operations: the components", b, y, y + line);
  y += line * 1.1f;
  for (const QuatRow& r : rows) {
    b.text(b.x0, y, r.color, r.name);
    const double v[5] = {r.q.w, r.q.x, r.q.y, r.q.z, orient::norm(r.q)};
    for (int k = 0; k < 5; ++k) {
      const float x = b.x0 + names + gap + col * static_cast<float>(k);
      char buf[16];
      ui::format(buf, sizeof buf, "%.2f", v[k] == 0.0 ? 0.0 : v[k]);  // (no "-0.00")
      b.text(x, y, kInk, buf);
      if (k == 4) continue;  // (the norm has no bar)
      // The component as a bar under its number, from the cell's zero line.
      const float w = col - gap, zero = negative ? x + w * 0.5f : x;
      const float end = zero + (negative ? w * 0.5f : w) * static_cast<float>(v[k] / top);
      b.dl->AddLine(ImVec2(zero, y + line - bar * 0.2f), ImVec2(zero, y + line + bar * 1.2f), kMuted, 1.0f);
      b.dl->AddRectFilled(ImVec2(std::min(zero, end), y + line), ImVec2(std::max(zero, end), y + line + bar), r.color);
    }
    record(st, r.name, b, y, y + row_h);
    y += row_h;
  }
  b.text(b.x0, y, kInk, "normalized = SLERP(q₁, q₂, ½):");
  b.text(b.x0, y + line, kInk, "the airplane, halfway between");
  record(st, "operations: the normalized sum", b, y, y + line * 2.0f);
}

// The unit a basis quaternion product is (±1, ±i, ±j, ±k), from the Hamilton product itself.
std::string unit_name(const orient::Quat<double>& q) {
  const double c[4] = {q.w, q.x, q.y, q.z};
  const char* names[4] = {"1", "i", "j", "k"};
  for (int k = 0; k < 4; ++k)
    if (std::abs(c[k]) > 0.5) return std::string(c[k] < 0 ? "−" : "") + names[k];
  return "0";
}

constexpr std::array<orient::Quat<double>, 4> kBasis{{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};

// Quaternions: the multiplication table of 1, i, j, k (row × column, computed by orient::hamilton),
// i² = j² = k² = ijk = −1 under it, then q = (w, v) and a vector as (0, u).
void quaternion_board(AppState& st, Board b) {
  const auto& e = kBasis;
  const char* names[4] = {"1", "i", "j", "k"};
  const float line = b.size * 1.4f, cell = std::min((b.x1 - b.x0) / 5.0f, b.size * 3.2f);
  background(b, b.y0 + line * 8.6f);
  float y = b.y0;
  b.text(b.x0, y, kMuted, "×");
  for (int c = 0; c < 4; ++c) b.text(b.x0 + cell * static_cast<float>(c + 1), y, kMuted, names[c]);
  record(st, "table: the columns", b, y, y + line);
  b.dl->AddLine(ImVec2(b.x0, y + line * 0.95f), ImVec2(b.x0 + cell * 5.0f, y + line * 0.95f), kMuted, 1.0f);
  b.dl->AddLine(ImVec2(b.x0 + cell * 0.8f, y), ImVec2(b.x0 + cell * 0.8f, y + line * 5.0f), kMuted, 1.0f);
  for (int r = 0; r < 4; ++r) {
    y += line;
    b.text(b.x0, y, kMuted, names[r]);
    for (int c = 0; c < 4; ++c) {
      const std::string p = basis_product(r, c);
      const bool square = r == c && r > 0;  // i², j², k²: the −1 of the slide
      b.text(b.x0 + cell * static_cast<float>(c + 1), y, square ? IM_COL32(190, 40, 30, 255) : kInk, p.c_str());
    }
    record(st, names[r], b, y, y + line);
  }
  y += line * 1.25f;
  const std::string ijk = unit_name(orient::hamilton(orient::hamilton(e[1], e[2]), e[3]));
  const std::string ii = unit_name(orient::hamilton(e[1], e[1]));
  const std::string line1 = "i² = j² = k² = " + ii + ",  ijk = " + ijk;
  b.text(b.x0, y, IM_COL32(190, 40, 30, 255), line1.c_str());
  record(st, "i² = j² = k² = ijk = −1", b, y, y + line);
  y += line;
  const orient::Quat<double> q = st.rep.rotation();
  char buf[128];
  ui::format(buf, sizeof buf, "q = (w, v) = (%.2f, %.2f, %.2f, %.2f)", q.w, q.x, q.y, q.z);
  b.text(b.x0, y, kInk, buf);
  record(st, "q = (w, v)", b, y, y + line);
  y += line;
  b.text(b.x0, y, u32(glm::vec4(0.92f, 0.47f, 0.0f, 1.0f)), "v: the arrow;  a vector u is (0, u)");
  record(st, "a vector as (0, u)", b, y, y + line);
}

// The Normalize button: the step's one control in the view (the drawer keeps w, x, y, z), at the
// board's type size; its box is recorded like the board's text.
float normalize_button(AppState& st, const Board& b, float y) {
  ImGui::SetNextWindowPos(ImVec2(b.x0, y));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin("##normalize", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::PushFont(b.font);
  ImGui::SetWindowFontScale(b.size / b.font->FontSize);
  if (ImGui::Button("Normalize:  q ← q / ‖q‖")) normalize_stored_quaternion(st);
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  ImGui::PopFont();
  ImGui::End();
  ImGui::PopStyleVar();
  host(st).view_texts.push_back({"normalize button", {lo.x, lo.y, hi.x, hi.y}, b.size, true});
  return hi.y - lo.y;
}

// The half angle on the unit circle (slide "Unit Quaternions as Rotations"): q̂ = (cos θ/2, sin θ/2 r)
// is the point at θ/2 on the circle w² + ‖v‖² = 1 — w its horizontal leg, ‖v‖ its vertical one.
void half_angle_circle(AppState& st, const Board& b, float y, const orient::Quat<double>& unit) {
  const float line = b.size * 1.3f, w = b.x1 - b.x0;
  const float r = std::max(b.size, std::min(w * 0.34f, (b.y1 - y - line * 3.4f) / 1.25f));
  const ImVec2 c(b.x0 + w * 0.5f, y + r * 1.1f);
  const double half = std::acos(std::clamp(unit.w, -1.0, 1.0));  // θ/2, in [0, π]
  const ImVec2 p(c.x + r * static_cast<float>(std::cos(half)), c.y - r * static_cast<float>(std::sin(half)));
  const ImU32 wc = u32(kOperandColor[0]), vc = u32(kOperandColor[1]);
  b.dl->PathArcTo(c, r, -3.14159265f, 0.0f, 48);
  b.dl->PathStroke(IM_COL32(150, 150, 160, 255), 0, 2.0f);
  b.dl->AddLine(ImVec2(c.x - r * 1.05f, c.y), ImVec2(c.x + r * 1.05f, c.y), kMuted, 1.5f);
  b.dl->AddLine(c, p, kInk, 2.5f);
  b.dl->AddLine(c, ImVec2(p.x, c.y), wc, b.size * 0.25f);  // w = cos θ/2
  b.dl->AddLine(ImVec2(p.x, c.y), p, vc, b.size * 0.25f);  // ‖v‖ = sin θ/2
  b.dl->PathArcTo(c, r * 0.28f, -static_cast<float>(half), 0.0f, 24);
  b.dl->PathStroke(kInk, 0, 2.0f);
  b.dl->AddCircleFilled(p, b.size * 0.22f, kInk);
  float ty = c.y + b.size * 0.5f;
  char buf[96];
  ui::format(buf, sizeof buf, "θ/2 = %.0f°  (θ = %.0f°)", half * 180.0 / 3.14159265358979323846, half * 360.0 / 3.14159265358979323846);
  b.text(b.x0, ty, kInk, buf);
  record(st, "half angle", b, ty, ty + line);
  ty += line;
  ui::format(buf, sizeof buf, "w = cos θ/2 = %.2f", unit.w);
  b.text(b.x0, ty, wc, buf);
  record(st, "w", b, ty, ty + line);
  ty += line;
  ui::format(buf, sizeof buf, "‖v‖ = sin θ/2 = %.2f", std::sqrt(unit.x * unit.x + unit.y * unit.y + unit.z * unit.z));
  b.text(b.x0, ty, vc, buf);
  record(st, "|v|", b, ty, ty + line);
}

void normalization_board(AppState& st, Board b) {
  const double n = orient::norm(st.rep.quat());
  const float line = b.size * 1.3f;
  background(b, b.y1);
  float y = b.y0;
  char buf[96];
  ui::format(buf, sizeof buf, "‖q‖ = √(w² + x² + y² + z²) = %.2f", n);
  b.text(b.x0, y, kInk, buf);
  record(st, "norm", b, y, y + line);
  y += line;
  ui::format(buf, sizeof buf, "q v q*: every length × ‖q‖² = %.2f", n * n);
  b.text(b.x0, y, std::abs(n - 1.0) > 1e-3 ? IM_COL32(190, 40, 30, 255) : kInk, buf);
  record(st, "scale", b, y, y + line);
  y += line * 1.15f;
  y += normalize_button(st, b, y) + b.size * 0.4f;
  half_angle_circle(st, b, y, st.rep.rotation());
}

}  // namespace

std::string basis_product(int row, int col) {
  return unit_name(orient::hamilton(kBasis[static_cast<std::size_t>(row)], kBasis[static_cast<std::size_t>(col)]));
}

void draw_slide_board(AppState& st, ImDrawList* dl, const std::vector<Tile>& tiles) {
  const Figure f = slide_figure(st);
  if (!has_board(f) || tiles.empty()) return;
  ImFont* text = st.fonts.text ? st.fonts.text : ImGui::GetFont();
  ImFont* caption = st.fonts.caption ? st.fonts.caption : text;
  const float ratio = st.layout.pixel_ratio > 0 ? st.layout.pixel_ratio : 1.0f;
  const float size = std::max(text->FontSize, in_view_text_px(st)), m = size * 0.8f;
  // (from the caption font's larger raster when the text font's would be magnified)
  Board b{dl, size > text->FontSize ? caption : text, size,
          static_cast<float>(tiles[0].frame.width) / ratio + m, m,
          static_cast<float>(st.layout.view_width) / ratio - m, static_cast<float>(tiles_height(st)) / ratio - m};
  if (f == Figure::criteria) criteria_board(st, b);
  else if (f == Figure::operations) operations_board(st, b);
  else if (f == Figure::vector_part) quaternion_board(st, b);
  else normalization_board(st, b);
}

}  // namespace app::lecture

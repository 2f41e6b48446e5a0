// The quaternion view's vector layouts: slide "Rotating Vectors with Quaternions" (v' = q v q⁻¹,
// then v'' = p v' p⁻¹, beside v'' = (p q) v (p q)⁻¹ at once) and slide "Quaternion to Rotational
// Matrix" (R from q, one column's entries as the slide's terms with the live numbers substituted,
// R v beside q v q⁻¹).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/lecture/quaternion.hpp"
#include "app/panel_widgets.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"
#include "render/scene_sizes.hpp"

namespace app::lecture {
using namespace quaternion_parts;

namespace {

constexpr double kArrow = 1.5;  // an arrow's length per unit of the vector: its head clear of the airplane
constexpr glm::vec4 kPath{0.3f, 0.3f, 0.35f, 0.6f};

glm::dmat3 matrix(const orient::Quat<double>& q) { return glm::dmat3(orient::matrix_from_quat(q)); }

// "(+0.71, +0.71, +0.00, +0.00)": no break inside (a line breaks between figures, never in one).
std::string tuple(const orient::Quat<double>& q) {
  char buf[96];
  ui::format(buf, sizeof buf, "(%+.2f,\u00a0%+.2f,\u00a0%+.2f,\u00a0%+.2f)", q.w, q.x, q.y, q.z);
  return buf;
}
std::string tuple(const glm::dvec3& v) {
  char buf[80];
  ui::format(buf, sizeof buf, "(%+.2f,\u00a0%+.2f,\u00a0%+.2f)", v.x, v.y, v.z);
  return buf;
}

struct Arrow {
  glm::dvec3 v;
  glm::vec4 color;
  const char* name;
};

// A tile of two arrows from the origin, `from` turned by `turn` into `to` (its path drawn thin),
// on the airplane under `body`; each arrow's name boxed at its head (Tile::tags), with room for it.
Tile vector_tile(const AppState& st, const orient::Quat<double>& body, const orient::Quat<double>& turn, const Arrow& from,
                 const Arrow& to) {
  Tile t;
  t.frame = tile_frame(st, 1, 1);
  t.frame.body = matrix(body);
  t.frame.body_axes = false;
  for (const Arrow& a : {from, to}) t.frame.trails.push_back({a.color, {glm::dvec3(0.0), kArrow * a.v}, 7.0f});
  t.frame.trails.push_back({kPath, arc(turn, true, kArrow * from.v), 3.0f});
  add_frame_fit(t.fit, t.frame);
  const double tag_room = 40.0 * render::sizes::drawn_scale(t.frame.ui_scale);
  for (const Arrow& a : {from, to}) {
    t.fit.push_back({kArrow * a.v, tag_room});
    t.tags.push_back({kArrow * a.v, a.name, a.color});
  }
  return t;
}

// Two tiles side by side on top, one across the view below.
void top_two_bottom_one(std::vector<Tile>& tiles, int width, int height) {
  const int half_w = width / 2, top_h = height / 2;
  const int xs[3] = {0, half_w, 0}, ys[3] = {0, 0, top_h};
  const int ws[3] = {half_w, width - half_w, width}, hs[3] = {top_h, top_h, height - top_h};
  for (std::size_t i = 0; i < 3 && i < tiles.size(); ++i) {
    tiles[i].x = xs[i];
    tiles[i].y = ys[i];
    tiles[i].frame.width = std::max(ws[i], 1);
    tiles[i].frame.height = std::max(hs[i], 1);
  }
}

// Two tiles side by side, the first `first_share` of the width.
void side_by_side(std::vector<Tile>& tiles, int width, int height, double first_share) {
  const int w0 = static_cast<int>(std::lround(width * first_share));
  tiles[0].x = 0;
  tiles[1].x = w0;
  tiles[0].y = tiles[1].y = 0;
  tiles[0].frame.width = std::max(w0, 1);
  tiles[1].frame.width = std::max(width - w0, 1);
  tiles[0].frame.height = tiles[1].frame.height = std::max(height, 1);
}

// A number as the slide's formula takes it: a negative one in parentheses ("2·0.28·(−0.20)").
std::string factor(double x) {
  char buf[32];
  ui::format(buf, sizeof buf, x < 0 ? "(−%.2f)" : "%.2f", std::abs(x));
  return buf;
}

}  // namespace

// Slide "Quaternion to Rotational Matrix": R = (1 − 2y² − 2z², 2xy − 2wz, 2xz + 2wy; 2xy + 2wz,
// 1 − 2x² − 2z², 2yz − 2wx; 2xz − 2wy, 2yz + 2wx, 1 − 2x² − 2y²) for q = (w, x, y, z).
EntryTerm r_entry_term(const orient::Quat<double>& q, int row, int col) {
  static constexpr const char* kSub[3] = {"₁", "₂", "₃"};
  static constexpr const char* kName[4] = {"w", "x", "y", "z"};
  const double c[4] = {q.w, q.x, q.y, q.z};
  EntryTerm e;
  e.symbol = std::string("R") + kSub[row] + kSub[col];
  char buf[160];
  if (row == col) {  // 1 − 2a² − 2b², a and b the two other axes
    const int a = row == 0 ? 2 : 1, b = row == 2 ? 2 : 3;
    e.formula = std::string("1 − 2") + kName[a] + "² − 2" + kName[b] + "²";
    ui::format(buf, sizeof buf, "1 − 2·%s² − 2·%s²", factor(c[a]).c_str(), factor(c[b]).c_str());
    e.value = 1.0 - 2.0 * c[a] * c[a] - 2.0 * c[b] * c[b];
  } else {  // 2ab ± 2wk: a, b the row's and column's axes, k the third; + below the diagonal when k follows cyclically
    const int a = 1 + std::min(row, col), b = 1 + std::max(row, col), k = 6 - a - b;
    const bool plus = (row - col + 3) % 3 == 1;  // R₂₁, R₃₂, R₁₃
    e.formula = std::string("2") + kName[a] + kName[b] + (plus ? " + 2w" : " − 2w") + kName[k];
    ui::format(buf, sizeof buf, "2·%s·%s %s 2·%s·%s", factor(c[a]).c_str(), factor(c[b]).c_str(), plus ? "+" : "−",
               factor(c[0]).c_str(), factor(c[k]).c_str());
    e.value = 2.0 * c[a] * c[b] + (plus ? 2.0 : -2.0) * c[0] * c[k];
  }
  e.substituted = buf;
  return e;
}

std::vector<Tile> QuaternionView::two_step_tiles(const AppState& st, int width, int height) const {
  // The slide's q and p: the first rotation and the one applied after it; v'' = p q v q⁻¹ p⁻¹.
  const orient::Quat<double> q = q1(), p = q2(), pq = orient::hamilton(p, q);
  const glm::dvec3 v1 = orient::rotate(q, orient::Vec3<double>(v)), v2 = orient::rotate(p, orient::Vec3<double>(v1));
  const Arrow a0{v, kVec, "v"}, a1{v1, kFirst, "v'"}, a2{v2, kSecond, "v''"};
  std::vector<Tile> out{vector_tile(st, q, q, a0, a1), vector_tile(st, pq, p, a1, a2), vector_tile(st, pq, pq, a0, a2)};
  out[0].label = "1. by q: v' = q v q⁻¹";
  out[0].note = "q\u00a0=\u00a0" + tuple(q) + "\nv'\u00a0=\u00a0" + tuple(v1);
  out[0].color = kFirst;
  out[1].label = "2. then by p: v'' = p v' p⁻¹";
  out[1].note = "p\u00a0=\u00a0" + tuple(p) + "\nv''\u00a0=\u00a0" + tuple(v2);
  out[1].color = kSecond;
  const glm::dvec3 once = orient::rotate(pq, orient::Vec3<double>(v));
  out[2].label = "at once: v'' = p q v (p q)⁻¹ — p q is the composite rotation";
  out[2].note = "p q\u00a0=\u00a0" + tuple(pq) + "    v\u00a0=\u00a0" + tuple(v) + "\n(p q) v (p q)⁻¹\u00a0=\u00a0" + tuple(once) +
                "\u00a0=\u00a0v''";
  out[2].color = kVec;
  top_two_bottom_one(out, width, height);
  const orient::Quat<double> turns[3] = {q, p, pq};
  for (std::size_t i = 0; i < out.size(); ++i) out[i].frame.camera = facing_axis(out[i].frame.camera, turns[i]);
  return out;
}

std::vector<Tile> QuaternionView::matrix_tiles(const AppState& st, int width, int height) const {
  const orient::Quat<double> q = orient::hamilton(q2(), q1());
  const glm::dmat3 R = matrix(q);
  std::vector<Tile> out(2);
  // Left: the airplane under R, its axes R's columns; R's numbers.
  Tile& m = out[0];
  m.frame = tile_frame(st, 1, 1);
  m.frame.body = R;
  add_frame_fit(m.fit, m.frame);
  m.label = "R from q = (w, x, y, z)";
  m.color = kSecond;
  m.note = "q\u00a0=\u00a0" + tuple(q);
  for (int r = 0; r < 3; ++r) {
    char row[96];
    ui::format(row, sizeof row, "\nrow\u00a0%d:\u00a0\u00a0%+.2f\u00a0\u00a0\u00a0%+.2f\u00a0\u00a0\u00a0%+.2f", r + 1, R[0][r], R[1][r], R[2][r]);
    m.note += row;
  }
  // Right: one column's three entries as the slide's terms, and R v beside q v q⁻¹ (v and R v drawn).
  const glm::dvec3 rv = R * v;
  const orient::Quat<double> qv = orient::hamilton(orient::hamilton(q, orient::Quat<double>{0.0, v.x, v.y, v.z}), orient::conjugate(q));
  out[1] = vector_tile(st, q, q, {v, kVec, "v"}, {rv, kFirst, "R v"});
  Tile& t = out[1];
  static constexpr const char* kAxis[3] = {"x (red)", "y (green)", "z (blue)"};
  t.label = std::string("column ") + std::to_string(term_column + 1) + " of R: where " + kAxis[term_column] + " goes";
  t.color = kFirst;
  for (int r = 0; r < 3; ++r) {
    const EntryTerm e = r_entry_term(q, r, term_column);
    char value[32];
    ui::format(value, sizeof value, "%+.2f", e.value);
    // (held together but before the substituted numbers: one line where the tile is wide enough)
    const auto held = [](const std::string& x) {
      std::string out;
      for (const char c : x) out += c == ' ' ? std::string("\u00a0") : std::string(1, c);
      return out;
    };
    if (r > 0) t.note += '\n';
    t.note += held(e.symbol + " = " + e.formula);
    t.note += ' ';
    t.note += held(std::string("= ") + e.substituted + " = " + value);
  }
  char qvq[128];
  ui::format(qvq, sizeof qvq, "\nR v\u00a0=\u00a0%s\nq v q⁻¹\u00a0=\u00a0(%+.2f,\u00a0%+.2f,\u00a0%+.2f,\u00a0%+.2f)", tuple(rv).c_str(),
             qv.w, qv.x, qv.y, qv.z);
  t.note += qvq;
  side_by_side(out, width, height, 0.4);
  t.frame.camera = facing_axis(t.frame.camera, q);
  return out;
}

}  // namespace app::lecture

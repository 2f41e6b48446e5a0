#pragma once
// "Explore": the demo itself as a view — the representation the orientation is stored
// in, all four live, gimbal lock, the arcball; the 3D view is the app's own single frame
// (app::make_frame: grid, world axes, gimbal rings). Its keys (1–4, G, R, Space) are its own: in
// another view they would turn an orientation no tile shows.
#include <string>
#include <vector>

#include "app/lecture/lecture.hpp"
#include "app/lecture/view.hpp"
#include "orient/quaternion.hpp"

struct ImDrawList;

namespace app::lecture {

class ExploreView : public View {
 public:
  const char* id() const override { return "explore"; }
  const char* title() const override { return "Explore (1–4, G)"; }
  void panel(AppState& st) override;
  std::vector<KeyBinding> bindings() override;
  std::vector<std::string> mouse_hints() const override;
  std::vector<Tile> tiles(const AppState& st, int width, int height) const override;
  bool tiled() const override { return false; }
};

// explore_figures.cpp: in lecture mode, the step's own figure in Explore's frame (r and the θ arc on
// the axis-angle step, the vector part v on the quaternion steps, the start's ghost, …): the
// slide's typed Figure (Figure::none outside lecture mode).
Figure slide_figure(const AppState& st);
void add_slide_figure(const AppState& st, render::FrameDesc& f);
// Example: the quarter turn's tile caption — q(φ) on its way from the identity, live.
void caption_quarter_turn(const AppState& st, Tile& t);

// Quaternions: the product of the basis units 1, i, j, k (0–3) row × column by the Hamilton
// product, as the table prints it ("−1", "k", …).
std::string basis_product(int row, int col);

// Normalization: the body matrix of v ↦ q v q* (columns q e_i q*), for any q — ‖q‖² times q̂'s
// rotation — and the step's Normalize (q̂ = q / ‖q‖ into the stored numbers; q = 0 stays).
glm::dmat3 sandwich_matrix(const orient::Quat<double>& q);
void normalize_stored_quaternion(AppState& st);

// The steps whose figure is a board of numbers beside the airplane (Criteria, Quaternions, Operations, Normalization): Explore's
// one tile takes the view's left part, the board (explore_boards.cpp) the rest.
bool has_board(Figure f);
inline constexpr double kBoardTileShare = 0.45;

// The Operations step's quaternions: q₁ fixed, q₂ the orientation (the arcball turns it), their sum
// and a·(q₁ + q₂) with a = ½ as 4-vectors, and the sum normalized — for unit q₁, q₂ with q₁·q₂ > 0
// exactly SLERP(q₁, q₂, ½), the rotation halfway between.
struct Operations {
  orient::Quat<double> q1, q2, sum, half, unit;
};
inline constexpr double kOperationsScale = 0.5;  // the a of a·q
// q₁'s and q₂'s colour: their ghosts' tints and their rows on the board.
inline constexpr glm::vec4 kOperandColor[2] = {{0.20f, 0.45f, 0.90f, 1.0f}, {0.95f, 0.55f, 0.10f, 1.0f}};
Operations operations(const AppState& st);

// The board of the step's figure, if it has one, right of the tiles (`tiles`: as view_tiles gives
// them), window coordinates; its texts go into the host's view_texts (host.cpp's draw_overlay).
void draw_slide_board(AppState& st, ImDrawList* dl, const std::vector<Tile>& tiles);

}  // namespace app::lecture

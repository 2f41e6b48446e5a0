#include "app/lecture/explore.hpp"

#include <algorithm>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "app/app.hpp"
#include "app/panels.hpp"

namespace app::lecture {

void ExploreView::panel(AppState& st) {
  ImGui::PushFont(st.fonts.caption);
  ImGui::TextUnformatted("Orientation");
  ImGui::PopFont();
  representation_panel(st);
}

std::vector<KeyBinding> ExploreView::bindings() {
  const auto rep = [](Rep r) { return [r](AppState& st, bool) { select_rep(st, r); }; };
  return {{{GLFW_KEY_1}, "", rep(Rep::Matrix)},  // (one hint for the four)
          {{GLFW_KEY_2}, "", rep(Rep::Euler)},
          {{GLFW_KEY_3}, "", rep(Rep::AxisAngle)},
          {{GLFW_KEY_4}, "1–4: representation", rep(Rep::Quaternion)},
          {{GLFW_KEY_G}, "G: gimbal lock", [](AppState& st, bool) { start_gimbal_demo(st); }},
          {{GLFW_KEY_R}, "R: reset", [](AppState& st, bool) { reset_orientation(st); }},
          {{GLFW_KEY_SPACE}, "", [](AppState& st, bool) { st.spin = glm::dvec3(0.0); }}};  // (stops a fling)
}

std::vector<std::string> ExploreView::mouse_hints() const {
  std::vector<std::string> m{"drag: turn", "Shift-drag: about an axis"};
  for (std::string& h : View::mouse_hints()) m.push_back(std::move(h));
  return m;
}

std::vector<Tile> ExploreView::tiles(const AppState& st, int width, int height) const {
  // One tile, the whole view, no label: exactly the frame `orientlab render` draws for the state.
  // (a step with a board: the tile at the left, the board beside it, draw_slide_board)
  Tile t;
  t.frame = make_frame(st);
  const bool board = has_board(slide_figure(st));
  t.frame.width = std::max(board ? static_cast<int>(width * kBoardTileShare) : width, 1);
  t.frame.height = std::max(height, 1);
  add_slide_figure(st, t.frame);
  if (slide_figure(st) == Figure::quarter_turn) caption_quarter_turn(st, t);
  return {t};
}

}  // namespace app::lecture

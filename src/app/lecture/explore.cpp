#include "app/lecture/explore.hpp"

#include <algorithm>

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

std::vector<Tile> ExploreView::tiles(const AppState& st, int width, int height) const {
  // One tile, the whole view, no label: exactly the frame `orientlab render` draws for the state.
  Tile t;
  t.frame = make_frame(st);
  t.frame.width = std::max(width, 1);
  t.frame.height = std::max(height, 1);
  return {t};
}

}  // namespace app::lecture

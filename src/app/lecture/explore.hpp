#pragma once
// "Explore": the demo itself as a view — the representation the orientation is stored
// in, all four live, gimbal lock, the arcball; the 3D view is the app's own single frame
// (app::make_frame: grid, world axes, gimbal rings), and the app's keys (1–4, G, …) stay the app's.
#include "app/lecture/view.hpp"

namespace app::lecture {

class ExploreView : public View {
 public:
  const char* id() const override { return "explore"; }
  const char* title() const override { return "Explore (1–4, G)"; }
  void panel(AppState& st) override;
  std::vector<Tile> tiles(const AppState& st, int width, int height) const override;
};

}  // namespace app::lecture

#pragma once
// "Explore": the demo itself as a view — the representation the orientation is stored
// in, all four live, gimbal lock, the arcball; the 3D view is the app's own single frame
// (app::make_frame: grid, world axes, gimbal rings). Its keys (1–4, G, R, Space) are its own: in
// another view they would turn an orientation no tile shows.
#include "app/lecture/view.hpp"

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
// the axis-angle step, the vector part v on the quaternion steps, the start's ghost, …).
void add_slide_figure(const AppState& st, render::FrameDesc& f);

}  // namespace app::lecture

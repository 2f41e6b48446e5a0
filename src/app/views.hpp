#pragma once
// The demo's views (layout.md: "a view is a self-contained unit that reads the state and draws;
// adding a view touches one folder and one registration line"). Each view owns a panel section
// and may add to the 3D view's frame (ghosts, trails, …) and animate. The registration line is in
// views.cpp; the panel shows a tab per view once there is more than one.
#include <span>

#include "app/app_state.hpp"
#include "render/frame.hpp"

namespace app {

struct View {
  const char* name;                                      // the tab's title
  void (*panel)(AppState& st);                           // its part of the side panel
  void (*frame)(const AppState& st, render::FrameDesc& f);  // additions to the 3D view (may be null)
  void (*update)(AppState& st);                          // per-frame animation (may be null)
};

std::span<const View> views();
const View& active_view(const AppState& st);

// The first view: the representation the orientation is stored in, all four live, gimbal lock,
// the arcball and screenshots (issue 4).
void representation_view_panel(AppState& st);

}  // namespace app

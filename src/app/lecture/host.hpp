#pragma once
// The views' host: which view is shown, the selector, lecture mode, and the few hooks the app's
// frame calls (window_main.cpp, panel.cpp, input.cpp, state_dump.cpp — one line each).
// No view selected (active == -1) is the app's own "explore" panel and frame, unchanged.
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "app/app_state.hpp"
#include "app/lecture/lecture.hpp"
#include "app/lecture/view.hpp"

namespace render {
class Renderer;
}

namespace app::lecture {

struct ViewHost {
  std::vector<std::unique_ptr<View>> views = make_views();
  int active = -1;  // index into views; -1: the app's own explore panel
  Lecture lecture;
  View* current() const { return active >= 0 ? views[static_cast<std::size_t>(active)].get() : nullptr; }
  int find(std::string_view id) const;  // -1 if none
};

// The host of st (created on first use).
ViewHost& host(AppState& st);
const ViewHost* host_if_any(const AppState& st);

// Selects a view by id ("explore" or "" = none); false if there is no such view.
bool select_view(AppState& st, std::string_view id);
// All view ids, "explore" first (for --view's help and errors).
std::vector<std::string> view_ids();

// The hooks.
bool handle_key(AppState& st, int key, bool shift);  // input.cpp: true = consumed
void update(AppState& st);                           // window_main.cpp, after update_animation
bool draw_panel(AppState& st);        // panel.cpp: the selector (+ the view's section); true = the view took the panel
void draw_overlay(AppState& st);      // window_main.cpp: tile captions, the slide caption
// window_main.cpp: the 3D view into the default framebuffer (the app's own frame when no view).
void draw_3d(AppState& st, render::Renderer& renderer);
void state(const AppState& st, nlohmann::json& out);  // state_dump.cpp

}  // namespace app::lecture

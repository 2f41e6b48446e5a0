#pragma once
// Keys, mouse and scroll (through ImGui's IO, so the panels get first claim), and the commands they give.
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "app/app_state.hpp"

namespace app {

void handle_input(AppState& st);
std::vector<std::string> app_key_hints();  // the hint bar's words for the keys of every view
void change_ui_scale(AppState& st, float factor);  // factor 0: back to the default
// The largest UI scale at which the panel's rows are not cut off in a window fb_width pixels wide.
float largest_fitting_ui_scale(const AppState& st, int fb_width);
// Tab: the side panel hidden or shown; in lecture mode the drawer opened or closed.
void toggle_panel(AppState& st);
// The UI scale a window fb_height pixels tall starts at (and Ctrl 0 returns to): default_ui_scale
// of its height in logical pixels, so a high-DPI screen gets the same panel as a normal one.
float default_window_ui_scale(const AppState& st, int fb_height);

}  // namespace app

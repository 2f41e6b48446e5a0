// Keys, mouse and scroll. Everything goes through ImGui's IO so that a click on a panel never
// turns the airplane, and typing into a field never switches the representation.
#include "app/input.hpp"

#include <algorithm>
#include <cmath>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "app/app.hpp"
#include "app/scene_bridge.hpp"
#include "app/lecture/host.hpp"
#include "orient/convert.hpp"
#include "platform/glfw_window.hpp"

namespace app {
namespace {

bool in_view(const AppState& st, ImVec2 p) {
  const float ratio = st.layout.pixel_ratio;
  return p.x >= 0 && p.y >= 0 && p.x * ratio < static_cast<float>(st.layout.view_width) &&
         p.y * ratio < static_cast<float>(st.layout.fb_height);
}

void handle_mouse(AppState& st) {
  ImGuiIO& io = ImGui::GetIO();
  const glm::dvec2 cursor{io.MousePos.x, io.MousePos.y};
  const bool over_view = in_view(st, io.MousePos) && !io.WantCaptureMouse;

  // Left drag: the arcball, the ball of the tile under the cursor. Shift at the press: constrained
  // to the nearest axis of the chosen set.
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && over_view)
    st.model.press(cursor, lecture::arcball_tile(st, cursor), io.KeyShift, st.time);
  st.model.move(cursor, st.time);
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) st.model.release(st.time);

  // Right drag: orbit the camera (yaw about world z, pitch), so any side of the body can be seen.
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) && !io.WantCaptureMouse)
    st.model.orbit(-io.MouseDelta.x * 0.3, io.MouseDelta.y * 0.3);
  // Scroll: zoom.
  if (io.MouseWheel != 0.0f && over_view) st.model.zoom(io.MouseWheel);
}

// The keys of every view (the view's own come first, lecture::handle_key): one table for the key
// and its hint (app_key_hints).
std::vector<lecture::KeyBinding> app_bindings() {
  return {{{GLFW_KEY_S, GLFW_KEY_F12}, "S: screenshot",
           [](AppState& st, bool shift) { ++(shift ? st.screenshots_view_only : st.screenshots_with_ui); }},  // Shift: the 3D view only
          {{GLFW_KEY_TAB, GLFW_KEY_H}, "Tab: hide panel", [](AppState& st, bool) { toggle_panel(st); }}};
}

void handle_key(AppState& st, const AppState::KeyPress& k) {
  if (k.ctrl) {
    switch (k.key) {
      case GLFW_KEY_EQUAL: case GLFW_KEY_KP_ADD: change_ui_scale(st, 1.1f); break;
      case GLFW_KEY_MINUS: case GLFW_KEY_KP_SUBTRACT: change_ui_scale(st, 1.0f / 1.1f); break;
      case GLFW_KEY_0: case GLFW_KEY_KP_0: change_ui_scale(st, 0.0f); break;
      case GLFW_KEY_Q: if (st.window) st.window->request_close(); break;
      default: break;
    }
    return;
  }
  if (lecture::handle_key(st, k.key, k.shift)) return;  // views and lecture mode first
  for (const lecture::KeyBinding& b : app_bindings())
    if (std::find(b.keys.begin(), b.keys.end(), k.key) != b.keys.end()) return b.run(st, k.shift);
}

void handle_keys(AppState& st) {
  std::vector<AppState::KeyPress> presses;
  presses.swap(st.key_presses);
  if (ImGui::GetIO().WantTextInput) return;  // typing into a field is not a command
  for (const AppState::KeyPress& k : presses) handle_key(st, k);
}

}  // namespace

std::vector<std::string> app_key_hints() {
  std::vector<std::string> out;
  for (const lecture::KeyBinding& b : app_bindings()) out.push_back(b.hint);
  out.emplace_back("Ctrl ±: UI size");  // (handle_key's Ctrl chords)
  return out;
}

float largest_fitting_ui_scale(const AppState& st, int fb_width) {
  // (at start-up, before the first layout, a --slide window is in lecture mode already)
  const bool drawer = st.layout.drawer || (st.layout.fb_width == 0 && st.options.slide > 0);
  const float fraction = drawer ? kDrawerMaxFraction : kPanelMaxFraction;
  return fraction * static_cast<float>(fb_width) / (kPanelFitWidthAtScale1 * st.content_scale);
}

void toggle_panel(AppState& st) {
  if (st.layout.drawer) st.drawer_open = !st.drawer_open;  // lecture mode: the drawer over the view
  else st.show_ui = !st.show_ui;
}

float default_window_ui_scale(const AppState& st, int fb_height) {
  const float content = st.content_scale > 0.0f ? st.content_scale : 1.0f;
  return default_ui_scale(static_cast<int>(static_cast<float>(fb_height) / content));
}

void change_ui_scale(AppState& st, float factor) {
  float s = factor == 0.0f ? default_window_ui_scale(st, st.layout.fb_height) : st.ui_scale * factor;
  // Larger only while the panel still fits beside the view: past that its widgets would be cut off.
  const float fits = largest_fitting_ui_scale(st, st.layout.fb_width);
  const bool limited = st.show_ui && s > st.ui_scale && s > fits;
  if (limited) s = std::max(st.ui_scale, fits);
  st.ui_scale = std::clamp(s, kMinUiScale, kMaxUiScale);
  st.fonts_dirty = true;
  if (!st.options.no_settings && !st.options.ui_scale) {
    st.settings.ui_scale = st.ui_scale;
    std::string error;
    if (!save_settings(st.settings_file, st.settings, &error)) show_toast(st, error);
  }
  char buf[160];
  if (limited && st.ui_scale > fits * 1.001f)  // already past it (the window was made narrower)
    std::snprintf(buf, sizeof buf, "UI scale %.0f%%: the panel does not fit this window at it (Ctrl − or Tab)",
                  st.ui_scale * 100.0f);
  else if (limited)
    std::snprintf(buf, sizeof buf, "UI scale %.0f%%: the largest at which the panel fits this window (Tab hides it)",
                  st.ui_scale * 100.0f);
  else
    std::snprintf(buf, sizeof buf, "UI scale %.0f%%", st.ui_scale * 100.0f);
  show_toast(st, buf, limited ? 3.0 : 1.5);
}

namespace {

// The window made narrower (or the panel shown again in a narrow one): past the largest scale at
// which the panel fits, its rows would be cut off — this session uses that largest scale, as the
// start-up does; the remembered scale stays saved (a wider window gets it back at the next start,
// or with Ctrl +). Not with --ui-scale (the user's explicit choice, as at start-up).
void fit_ui_scale_to_window(AppState& st) {
  if (!st.show_ui || st.options.ui_scale || st.layout.fb_width <= 0) return;
  const float fits = std::max(largest_fitting_ui_scale(st, st.layout.fb_width), kMinUiScale);
  if (st.ui_scale <= fits * 1.001f) return;
  char buf[160];
  std::snprintf(buf, sizeof buf, "UI scale %.0f%%: %.0f%% would not fit this window (Tab hides the panel)",
                fits * 100.0f, st.ui_scale * 100.0f);
  st.ui_scale = fits;
  st.fonts_dirty = true;
  show_toast(st, buf, 3.0);
}

}  // namespace

void handle_input(AppState& st) {
  handle_mouse(st);
  handle_keys(st);
  fit_ui_scale_to_window(st);  // the layout of the last frame: this frame's fonts follow
}

void show_toast(AppState& st, std::string text, double seconds) {
  st.toast.text = std::move(text);
  st.toast.until = st.time + seconds;
}

}  // namespace app

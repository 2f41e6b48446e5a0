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

// Shoemake's constraint sets, as axes in camera coordinates.
std::array<glm::dvec3, 3> constraint_axes(const AppState& st) {
  const glm::dmat3 cam = camera_to_world(st.ball_tile.camera);  // the camera of the tile pressed in
  const glm::dmat3 world_to_cam = glm::transpose(cam);
  std::array<glm::dvec3, 3> axes{};
  for (int i = 0; i < 3; ++i) {
    glm::dvec3 a(0.0);
    a[i] = 1.0;
    switch (st.arc_prefs.constraint_set) {
      case ConstraintSet::Camera: axes[static_cast<std::size_t>(i)] = a; break;
      case ConstraintSet::World: axes[static_cast<std::size_t>(i)] = world_to_cam * a; break;
      case ConstraintSet::Body: {
        const orient::Mat3<double> R = orient::matrix_from_quat(st.rep.rotation());
        axes[static_cast<std::size_t>(i)] = world_to_cam * R[i];
        break;
      }
    }
  }
  return axes;
}

bool in_view(const AppState& st, ImVec2 p) {
  const float ratio = st.layout.pixel_ratio;
  return p.x >= 0 && p.y >= 0 && p.x * ratio < static_cast<float>(st.layout.view_width) &&
         p.y * ratio < static_cast<float>(st.layout.fb_height);
}

void handle_mouse(AppState& st) {
  ImGuiIO& io = ImGui::GetIO();
  const glm::dvec2 cursor{io.MousePos.x, io.MousePos.y};
  const bool over_view = in_view(st, io.MousePos) && !io.WantCaptureMouse;

  // Left drag: the arcball. Shift at the press: constrained to the nearest axis of the chosen set.
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && over_view) {
    stop_gimbal_demo(st);
    st.spin = glm::dvec3(0.0);
    lecture::aim_arcball(st, cursor);  // the ball of the tile under the cursor
    st.drag_now = {st.ball_tile, {}, {}, false};
    if (io.KeyShift) {
      const auto axes = constraint_axes(st);
      st.arcball.begin(cursor, &axes);
    } else {
      st.arcball.begin(cursor);
    }
    st.last_cursor = cursor;
    st.last_drag_time = st.time;
  }
  if (st.arcball.dragging()) {
    if (cursor != st.last_cursor) {
      const BallRotation inc = st.arcball.drag(cursor);
      const glm::dvec3 axis_world = camera_to_world(st.ball_tile.camera) * inc.axis;
      // (at the first increment: a view sets what the drag turns in the frame of the press)
      if (!st.drag_now.turned) {
        st.drag_now.before = st.rep.rotation();
        st.drag_now.turned = true;
      }
      apply_world_increment(st, axis_world, inc.angle);
      // The release velocity for fling: this increment over the time it took.
      const double elapsed = std::max(st.time - st.last_drag_time, 1e-3);
      st.spin = axis_world * (inc.angle / elapsed);
      st.last_drag_time = st.time;
      st.last_cursor = cursor;
    }
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      st.arcball.end();
      if (st.drag_now.turned) {
        st.drag_now.after = st.rep.rotation();
        st.drags.push_back(st.drag_now);
      }
      // No fling unless asked; and only if the cursor was still moving at the release.
      if (!st.arc_prefs.fling || st.time - st.last_drag_time > 0.08) st.spin = glm::dvec3(0.0);
    }
  }

  // Right drag: orbit the camera (yaw about world z, pitch), so any side of the body can be seen.
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) && !io.WantCaptureMouse) {
    st.scene.camera.yaw -= io.MouseDelta.x * 0.3;
    st.scene.camera.pitch = std::clamp(st.scene.camera.pitch + io.MouseDelta.y * 0.3, -89.0, 89.0);
  }
  // Scroll: zoom.
  if (io.MouseWheel != 0.0f && over_view)
    st.scene.camera.distance = std::clamp(st.scene.camera.distance * std::pow(0.9, io.MouseWheel), 1.5, 40.0);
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

void apply_world_increment(AppState& st, const glm::dvec3& axis, double angle) {
  st.rep.apply_world_increment(axis, angle);
  if (st.rep.rep() == Rep::Euler) {
    st.rate_gain_history.push_back(static_cast<float>(st.rep.last_euler_step().rate_gain));
    if (st.rate_gain_history.size() > 240) st.rate_gain_history.pop_front();
  }
}

void select_rep(AppState& st, Rep r) {
  if (st.rep.rep() == r) return;
  stop_gimbal_demo(st);
  const orient::Quat<double> before = st.rep.rotation();
  // A matrix that is no rotation (an edited entry, drift) or a non-unit quaternion has no exact
  // counterpart in the other formats: the switch keeps its nearest rotation, and says so.
  const bool off = (st.rep.rep() == Rep::Matrix && st.rep.orthonormality_error() > 1e-6) ||
                   (st.rep.rep() == Rep::Quaternion && std::abs(st.rep.quat_norm() - 1.0) > 1e-6);
  const std::string from = st.rep.rep() == Rep::Quaternion ? "quaternion" : "matrix";
  st.rep.select(r);
  st.rep_switches.push_back({r, before, st.rep.rotation()});
  st.rate_gain_history.clear();
  std::string msg = std::string("stored as ") + std::string(rep_name(r));
  if (off) msg += from == "quaternion" ? " — ‖q‖ ≠ 1: the rotation of q/‖q‖ is kept"
                                       : " — the matrix was not a rotation: its nearest rotation is kept";
  show_toast(st, msg, off ? 4.0 : 2.0);
}

void reset_orientation(AppState& st) {
  stop_gimbal_demo(st);
  st.spin = glm::dvec3(0.0);
  // Back to where the session started (the scene file's orientation, else the identity) and the
  // scene's camera, in the representation selected now.
  RepState start;
  load_body(start, st.start_scene);
  st.rep.set_rotation(start.rotation());
  st.scene.camera = st.start_scene.camera;
  st.shown = st.shown_target = st.rep.rotation();
  st.rate_gain_history.clear();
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

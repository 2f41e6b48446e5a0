// The camera, the layout of the window, and the frame the renderer draws — built from the scene
// state through render::frame_from_scene, exactly as `orientlab render` builds it, so the window
// and the offscreen renderer show the same picture for the same state.
#include "app/layout.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "app/app.hpp"
#include "app/lecture/host.hpp"
#include "app/scene_bridge.hpp"
#include "orient/euler_sequence.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"
#include "render/frame_from_scene.hpp"

namespace app {

glm::dmat3 camera_to_world(const scene::Camera& c) {
  // render/frame.hpp: an orbit camera at distance·(cos p cos y, cos p sin y, sin p), looking at the
  // origin, world up +z. Camera coordinates: x right, y up, z toward the viewer.
  const double yaw = glm::radians(c.yaw), pitch = glm::radians(c.pitch);
  const glm::dvec3 back{std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch)};
  const glm::dvec3 right = glm::normalize(glm::cross(-back, glm::dvec3(0.0, 0.0, 1.0)));
  const glm::dvec3 up = glm::cross(right, -back);
  return glm::dmat3(right, up, back);
}

glm::dmat3 camera_to_world(const render::Camera& c) {
  scene::Camera s;
  s.yaw = c.yaw_deg;
  s.pitch = c.pitch_deg;
  return camera_to_world(s);
}

void update_layout(AppState& st, int fb_width, int fb_height, int win_width, int win_height) {
  Layout& l = st.layout;
  l.fb_width = fb_width;
  l.fb_height = fb_height;
  l.pixel_ratio = win_width > 0 ? static_cast<float>(fb_width) / static_cast<float>(win_width) : 1.0f;
  (void)win_height;
  const float scale = st.ui_scale * st.content_scale;
  // The panel: wide enough for a 3×3 matrix of signed numbers at the UI scale, at most 45% of the width.
  const int wanted = static_cast<int>(std::lround(kPanelWidthAtScale1 * scale));
  // Lecture mode: the view keeps the whole width (the class sees the slide's figure at full size),
  // the panel is a drawer over it, open only when asked for.
  l.drawer = lecture::lecture_on(st);
  const float fraction = l.drawer ? kDrawerMaxFraction : kPanelMaxFraction;
  const int fitted = std::min(wanted, static_cast<int>(static_cast<float>(fb_width) * fraction));
  l.panel_width = st.show_ui && !l.drawer ? fitted : 0;
  l.drawer_width = st.show_ui && l.drawer && st.drawer_open ? fitted : 0;
  l.view_width = std::max(fb_width - l.panel_width, 1);
  // The arcball's circle: centred on the 3D view (where the camera looks), in window coordinates.
  const double ratio = l.pixel_ratio;
  // (lecture mode: the frame ends above its caption band, lecture/caption.cpp)
  const double w = l.view_width / ratio, h = lecture::tiles_height(st) / ratio;
  // (during a drag the ball stays the one of the tile it started in: lecture/tile_ball.cpp)
  if (!st.arcball.dragging()) st.arcball.set_circle({w / 2.0, h / 2.0}, 0.42 * std::min(w, h));
}

void sync_scene(AppState& st) {
  std::string note;
  st.scene.body = orientation_of(st.rep, &note);
  st.scene.width = st.layout.view_width;
  st.scene.height = std::max(st.layout.fb_height, 1);
  // (a screenshot's scene draws as the window did; within what a scene file accepts)
  st.scene.line_scale = std::clamp(static_cast<double>(st.ui_scale * st.content_scale), 0.25, 8.0);
  const bool rings = st.rep.rep() == Rep::Euler && st.gimbal_rings;
  st.scene.overlays.gimbal_rings.show = rings;
  st.scene.overlays.gimbal_rings.sequence = rings ? orient::to_string(st.rep.sequence()) : std::string();
}

render::FrameDesc make_frame(const AppState& st) {
  render::FrameDesc f = render::frame_from_scene(st.scene, st.mesh);
  // Draw the stored numbers at face value (a drifted matrix shears, an unnormalized quaternion
  // distorts), turned by what the lag has not caught up with yet.
  const orient::Quat<double> behind = orient::hamilton(st.shown, orient::conjugate(st.shown_target));
  f.body = glm::dmat3(orient::matrix_from_quat(behind)) * glm::dmat3(st.rep.body_matrix());
  f.ui_scale = st.ui_scale * st.content_scale;
  if (f.gimbal) f.gimbal->locked = gimbal_status(st).locked;  // highlighted within 1° of the lock
  return f;
}

}  // namespace app

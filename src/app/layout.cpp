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
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"
#include "render/frame_from_scene.hpp"

namespace app {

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
  // The arcball's circle: centred on the 3D view (where the camera looks), in window coordinates
  // (lecture mode: the frame ends above its caption band, lecture/caption.cpp).
  BallTile view;
  view.x1 = static_cast<float>(l.view_width / l.pixel_ratio);
  view.y1 = static_cast<float>(lecture::tiles_height(st) / l.pixel_ratio);
  st.model.set_ball(view);
}

void sync_scene(AppState& st) {
  // (a screenshot's scene draws as the window did; within what a scene file accepts)
  const double line_scale = std::clamp(static_cast<double>(st.ui_scale * st.content_scale), 0.25, 8.0);
  st.model.sync_scene(st.layout.view_width, std::max(st.layout.fb_height, 1), line_scale);
}

render::FrameDesc make_frame(const AppState& st) {
  render::FrameDesc f = render::frame_from_scene(st.model.scene(), st.mesh);
  // Draw the stored numbers at face value (a drifted matrix shears, an unnormalized quaternion
  // distorts), turned by what the lag has not caught up with yet.
  const orient::Quat<double> behind = orient::hamilton(st.model.shown(), orient::conjugate(st.model.shown_target()));
  f.body = glm::dmat3(orient::matrix_from_quat(behind)) * glm::dmat3(st.model.rep().body_matrix());
  f.ui_scale = st.ui_scale * st.content_scale;
  if (f.gimbal) f.gimbal->locked = st.model.gimbal_status().locked;  // highlighted within 1° of the lock
  return f;
}

}  // namespace app

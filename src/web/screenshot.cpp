// app::take_screenshot and its companions in the browser (the desktop's are in app/screenshot.cpp,
// which writes through the image plugin): the frame is kept for page.js (screenshot.hpp).
#include "web/screenshot.hpp"

#include <algorithm>

#include "render/gl.hpp"

#include "app/app.hpp"
#include "app/lecture/lecture.hpp"
#include "scene/json.hpp"

namespace web {

Screenshot& last_screenshot() {
  static Screenshot shot;
  return shot;
}

}  // namespace web

namespace app {

std::filesystem::path next_screenshot_path(const std::filesystem::path& dir, std::time_t,
                                           const std::set<std::filesystem::path>&) {
  return dir / "orientlab.png";  // (the page names its download itself)
}

void take_screenshot(AppState& st, bool with_ui, const std::filesystem::path&) {
  // The state that reproduces this picture, as the desktop's: the scene as drawn, at the size read back.
  scene::Scene s = st.model.scene();
  s.overlays.ui_panel = with_ui && st.show_ui;
  s.width = with_ui ? st.layout.fb_width : st.layout.view_width;
  s.height = st.layout.fb_height;
  if (with_ui) {
    if (auto step = lecture::current_step(st)) {
      s.lecture = step;
      s.body = scene::Orientation{};  // the slide sets the body, ghosts and trails
      s.ghosts = {};
      s.trails = {};
    }
  }
  web::Screenshot& shot = web::last_screenshot();
  shot.width = s.width;
  shot.height = s.height;
  const std::size_t stride = static_cast<std::size_t>(s.width) * 4;
  std::vector<std::uint8_t> rows(stride * static_cast<std::size_t>(s.height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, s.width, s.height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  shot.rgba.resize(rows.size());
  for (int y = 0; y < s.height; ++y)  // GL is bottom-up, PNG top-down
    std::copy_n(rows.data() + static_cast<std::size_t>(s.height - 1 - y) * stride, stride,
                shot.rgba.data() + static_cast<std::size_t>(y) * stride);
  for (std::size_t i = 3; i < shot.rgba.size(); i += 4) shot.rgba[i] = 255;
  shot.scene_json = scene::write_scene(s);
}

void collect_screenshot_writes(AppState&, bool) {}  // nothing is written in the background here

}  // namespace app

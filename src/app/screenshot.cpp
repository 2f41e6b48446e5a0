// Screenshots (issue 4 §5): the current frame — the whole window with the panel, or the 3D view
// alone — as a PNG named by time, never overwriting, with the scene state embedded so
// `orientlab render --from-png SHOT.png` re-renders it.
#include <algorithm>
#include <cstdio>
#include <system_error>

#include <glad/gl.h>

#include "app/app.hpp"
#include "image/image.hpp"
#include "scene/json.hpp"

namespace app {
namespace {

// The current read framebuffer's rectangle, top row first, opaque.
image::Rgba8 read_pixels(int width, int height) {
  image::Rgba8 img;
  img.width = width;
  img.height = height;
  img.pixels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  std::vector<std::uint8_t> rows(img.pixels.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  const std::size_t stride = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y)  // GL is bottom-up, PNG top-down
    std::copy_n(rows.data() + static_cast<std::size_t>(height - 1 - y) * stride, stride,
                img.pixels.data() + static_cast<std::size_t>(y) * stride);
  for (std::size_t i = 3; i < img.pixels.size(); i += 4) img.pixels[i] = 255;
  return img;
}

}  // namespace

std::filesystem::path next_screenshot_path(const std::filesystem::path& dir, std::time_t when) {
  std::tm tm{};
  localtime_r(&when, &tm);
  char stamp[64];
  std::strftime(stamp, sizeof stamp, "orientlab-%Y%m%d-%H%M%S", &tm);
  std::filesystem::path p = dir / (std::string(stamp) + ".png");
  for (int i = 2; std::filesystem::exists(p); ++i) p = dir / (std::string(stamp) + "-" + std::to_string(i) + ".png");
  return p;
}

void take_screenshot(AppState& st, bool with_ui, const std::filesystem::path& explicit_path) {
  // The state that reproduces this picture: the scene as drawn, at the size read back.
  scene::Scene s = st.scene;
  s.overlays.ui_panel = with_ui && st.show_ui;
  s.width = with_ui ? st.layout.fb_width : st.layout.view_width;
  s.height = st.layout.fb_height;
  const image::Rgba8 img = read_pixels(s.width, s.height);
  std::filesystem::path path = explicit_path;
  try {
    if (path.empty()) {
      const std::filesystem::path dir = st.screenshots_dir.empty() ? "screenshots" : st.screenshots_dir;
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      if (ec) throw image::Error("cannot create the folder " + dir.string() + ": " + ec.message());
      path = next_screenshot_path(dir, std::time(nullptr));
    }
    image::write_png(path, img, scene::write_scene(s), explicit_path.empty() ? image::Overwrite::no : image::Overwrite::yes);
    st.screenshots_written.push_back(path.string());
    show_toast(st, "saved " + path.string() + (with_ui ? "" : " (3D view only)"), 4.0);
  } catch (const std::exception& e) {
    show_toast(st, std::string("screenshot failed: ") + e.what(), 6.0);
    std::fprintf(stderr, "orientlab: screenshot failed: %s\n", e.what());
  }
}

}  // namespace app

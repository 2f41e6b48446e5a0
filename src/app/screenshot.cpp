// Screenshots: the current frame — the whole window with the panel, or the 3D view
// alone — as a PNG named by time, never overwriting, with the scene state embedded so
// `orientlab render --from-png SHOT.png` re-renders it.
#include <cstdio>
#include <chrono>
#include <system_error>

#include "render/read_pixels.hpp"

#include "app/app.hpp"
#include "app/lecture/lecture.hpp"
#include "image/image.hpp"
#include "scene/json.hpp"

namespace app {
namespace {

// The current read framebuffer's rectangle, top row first, opaque.
pixels::Rgba8Image read_pixels(int width, int height) {
  pixels::Rgba8Image img;
  render::read_pixels(width, height, img);
  render::make_opaque(img);
  return img;
}

// A screenshot that was not written: said in the window and on stderr, and counted, so the window's exit
// status at quit is 1.
void report_failure(AppState& st, const std::string& why) {
  show_toast(st, "screenshot failed: " + why, 6.0);
  std::fprintf(stderr, "orientlab: screenshot failed: %s\n", why.c_str());
  ++st.screenshot_failures;
}

}  // namespace

std::filesystem::path next_screenshot_path(const std::filesystem::path& dir, std::time_t when,
                                           const std::set<std::filesystem::path>& reserved) {
  std::tm tm{};
  localtime_r(&when, &tm);
  char stamp[64];
  std::strftime(stamp, sizeof stamp, "orientlab-%Y%m%d-%H%M%S", &tm);
  auto taken = [&](const std::filesystem::path& p) { return reserved.count(p) > 0 || std::filesystem::exists(p); };
  std::filesystem::path p = dir / (std::string(stamp) + ".png");
  for (int i = 2; taken(p); ++i) p = dir / (std::string(stamp) + "-" + std::to_string(i) + ".png");
  return p;
}

void take_screenshot(AppState& st, bool with_ui, const std::filesystem::path& explicit_path) {
  // The state that reproduces this picture: the scene as drawn, at the size read back.
  scene::Scene s = st.scene;
  s.overlays.ui_panel = with_ui && st.show_ui;
  s.width = with_ui ? st.layout.fb_width : st.layout.view_width;
  s.height = st.layout.fb_height;
  if (with_ui) {  // a lecture step: `orientlab render --from-png` draws that step again, tiles and caption
    if (auto step = lecture::current_step(st)) {
      s.lecture = step;
      s.body = scene::Orientation{};  // the slide sets the body, ghosts and trails
      s.ghosts = {};
      s.trails = {};
    }
  }
  pixels::Rgba8Image img = read_pixels(s.width, s.height);
  std::filesystem::path path = explicit_path;
  if (path.empty()) {
    const std::filesystem::path dir = st.screenshots_dir.empty() ? "screenshots" : st.screenshots_dir;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) {
      report_failure(st, "cannot create the folder " + dir.string() + ": " + ec.message());
      return;
    }
    path = next_screenshot_path(dir, std::time(nullptr), st.reserved_names);
  }
  st.reserved_names.insert(path);
  const image::Overwrite overwrite = image::Overwrite::no;  // never replace a file, named or not
  std::string json = scene::write_scene(s);
  st.pending_writes.push_back(
      {path.string(), std::async(std::launch::async, [path, img = std::move(img), json = std::move(json), overwrite] {
         try {
           image::write_png(path, img, json, overwrite);
           return std::string();
         } catch (const std::exception& e) {
           return std::string(e.what()).empty() ? std::string("unknown error") : std::string(e.what());
         }
       })});
  show_toast(st, "saving " + path.string() + "…", 10.0);
}

void collect_screenshot_writes(AppState& st, bool wait) {
  for (auto it = st.pending_writes.begin(); it != st.pending_writes.end();) {
    if (!wait && it->result.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
      ++it;
      continue;
    }
    const std::string error = it->result.get();
    if (error.empty()) {
      st.screenshots_written.push_back(it->path);
      show_toast(st, "saved " + it->path, 4.0);
    } else {
      report_failure(st, error);
    }
    st.reserved_names.erase(it->path);
    it = st.pending_writes.erase(it);
  }
}

}  // namespace app

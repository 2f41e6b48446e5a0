#include "cli/figures.hpp"

#include <cctype>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/json.hpp"
#include "scene/resolve.hpp"

#include "app/lecture/lecture.hpp"
#include "app/offscreen_panel.hpp"

namespace cli {

namespace fs = std::filesystem;

bool has_motion(const scene::Scene& s) {
  return s.lecture.has_value() || !std::holds_alternative<scene::Orientation>(s.body);
}

scene::Scene moment_of(const scene::Scene& s, int i, int n, int fps) {
  if (!s.lecture) return scene::frame_of(s, i, n);
  scene::Scene out = s;
  out.lecture->time = double(i) / double(fps);
  return out;
}

void check_moment(const scene::Scene& s) {
  app::check_lecture_step(s);
  (void)scene::resolve(s);
}

void check_moments(const scene::Scene& s, int n, int fps) {
  for (int i = 0; i < n; ++i) check_moment(moment_of(s, i, n, fps));
}

fs::path scene_beside(const fs::path& gif) {
  fs::path p = gif;
  return p.replace_filename(gif.stem().string() + ".scene.json");
}

void check_animation(const scene::Scene& s, const AnimationOptions& a) {
  if (!has_motion(s))
    throw std::invalid_argument("--animation needs a scene with an \"interpolation\", an \"integration\" or a "
                                "\"lecture\" step to animate");
  // Every frame is held until the GIF is written, and once more while it is encoded: refuse up front what
  // memory could not hold (1 GiB of frames, so about 2 GiB at the peak).
  constexpr double kMaxBytes = 1.0 * 1024 * 1024 * 1024;
  if (double(s.width) * double(s.height) * 4.0 * double(a.frames) > kMaxBytes)
    throw std::invalid_argument("--animation: " + std::to_string(a.frames) + " frames of " + std::to_string(s.width) +
                                "x" + std::to_string(s.height) + " exceed the 1 GiB an animation may hold");
}

void write_animation(SceneRenderer& renderer, const scene::Scene& s, const fs::path& gif, const AnimationOptions& a,
                     image::Overwrite overwrite) {
  check_animation(s, a);
  image::Animation animation;
  animation.fps = a.fps;
  for (int i = 0; i < a.frames; ++i) animation.frames.push_back(renderer.render(moment_of(s, i, a.frames, a.fps)));
  image::write_gif(gif, animation, scene::write_scene(moment_of(s, 0, a.frames, a.fps)), scene_beside(gif), overwrite);
}

std::string slug(const std::string& title) {
  std::string out;
  for (const char c : title) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 128 && std::isalnum(u)) {
      out += char(std::tolower(u));
    } else if (!out.empty() && out.back() != '-') {
      out += '-';
    }
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out;
}

namespace {

// The views whose figure moves (the race of interpolation and integration methods); the others are still.
bool view_animates(const std::string& view) { return view == "interpolation" || view == "integration"; }

std::string two_digits(int n) {
  std::string s = std::to_string(n);
  if (s.size() < 2) s.insert(0, 1, '0');
  return s;
}

}  // namespace

void write_lecture_figures(SceneRenderer& renderer, const LectureFiguresOptions& o) {
  const auto& slides = app::lecture::slides();
  const auto overwrite = o.force ? image::Overwrite::yes : image::Overwrite::no;
  std::error_code ec;
  fs::create_directories(o.dir, ec);
  if (ec) throw image::Error(o.dir.string() + ": cannot create the folder: " + ec.message());
  const int n = int(slides.size());
  const auto stem_of = [&](int i) { return o.dir / (two_digits(i + 1) + "-" + slug(slides[size_t(i)].title)); };
  const auto step_scene = [&](int i) {
    scene::Scene s;
    s.width = o.width;
    s.height = o.height;
    s.overlays.ui_panel = o.panel;
    s.lecture = scene::LectureStep{i + 1, std::nullopt, false, std::nullopt};
    return s;
  };
  // Sizes, animations and every moment checked before anything is drawn, so a bad request leaves no folder
  // half-filled.
  if (const std::string why = scene::size_problem(step_scene(0)); !why.empty())
    throw std::invalid_argument("--width/--height: " + why);
  for (int i = 0; i < n; ++i) {
    check_moment(step_scene(i));
    if (o.animated && view_animates(slides[size_t(i)].view)) {
      check_animation(step_scene(i), o.animation);
      check_moments(step_scene(i), o.animation.frames, o.animation.fps);
    }
  }
  if (!o.force)  // refuse before drawing anything, so a folder of figures is never left half-replaced
    for (int i = 0; i < n; ++i)
      for (const char* ext : {".png", ".gif", ".scene.json"}) {
        fs::path p = stem_of(i);
        p += ext;
        if (fs::exists(p)) throw image::Error(p.string() + ": already exists (use --force to overwrite)");
      }
  for (int i = 0; i < n; ++i) {
    const scene::Scene s = step_scene(i);
    const fs::path stem = stem_of(i);
    fs::path png = stem;
    png += ".png";
    image::write_png(png, renderer.render(s), scene::write_scene(s), overwrite);
    // Built up with += : GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
    std::string line = "[";
    line += std::to_string(i + 1);
    line += "/";
    line += std::to_string(n);
    line += "] ";
    line += png.string();
    if (o.animated && view_animates(slides[size_t(i)].view)) {
      fs::path gif = stem;
      gif += ".gif";
      write_animation(renderer, s, gif, o.animation, overwrite);
      line += " ";
      line += gif.string();
    }
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  }
}

}  // namespace cli

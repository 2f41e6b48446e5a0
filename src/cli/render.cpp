// orientlab render: a scene file (or the scene embedded in an orientlab PNG) to PNG, offscreen, no display.
//   orientlab render --scene F.json --out F.png [--width W --height H] [--backend osmesa|egl] [--frames N] [--force]
//   orientlab render --from-png SHOT.png --out AGAIN.png          (pixel-identical re-render)
//   orientlab render --scene F.json --frames N --animation F.gif [--fps R]  (one animated GIF)
//   orientlab render --lecture-figures DIR [--width W --height H] [--panel] [--animated]  (the lecture's figures)
// Every PNG carries the exact scene it was rendered from (attribute "orientlab:scene"), so it can be re-rendered.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "cli/figures.hpp"
#include "sys/option_checks.hpp"
#include "cli/scene_render.hpp"
#include "image/image.hpp"
#include "render/mesh_loader.hpp"
#include "scene/json.hpp"
#include "scene/resolve.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kSynopsis =
    "orientlab render (--scene F.json | --from-png SHOT.png) (--out F.png | --frames N --animation F.gif) "
    "[--width W] [--height H] [--backend osmesa|egl] [--frames N] [--fps R] [--force]\n"
    "       orientlab render --lecture-figures DIR [--width W] [--height H] [--panel] [--animated] [--force]";

const char* const kDetails =
    "Renders offscreen (OSMesa or EGL, no display needed) and writes a PNG through OpenImageIO: atomically\n"
    "(a temporary file beside it, then renamed), never over an existing file unless --force.\n"
    "The PNG carries the full scene as the text attribute \"orientlab:scene\" (see `oiiotool --info -v`),\n"
    "so `orientlab render --from-png SHOT.png --out AGAIN.png` renders the same pixels again.\n"
    "--frames N renders the scene's motion as N numbered PNGs, F_000.png ... : an interpolation at\n"
    "t = 0, 1/(N-1), ..., 1, or an integration after 0, ..., steps steps (evenly spread).\n"
    "--animation F.gif writes those N frames as one animated GIF (--fps frames per second, looping\n"
    "forever); a lecture step ({\"lecture\": {\"slide\": 18}}) is animated in real time, frame i\n"
    "at i/fps seconds into the step. A GIF has no room for the scene: the first frame's is written beside it\n"
    "as F.scene.json.\n"
    "--lecture-figures DIR writes every lecture step as DIR/NN-slug.png (1280x720 unless --width/--height;\n"
    "--panel: with the window's side panel), and with --animated the animated steps as DIR/NN-slug.gif too.\n\n"
    "Examples:\n"
    "  orientlab render --scene tests/golden/scenes/lecture_z90.json --out z90.png\n"
    "  orientlab render --scene tests/golden/scenes/interp_matrix_lerp_050.json --out lerp.png --frames 9\n"
    "  orientlab render --scene tests/golden/scenes/interp_slerp_050.json --frames 20 --animation slerp.gif\n"
    "  orientlab render --lecture-figures figures --animated\n";

// F.png, frame 3 of 12 → F_003.png (at least three digits, more if N needs them).
fs::path numbered(const fs::path& out, int i, int n) {
  const std::size_t digits = std::max<std::size_t>(3, std::to_string(n - 1).size());
  std::string index = std::to_string(i);
  index.insert(0, digits - index.size(), '0');
  fs::path p = out;
  p.replace_filename(out.stem().string() + "_" + index + out.extension().string());
  return p;
}

struct Options {
  std::string scene_file, from_png, out, backend = "osmesa", animation, lecture_figures;
  int width = 0, height = 0, frames = 0, fps = 10;
  bool force = false, panel = false, animated = false;
};

scene::Scene load_input(const Options& o) {
  if (!o.scene_file.empty()) return scene::load_scene_file(o.scene_file);
  const image::Png png = image::read_png(o.from_png);
  if (!png.scene_json)
    throw image::Error(o.from_png + ": has no embedded scene (attribute \"orientlab:scene\"): it was not written by "
                       "orientlab");
  // Untrusted (PNGs are shared): its mesh only from the PNG's own folder or below. Goldens store their OBJ
  // relative to their own folder, so they do not depend on the checkout's location.
  return scene::parse_embedded_scene(*png.scene_json, o.from_png);
}

image::Overwrite overwrite_of(const Options& o) { return o.force ? image::Overwrite::yes : image::Overwrite::no; }

int render_all(const Options& o) {
  scene::Scene s = load_input(o);
  if (o.width > 0) s.width = o.width;
  if (o.height > 0) s.height = o.height;
  if (const std::string why = scene::size_problem(s); !why.empty()) throw std::invalid_argument("--width/--height: " + why);

  // Only the paths up front: each frame's scene is made when it is drawn (a copy per frame of a scene with
  // 256 ghosts, for 100,000 frames, would take gigabytes).
  std::vector<fs::path> paths;
  if (o.frames > 0 && !o.out.empty()) {
    if (!cli::has_motion(s))
      throw std::invalid_argument("--frames needs a scene with an \"interpolation\", an \"integration\" or a "
                                  "\"lecture\" step to animate");
    for (int i = 0; i < o.frames; ++i) paths.push_back(numbered(o.out, i, o.frames));
  } else if (!o.out.empty()) {
    paths.push_back(o.out);
  }
  if (!o.animation.empty()) cli::check_animation(s, {o.frames, o.fps});
  if (o.frames > 0) cli::check_moments(s, o.frames, o.fps);  // a later frame that fails must not leave earlier ones
  if (!o.animation.empty() && !o.force)
    for (const fs::path& p : {fs::path(o.animation), cli::scene_beside(o.animation)})
      if (fs::exists(p)) throw image::Error(p.string() + ": already exists (use --force to overwrite)");
  // Refuse before rendering anything, so a sequence is never left half-replaced; the write itself checks again
  // atomically (link(2)) in case a file appears meanwhile.
  if (!o.force)
    for (const auto& path : paths)
      if (fs::exists(path)) throw image::Error(path.string() + ": already exists (use --force to overwrite)");

  cli::SceneRenderer renderer(platform::parse_backend(o.backend));
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const scene::Scene frame = o.frames > 0 ? cli::moment_of(s, int(i), o.frames, o.fps) : s;
    const pixels::Rgba8Image picture = renderer.render(frame);
    image::write_png(paths[i], picture, scene::write_scene(frame), o.force ? image::Overwrite::yes : image::Overwrite::no);
    std::printf("%s\n", paths[i].c_str());
  }
  if (!o.animation.empty()) {
    cli::write_animation(renderer, s, o.animation, {o.frames, o.fps}, overwrite_of(o));
    std::printf("%s\n", o.animation.c_str());
  }
  return cli::kExitOk;
}

int render_lecture_figures(const Options& o) {
  cli::LectureFiguresOptions f;
  f.dir = o.lecture_figures;
  if (o.width > 0) f.width = o.width;
  if (o.height > 0) f.height = o.height;
  f.panel = o.panel;
  f.animated = o.animated;
  if (o.frames > 0) f.animation.frames = o.frames;
  f.animation.fps = o.fps;
  f.force = o.force;
  cli::SceneRenderer renderer(platform::parse_backend(o.backend));
  cli::write_lecture_figures(renderer, f);
  return cli::kExitOk;
}

}  // namespace

int run_render(int argc, char** argv) {
  CLI::App app{"Render a scene offscreen to PNG (no display needed).", "orientlab render"};
  Options o;
  auto* scene_opt = app.add_option("--scene", o.scene_file, "scene file (JSON, docs/scene-format.md)");
  auto* png_opt = app.add_option("--from-png", o.from_png, "re-render the scene embedded in an orientlab PNG");
  scene_opt->excludes(png_opt);
  app.add_option("--out", o.out, "PNG to write (with --frames: the pattern, F.png -> F_000.png ...)");
  app.add_option("--animation", o.animation, "with --frames: the motion as one animated GIF");
  app.add_option("--fps", o.fps, "the GIF's frames per second (default 10)")->check(sys::integer_in(1, 100));
  auto* figures_opt = app.add_option("--lecture-figures", o.lecture_figures,
                                     "write every lecture step as DIR/NN-slug.png");
  figures_opt->excludes(scene_opt)->excludes(png_opt);
  app.add_flag("--panel", o.panel, "with --lecture-figures: the window's side panel beside the view");
  app.add_flag("--animated", o.animated, "with --lecture-figures: the animated steps as GIF too (--frames, default 40)");
  app.add_option("--width", o.width, "image width in pixels (overrides the scene's)")->check(sys::integer_in(16, 8192));
  app.add_option("--height", o.height, "image height in pixels (overrides the scene's)")->check(sys::integer_in(16, 8192));
  app.add_option("--backend", o.backend, "offscreen GL context: osmesa (default) or egl")
      ->check(CLI::IsMember({"osmesa", "egl"}));
  app.add_option("--frames", o.frames, "render the scene's motion as N >= 2 numbered PNGs")->check(sys::integer_in(2, 100000));
  app.add_flag("--force", o.force, "overwrite existing output files");
  app.footer(kDetails);
  if (auto status = cli::parse_command_line(app, kSynopsis, argc, argv)) return *status;
  if (!o.lecture_figures.empty()) {
    if (!o.out.empty() || !o.animation.empty())
      return cli::usage_error(app, kSynopsis, "--lecture-figures names its own files: leave out --out and --animation");
  } else {
    if (o.scene_file.empty() && o.from_png.empty()) return cli::usage_error(app, kSynopsis, "give --scene or --from-png");
    if (o.out.empty() && o.animation.empty()) return cli::usage_error(app, kSynopsis, "give --out or --animation");
    if (!o.animation.empty() && o.frames == 0)
      return cli::usage_error(app, kSynopsis, "--animation needs --frames N (N >= 2)");
  }
  if ((o.panel || o.animated) && o.lecture_figures.empty())
    return cli::usage_error(app, kSynopsis, "--panel and --animated go with --lecture-figures");

  try {
    return o.lecture_figures.empty() ? render_all(o) : render_lecture_figures(o);
  } catch (const scene::ParseError& e) {
    std::fprintf(stderr, "orientlab render: %s\n", e.what());
    return cli::kExitUsage;
  } catch (const image::WriteError& e) {  // a full disk, no permission: not bad input
    std::fprintf(stderr, "orientlab render: %s\n", e.what());
    return cli::kExitFailure;
  } catch (const image::Error& e) {
    std::fprintf(stderr, "orientlab render: %s\n", e.what());
    return cli::kExitUsage;
  } catch (const render::MeshError& e) {
    std::fprintf(stderr, "orientlab render: %s\n", e.what());
    return cli::kExitUsage;
  } catch (const std::invalid_argument& e) {  // --frames on a still, a path through the zero quaternion, ui_panel
    std::fprintf(stderr, "orientlab render: %s\n", e.what());
    return cli::kExitUsage;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "orientlab render: out of memory\n");
    return cli::kExitFailure;
  } catch (const std::exception& e) {  // no GL context, shader errors, a failed write
    std::fprintf(stderr, "orientlab render: %s\n", e.what());
    return cli::kExitFailure;
  }
}

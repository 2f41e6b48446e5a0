#include "app/options.hpp"

#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "app/lecture/host.hpp"
#include "sys/option_checks.hpp"

namespace app {

void parse_size(const std::string& text, int& width, int& height) {
  const auto x = text.find_first_of("xX");
  auto side = [&](const std::string& s) {
    std::size_t used = 0;
    int v = 0;
    try {
      v = std::stoi(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (s.empty() || used != s.size() || v < 1 || v > 16384)
      throw OptionsError("--size: expected WxH with each side 1…16384, e.g. 1280x720, got '" + text + "'");
    return v;
  };
  if (x == std::string::npos)
    throw OptionsError("--size: expected WxH with each side 1…16384, e.g. 1280x720, got '" + text + "'");
  width = side(text.substr(0, x));
  height = side(text.substr(x + 1));
}

Options parse_options(int argc, char** argv) {
  Options o;
  CLI::App cli{"orientlab — the interactive demo: drag the airplane, choose the representation it is stored in"};
  cli.name("orientlab");
  std::string size;
  bool no_vsync = false;
  cli.add_option("--scene", o.scene_path, "scene JSON to start from (default: the built-in airplane)")
      ->check(CLI::ExistingFile);
  cli.add_option("--mesh", o.mesh_path, "OBJ mesh to show instead of the scene's")->check(CLI::ExistingFile);
  cli.add_option("--size", size, "window size WxH in screen coordinates (default 1280x720, made smaller to fit the screen)");
  cli.add_flag("--fullscreen", o.fullscreen, "fullscreen on the primary monitor");
  cli.add_flag("--no-vsync", no_vsync, "do not wait for the display's refresh (for --frame-stats)");
  cli.add_option("--quit-after-frames", o.quit_after_frames, "close after N frames")
      ->check(sys::integer_in(0, 1LL << 40));
  cli.add_option("--quit-after-drawn-frames", o.quit_after_drawn_frames,
                 "close after N frames that drew anything (benchmarks; not with --screenshot-on-quit)")
      ->check(sys::integer_in(0, 1LL << 40));
  cli.add_option("--screenshot-on-quit", o.screenshot_on_quit, "write the last frame to this PNG on exit");
  cli.add_flag("--screenshot-no-ui", o.screenshot_no_ui, "... without the panels");
  cli.add_flag("--frame-stats", o.frame_stats, "print frame-time p50/p95/p99 (ms) and start-up time at exit");
  cli.add_flag("--print-state-on-quit", o.print_state_on_quit, "print the final state as JSON on stdout");
  cli.add_option("--state-file", o.state_file, "after every frame, write the state JSON to this file (for tests)");
  cli.add_option("--screenshots-dir", o.screenshots_dir, "folder for S / F12 screenshots (default screenshots/)");
  float scale = 0.0f;
  auto* scale_opt = cli.add_option("--ui-scale", scale, "UI scale for this run (0.5…4; Ctrl +/- to change)")
                        ->check(sys::number_in(0.5, 4.0));
  cli.add_flag("--no-settings", o.no_settings, "neither read nor write ~/.config/orientlab/settings.json");
  cli.add_option("--view", o.view, "open this view: explore, interpolation, integration, ...")
      ->check(CLI::IsMember(lecture::view_ids()));
  cli.add_option("--slide", o.slide, "start in lecture mode at slide N (PageDown / PageUp step)")
      ->check(sys::integer_in(1, static_cast<long long>(lecture::slides().size())));
  cli.add_flag("--full-redraw", o.full_redraw, "draw the whole window every frame, not only what changed");
  double fixed_dt = 0.0;
  auto* fixed_opt = cli.add_option("--fixed-dt", fixed_dt,
                                   "every frame advances exactly S seconds (reproducible screenshots)")
                        ->check(sys::number_in(1e-4, 1.0));
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(cli.help().c_str(), stdout);
    o.help_shown = true;
    return o;
  } catch (const CLI::ParseError& e) {
    throw OptionsError(e.what());
  }
  if (!size.empty()) {
    int w = 0, h = 0;
    parse_size(size, w, h);
    o.width = w;
    o.height = h;
  }
  if (*scale_opt) o.ui_scale = scale;
  if (*fixed_opt) o.fixed_dt = fixed_dt;
  o.vsync = !no_vsync;
  return o;
}

}  // namespace app

#pragma once
// The window's start-up options. parse_options never exits: it returns the
// options, or throws OptionsError with CLI11's message (exit 2), or sets help_shown.
#include <optional>
#include <stdexcept>
#include <string>

namespace app {

struct Options {
  std::string scene_path;             // --scene F.json (empty: the built-in airplane scene)
  std::string mesh_path;              // --mesh F.obj (overrides the scene's mesh)
  std::optional<int> width, height;   // --size WxH (screen coordinates); default from the scene / 1280×720
  bool fullscreen = false;            // --fullscreen
  bool vsync = true;                  // --no-vsync turns it off (for --frame-stats)
  long quit_after_frames = -1;        // --quit-after-frames N (−1: run until closed)
  // --quit-after-drawn-frames N: close after N frames that drew anything (benchmarks: a window drawn
  // in parts, window_damage.hpp, has frames with nothing to draw, which cost next to nothing).
  long quit_after_drawn_frames = -1;
  std::string screenshot_on_quit;     // --screenshot-on-quit F.png (what the window shows, UI included)
  bool screenshot_no_ui = false;      // --screenshot-no-ui: that screenshot without the panels
  bool frame_stats = false;           // --frame-stats: p50/p95/p99 frame time in ms at exit
  bool print_state_on_quit = false;   // --print-state-on-quit: the state as JSON on stdout (for tests)
  // --state-file F: the same JSON rewritten (atomically) after every frame, so that a test can wait
  // for the state it needs (a key handled, the cursor seen, the demo at the lock) instead of sleeping.
  std::string state_file;
  std::string screenshots_dir = "screenshots";  // --screenshots-dir DIR (S / F12 / the button)
  std::optional<float> ui_scale;      // --ui-scale S (overrides the remembered one, not saved)
  bool no_settings = false;           // --no-settings: neither read nor write ~/.config/orientlab
  std::string view;                   // --view ID: open a view (lecture/registry.cpp)
  int slide = 0;                      // --slide N: start lecture mode at slide N (1-based; 0 = off)
  // --fixed-dt S: every frame advances the animations (and ImGui) by exactly S seconds instead of the
  // wall clock: the same frame count gives the same pixels (docs figures, tests; the offscreen
  // lecture frames run with 1/60 and, unlike the window, leave the comparison's measured ns out).
  std::optional<double> fixed_dt;
  // The comparison view measures its "compose ns" and "rotate ns" rows (false: left out, "—", as in
  // the offscreen frames — the browser page under fixed_dt, whose frames are compared with the goldens).
  bool comparison_times = true;
  // --full-redraw: draw and show the whole window every frame, even where a software-rendered
  // window could draw only what changed (window_damage.hpp) — the reference the tests compare with.
  bool full_redraw = false;
  bool help_shown = false;
};

struct OptionsError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

Options parse_options(int argc, char** argv);

// "1280x720" → (1280, 720); throws OptionsError for anything else (each side 1 … 16384).
void parse_size(const std::string& text, int& width, int& height);

}  // namespace app

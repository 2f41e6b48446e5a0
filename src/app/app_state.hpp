#pragma once
// The demo's one state struct (like a Dear ImGui backend's: init, per-frame functions, shutdown
// all take it). Input writes it, the panels read and edit it, the frame is drawn from it, and its
// scene part is what screenshots embed and `orientlab render` reproduces.
#include <cstddef>
#include <deque>
#include <filesystem>
#include <future>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/demo_model.hpp"
#include "app/frame_stats.hpp"
#include "app/options.hpp"
#include "app/rep_state.hpp"
#include "app/settings.hpp"
#include "app/ui_style.hpp"
#include "orient/types.hpp"
#include "render/frame.hpp"
#include "render/frame_from_scene.hpp"
#include "render/mesh_data.hpp"
#include "scene/scene.hpp"

namespace platform {
class GlfwWindow;
}
namespace render {
class Renderer;
class Mesh;
}  // namespace render
namespace app::lecture {
struct ViewHost;  // the lecture views and lecture mode (lecture/host.hpp)
}

namespace app {

// Deletes the host where its type is complete (lecture/host.cpp), so AppState's users need not
// include the views.
struct ViewHostDeleter {
  void operator()(lecture::ViewHost* h) const;
};

struct Toast {
  std::string text;
  double until = 0.0;  // app time (s) when it fades out
};

// Where the frame is: the 3D view on the left, the side panel on the right (framebuffer pixels).
struct Layout {
  int fb_width = 0, fb_height = 0;
  int view_width = 0;   // the 3D view: x in [0, view_width)
  int panel_width = 0;  // 0 when the UI is hidden, or the panel is a drawer
  // Lecture mode: the view takes the whole width and the panel is a drawer over its right side,
  // drawer_width wide when open (0: closed; layout.cpp update_layout).
  bool drawer = false;
  int drawer_width = 0;
  float pixel_ratio = 1.0f;  // framebuffer pixels per window coordinate (high-DPI)
};

struct AppState {
  Options options;
  Settings settings;
  std::filesystem::path settings_file;

  // Platform and GL (null in the offscreen panel renderer, which only uses the parts below).
  platform::GlfwWindow* window = nullptr;
  render::Renderer* renderer = nullptr;
  std::optional<render::MeshData> mesh_data;  // the scene's OBJ, read before the window opens
  const render::Mesh* mesh = nullptr;          // ... uploaded once GL is up (owned by the front end; null: the airplane)

  // What is shown — the scene, the stored orientation, the arcball, the gimbal demo, the lecture's
  // position — changed only through its commands (demo_model.hpp). The rest of AppState is the
  // front end's: layout, fonts, panels, screenshots, input bookkeeping.
  DemoModel model;

  float ui_scale = 1.0f;       // the user's scale (Ctrl +/−), remembered
  float content_scale = 1.0f;  // the monitor's (high-DPI)
  bool fonts_dirty = true;
  UiFonts fonts;
  bool show_ui = true;
  bool drawer_open = false;  // the lecture-mode drawer (Tab, its button); closed at every start
  Layout layout;
  // What the renderer's canvas holds now: the 3D view's tiles (canvas.cpp draw_canvas).
  struct DrawnTile {
    render::FrameDesc frame;
    int x = 0, y = 0;
  };
  std::vector<DrawnTile> last_tiles;

  Toast toast;

  // Screenshots asked for since the last frame (several presses can land in one frame):
  // how many of the whole window with the UI, and of the 3D view alone.
  int screenshots_with_ui = 0;
  int screenshots_view_only = 0;
  bool window_exposed = true;  // the window's pixels were lost (shown again, uncovered): draw all of it
  // Frames drawn only where they changed (window_damage.hpp), and the share of the window drawn,
  // summed over the frames (--print-state-on-quit, --frame-stats).
  bool window_in_parts = false;
  bool window_mostly_changed = false;  // the last frame changed over more than half the window
  double window_drawn_share = 0.0;
  std::filesystem::path screenshot_path;  // set: exactly this file (--screenshot-on-quit), else by time
  std::string screenshots_dir;
  char screenshots_dir_edit[512] = {};
  std::vector<std::string> screenshots_written;
  int screenshot_failures = 0;  // writes that failed: the window then exits 1
  // PNG encoding (and loading OpenImageIO for the first one, ~1 s) runs in the background so the
  // lecture never freezes; each future yields "" or the error. Names are reserved when taken.
  struct PendingWrite {
    std::string path;
    std::future<std::string> result;
  };
  std::vector<PendingWrite> pending_writes;
  std::set<std::filesystem::path> reserved_names;

  // Key presses since the last frame, queued by a GLFW callback: ImGui 1.86 polls key state once
  // per frame and misses a press and release that fall between two frames (xdotool's chords do).
  struct KeyPress {
    int key = 0;
    bool ctrl = false, shift = false;
  };
  std::vector<KeyPress> key_presses;
  // What the window has taken in, for tests that wait on --state-file rather than sleep: key presses
  // counted as GLFW delivers them (modifiers included), and the cursor (window coordinates) and the
  // mouse buttons as the last frame's input handling saw them.
  struct InputSeen {
    long key_presses = 0;
    float cursor_x = 0.0f, cursor_y = 0.0f;
    bool buttons[3] = {};
  };
  InputSeen input_seen;

  // The lecture views and lecture mode, created on first use (lecture/host.hpp); AppState its one owner.
  std::unique_ptr<lecture::ViewHost, ViewHostDeleter> lecture_host;

  FrameStats stats;
  long frame = 0;
  double time = 0.0;  // seconds since start
  double dt = 0.0;
};

// Messages the panel shows and tests read (--print-state-on-quit).
inline constexpr const char* kGimbalLockMessage = "gimbal lock: one degree of freedom lost";

void show_toast(AppState& st, std::string text, double seconds = 4.0);

}  // namespace app

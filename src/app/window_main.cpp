// `orientlab` (no sub-command) / `orientlab window`: the interactive demo. Start-up, the frame
// loop and shutdown; everything else takes the one AppState (app_state.hpp).
#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "render/gl.hpp"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

#include "app/app.hpp"
#include "app/frame.hpp"
#include "app/imgui_context.hpp"
#include "app/window.hpp"
#include "orient/quaternion.hpp"
#include "platform/glfw_window.hpp"
#include "render/frame_from_scene.hpp"
#include "render/mesh.hpp"
#include "render/mesh_loader.hpp"
#include "render/renderer.hpp"
#include "scene/json.hpp"

namespace app {
namespace {

constexpr int kExitUsage = 2;

// SIGTERM / SIGINT (a terminal's Ctrl-C, `kill`, a session ending) close the window as its close
// button does, so screenshots still being written are finished, not lost.
volatile std::sig_atomic_t g_close_requested = 0;
extern "C" void request_close(int) { g_close_requested = 1; }
void close_on_signals() {
  std::signal(SIGTERM, request_close);
  std::signal(SIGINT, request_close);
}

// The built-in scene: the scene state's documented defaults (the airplane, camera, background).
scene::Scene default_scene() { return scene::Scene{}; }

// Everything that can fail because of the user's input, before any window opens.
bool load_inputs(AppState& st) {
  const Options& o = st.options;
  scene::Scene scene;
  try {
    scene = o.scene_path.empty() ? default_scene() : scene::load_scene_file(o.scene_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orientlab: %s\n", e.what());
    return false;
  }
  if (!o.mesh_path.empty()) scene.mesh = std::filesystem::absolute(o.mesh_path).string();
  // As `render` without --force: never replace a file (checked again atomically when it is written).
  std::error_code exists_error;
  if (!o.screenshot_on_quit.empty() && std::filesystem::exists(o.screenshot_on_quit, exists_error)) {
    std::fprintf(stderr, "orientlab: --screenshot-on-quit %s: already exists (not overwritten)\n",
                 o.screenshot_on_quit.c_str());
    return false;
  }
  try {
    st.mesh_data = render::load_scene_mesh(scene);  // a bad OBJ is bad input: say so before any window
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orientlab: %s\n", e.what());
    return false;
  }
  scene.overlays.ui_panel = false;
  std::string note;
  try {
    st.model.load(scene, &note);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orientlab: %s: %s\n", o.scene_path.c_str(), e.what());
    return false;
  }
  if (!note.empty()) show_toast(st, note, 6.0);
  if (!o.no_settings) {
    st.settings_file = settings_path();
    std::vector<std::string> warnings;
    st.settings = load_settings(st.settings_file, &warnings);
    for (const std::string& w : warnings) std::fprintf(stderr, "orientlab: %s\n", w.c_str());
  }
  st.screenshots_dir = o.screenshots_dir;
  std::snprintf(st.screenshots_dir_edit, sizeof st.screenshots_dir_edit, "%s", st.screenshots_dir.c_str());
  return true;
}

void on_key(GLFWwindow* w, int key, int /*scancode*/, int action, int mods) {
  if (action != GLFW_PRESS) return;
  auto* st = static_cast<AppState*>(glfwGetWindowUserPointer(w));
  ++st->input_seen.key_presses;
  st->key_presses.push_back({key, (mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_SHIFT) != 0});
}

void on_refresh(GLFWwindow* w) { static_cast<AppState*>(glfwGetWindowUserPointer(w))->window_exposed = true; }

// ImGui's GLFW backend for the window's ImGui session (imgui_context.hpp), with the demo's own
// key and refresh callbacks installed first: the backend chains to callbacks installed before it.
class GlfwImGuiInput {
 public:
  explicit GlfwImGuiInput(AppState& st) {
    glfwSetWindowUserPointer(st.window->handle(), &st);
    glfwSetKeyCallback(st.window->handle(), on_key);
    glfwSetWindowRefreshCallback(st.window->handle(), on_refresh);
    ImGui_ImplGlfw_InitForOpenGL(st.window->handle(), true);
  }
  ~GlfwImGuiInput() { ImGui_ImplGlfw_Shutdown(); }
  GlfwImGuiInput(const GlfwImGuiInput&) = delete;
  GlfwImGuiInput& operator=(const GlfwImGuiInput&) = delete;
};

void choose_ui_scale(AppState& st) {
  st.content_scale = st.window->content_scale();
  int w = 0, h = 0;
  st.window->framebuffer_size(w, h);
  if (st.options.ui_scale) st.ui_scale = *st.options.ui_scale;
  else if (st.settings.ui_scale > 0.0f) st.ui_scale = st.settings.ui_scale;
  else st.ui_scale = default_window_ui_scale(st, h);  // the same as Ctrl 0's
  // A scale remembered from a larger screen (a laptop's, then the hall's 1024 px projector) would cut
  // the panel's rows off: this session uses the largest that fits; the remembered one stays saved.
  if (const float fits = largest_fitting_ui_scale(st, w); !st.options.ui_scale && st.ui_scale > fits) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "UI scale %.0f%%: %.0f%% would not fit this window (Tab hides the panel)",
                  std::max(fits, kMinUiScale) * 100.0f, st.ui_scale * 100.0f);
    st.ui_scale = std::max(fits, kMinUiScale);
    show_toast(st, buf, 4.0);
  }
}

// The window's frame: GLFW's input into ImGui, then the one frame function (frame.hpp).
FramePlan window_frame(AppState& st, render::Renderer& renderer, Presentation& presentation, double now) {
  FrameInput in;
  in.now = now;
  st.window->framebuffer_size(in.fb_width, in.fb_height);
  st.window->window_size(in.win_width, in.win_height);
  ImGui_ImplGlfw_NewFrame();
  build_frame(st, in);
  return draw_frame(st, renderer, presentation, 0);
}

void note_input_seen(AppState& st) {
  const ImGuiIO& io = ImGui::GetIO();
  st.input_seen.cursor_x = io.MousePos.x;
  st.input_seen.cursor_y = io.MousePos.y;
  for (int i = 0; i < 3; ++i) st.input_seen.buttons[i] = io.MouseDown[i];
}

// Whether anything moves or may still change on screen. When nothing does, the loop sleeps until
// the next event instead of drawing the same frame again (a lecture laptop on battery).
bool busy(const AppState& st) {
  const ImGuiIO& io = ImGui::GetIO();
  const GimbalDemo& g = st.model.gimbal_demo();
  const bool demo = g.phase != GimbalDemo::Phase::Idle && !(g.phase == GimbalDemo::Phase::Locked && g.phase_time > 7.0);
  return st.model.arcball().dragging() || demo || st.model.spinning() || st.time < st.toast.until + 0.1 ||
         !st.pending_writes.empty() || st.model.lagging() ||
         io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f || io.MouseWheel != 0.0f || ImGui::IsAnyMouseDown() ||
         ImGui::IsAnyItemActive() || !st.key_presses.empty();
}

int loop(AppState& st) {
  render::Renderer renderer;
  st.renderer = &renderer;
  st.stats.milestone("renderer");
  std::unique_ptr<render::Mesh> user_mesh;  // the scene's OBJ, uploaded once GL is up
  if (st.mesh_data) user_mesh = std::make_unique<render::Mesh>(*st.mesh_data);
  st.mesh = user_mesh.get();
  const ImGuiSession imgui;
  const GlfwImGuiInput imgui_input(st);
  choose_ui_scale(st);
  const auto t0 = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const bool shot_on_quit = !st.options.screenshot_on_quit.empty();
  // Measuring or testing: every frame is drawn. Otherwise the loop rests when nothing moves.
  const bool continuous =
      st.options.quit_after_frames >= 0 || st.options.quit_after_drawn_frames >= 0 || st.options.frame_stats;
  int quiet_frames = 0;
  // Chosen once: drawn where it changed in a window that can show parts of its back buffer
  // (software GL), else whole frames.
  const std::unique_ptr<Presentation> presentation = st.window->can_present_parts() && !st.options.full_redraw
                                                         ? damage_tracked_presentation()
                                                         : whole_frame_presentation();
  for (;;) {
    if (!continuous && quiet_frames >= 3) glfwWaitEventsTimeout(0.5);
    else glfwPollEvents();
    const bool closing = st.window->should_close() || g_close_requested != 0;
    if (closing && !shot_on_quit) break;
    int fbw = 0, fbh = 0;
    st.window->framebuffer_size(fbw, fbh);
    // Minimized (0×0 on some systems; on X11 the size stays and the window is iconified): nothing
    // to draw, do not spin.
    if (fbw <= 0 || fbh <= 0 || st.window->iconified()) {
      if (closing) break;
      glfwWaitEventsTimeout(0.1);
      continue;
    }
    const bool last = closing || (st.options.quit_after_frames >= 0 && st.frame + 1 >= st.options.quit_after_frames);
    if (last && shot_on_quit) {  // --screenshot-on-quit: this last frame, read before the swap
      ++(st.options.screenshot_no_ui ? st.screenshots_view_only : st.screenshots_with_ui);
      st.screenshot_path = st.options.screenshot_on_quit;
      st.toast = {};
    }
    if (st.window->can_present_parts() && st.window->sync_back_buffer()) st.window_exposed = true;
    const FramePlan plan = window_frame(st, renderer, *presentation, seconds());
    long long drawn = 0;
    for (const render::PixelRect& r : plan.parts) drawn += r.area();
    st.window_drawn_share += static_cast<double>(drawn) / (static_cast<double>(fbw) * fbh);
    st.window_in_parts = st.window->can_present_parts() && !st.options.full_redraw;
    if (!plan.swap) {
      std::vector<std::array<int, 4>> rects;
      for (const render::PixelRect& r : plan.parts) rects.push_back({r.x0, r.y0, r.x1, r.y1});
      if (!st.window->present_parts(rects)) st.window_exposed = true;
    } else {
      st.window->swap_buffers();
    }
    quiet_frames = busy(st) ? 0 : quiet_frames + 1;
    st.stats.frame_presented(drawn > 0);
    ++st.frame;
    note_input_seen(st);
    if (!st.options.state_file.empty()) write_state_file(st);
    if (last) break;
    if (st.options.quit_after_drawn_frames >= 0 && st.stats.drawn_frames() >= st.options.quit_after_drawn_frames) break;
  }
  collect_screenshot_writes(st, true);  // nothing half-written is left behind
  st.mesh = nullptr;
  st.renderer = nullptr;
  return st.screenshot_failures > 0 ? 1 : 0;  // each failure was reported on stderr
}

}  // namespace
}  // namespace app

int run_window(int argc, char** argv) {
  app::AppState st;
  try {
    st.options = app::parse_options(argc, argv);
  } catch (const app::OptionsError& e) {
    std::fprintf(stderr, "orientlab: %s\n", e.what());
    return app::kExitUsage;
  }
  if (st.options.help_shown) return 0;
  if (!app::load_inputs(st)) return app::kExitUsage;
  st.stats.milestone("inputs");

  platform::WindowOptions wo;
  wo.title = "orientlab — orientation representation";
  // The scene's own size is for offscreen renders; the window opens at 1280×720 unless told.
  wo.width = st.options.width.value_or(1280);
  wo.height = st.options.height.value_or(720);
  wo.fit_to_screen = !st.options.width;  // (a --size is kept as given)
  wo.fullscreen = st.options.fullscreen;
  wo.vsync = st.options.vsync;
  std::unique_ptr<platform::GlfwWindow> window;
  try {
    window = std::make_unique<platform::GlfwWindow>(wo);
  } catch (const std::exception& e) {
    // One line: the cause, and where to go instead.
    std::fprintf(stderr,
                 "orientlab: cannot open the window: %s — render offscreen with `orientlab render --scene F.json "
                 "--out F.png`, or run the window under a virtual display: `xvfb-run -a orientlab`\n",
                 e.what());
    return app::kExitUsage;
  }
  st.window = window.get();
  app::close_on_signals();
  st.stats.milestone("window");
  int status = 0;
  try {
    status = app::loop(st);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orientlab: %s\n", e.what());
    return 1;
  }
  if (st.options.frame_stats) {
    int w = 0, h = 0;
    window->framebuffer_size(w, h);
    std::fputs(st.stats.summary(window->description(), w, h).c_str(), stdout);
    std::printf("frame-stats: window drawn %s, %.0f %% of it per frame on average\n",
                st.window_in_parts ? "where it changed" : "whole",
                st.frame > 0 ? 100.0 * st.window_drawn_share / static_cast<double>(st.frame) : 0.0);
  }
  if (st.options.print_state_on_quit) std::printf("%s\n", app::state_json(st).c_str());
  return status;
}

// The page's program: the demo's AppState in a GLFW window on the page's canvas, one frame per
// animation frame (emscripten_set_main_loop). page.js starts it with the URL's parameters as the
// window's options (slide=N → --slide N, view=NAME → --view NAME, fixed_dt=S → --fixed-dt S).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <emscripten/emscripten.h>

#include "render/gl.hpp"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

#include "app/app.hpp"
#include "app/lecture/host.hpp"
#include "app/settings.hpp"
#include "platform/glfw_window.hpp"
#include "render/renderer.hpp"
#include "web/page.hpp"

namespace web {
namespace {

constexpr int kExitUsage = 2;

void on_key(GLFWwindow* w, int key, int /*scancode*/, int action, int mods) {
  if (action != GLFW_PRESS) return;
  auto* st = static_cast<app::AppState*>(glfwGetWindowUserPointer(w));
  ++st->input_seen.key_presses;
  st->key_presses.push_back({key, (mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_SHIFT) != 0});
}

void init_imgui(web::Page& p) {
  p.imgui = std::make_unique<app::ImGuiSession>();  // the context and its WebGL2 backend, as on the desktop
  app::AppState& st = p.st;
  glfwSetWindowUserPointer(st.window->handle(), &st);
  glfwSetKeyCallback(st.window->handle(), on_key);  // ours first: ImGui's backend chains to it
  ImGui_ImplGlfw_InitForOpenGL(st.window->handle(), true);
}

// The built-in scene (the page opens no files of the user's yet), its orientation in the
// representation it is written in.
void load_scene(app::AppState& st) {
  scene::Scene s;
  s.overlays.ui_panel = false;
  st.model.load(s);
}

// The settings the page keeps in localStorage, read from where settings.js put them (the desktop's
// settings file, read as on the desktop: a malformed one is ignored with a warning in the console).
void load_settings(app::AppState& st) {
  st.settings_file = app::settings_path();
  std::vector<std::string> warnings;
  st.settings = app::load_settings(st.settings_file, &warnings);
  for (const std::string& w : warnings) std::fprintf(stderr, "orientlab: %s\n", w.c_str());
}

// As the desktop's: the URL's ui_scale, else the one kept, else one for the canvas's size.
void choose_ui_scale(app::AppState& st) {
  st.content_scale = st.window->content_scale();
  int w = 0, h = 0;
  st.window->framebuffer_size(w, h);
  if (st.options.ui_scale) st.ui_scale = *st.options.ui_scale;
  else if (st.settings.ui_scale > 0.0f) st.ui_scale = st.settings.ui_scale;
  else st.ui_scale = app::default_window_ui_scale(st, h);
  st.ui_scale = std::max(std::min(st.ui_scale, app::largest_fitting_ui_scale(st, w)), app::kMinUiScale);
}

}  // namespace

Page& page() {
  static Page p;
  return p;
}

void Page::mark(const char* step) { start_marks.emplace_back(step, emscripten_get_now()); }

}  // namespace web

int main(int argc, char** argv) {
  web::Page& p = web::page();
  try {
    p.st.options = app::parse_options(argc, argv);
    // fixed_dt is for tests, which compare the page's frames with the desktop's goldens: the
    // comparison's measured times are left out there, as in the goldens.
    if (p.st.options.fixed_dt) p.st.options.comparison_times = false;
  } catch (const app::OptionsError& e) {
    std::fprintf(stderr, "orientlab: %s\n", e.what());
    return web::kExitUsage;
  }
  p.mark("options");
  web::load_scene(p.st);
  p.mark("scene");
  if (!p.st.options.no_settings) web::load_settings(p.st);
  p.settings_kept = p.st.settings;
  p.mark("settings");
  try {
    platform::WindowOptions wo;
    wo.width = p.st.options.width.value_or(1280);
    wo.height = p.st.options.height.value_or(720);
    p.window = std::make_unique<platform::GlfwWindow>(wo);
    p.st.window = p.window.get();
    p.mark("context");  // the WebGL2 context
    p.renderer = std::make_unique<render::Renderer>();
    p.st.renderer = p.renderer.get();
    p.mark("renderer");  // its shader programs compiled and linked, its meshes uploaded
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orientlab: %s\n", e.what());
    return 1;
  }
  web::init_imgui(p);
  web::choose_ui_scale(p.st);
  p.mark("imgui");
  emscripten_set_main_loop([] { web::run_frame(web::page()); }, 0, 0);
  return 0;
}

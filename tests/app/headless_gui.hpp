#pragma once
// The lecture tests' headless ImGui (no backend, no display, no GL): enough to run the panel and
// overlay code, frame by frame, and the app state they start from (a 1280×720 window, the side
// panel beside the view).
#include <imgui.h>

#include "app/app.hpp"
#include "app/lecture/host.hpp"
#include "app/ui_style.hpp"

namespace app::lecture {

struct HeadlessImGui {
  explicit HeadlessImGui(float width = 1280, float height = 720) {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(width, height);
    unsigned char* px = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&px, &w, &h);
  }
  ~HeadlessImGui() { ImGui::DestroyContext(); }
  HeadlessImGui(const HeadlessImGui&) = delete;
  HeadlessImGui& operator=(const HeadlessImGui&) = delete;
  void frame(AppState& st) {
    ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
    ImGui::NewFrame();
    lecture::update(st);
    ImGui::Begin("panel");
    lecture::draw_view_section(st);
    ImGui::End();
    lecture::draw_overlay(st);
    ImGui::Render();
  }
};

// The window's frame, headless, at w × h: layout, the drawer or the side panel, the overlays.
inline void window_frame(AppState& st, int w, int h) {
  update_layout(st, w, h, w, h);
  ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
  ImGui::NewFrame();
  lecture::update(st);
  update_layout(st, w, h, w, h);
  app::draw_panel(st);
  lecture::draw_overlay(st);
  draw_view_overlay(st);
  ImGui::Render();
  st.time += st.dt;
  ++st.frame;
}

inline AppState make_state() {
  AppState st;
  st.options.no_settings = true;
  st.layout.fb_width = 1280;
  st.layout.fb_height = 720;
  st.layout.view_width = 810;
  st.layout.panel_width = 470;
  st.dt = 1.0 / 60.0;
  return st;
}


// A state for a window w × h at its start-up UI scale, with the real fonts (a HeadlessImGui's context current).
inline AppState projector_state(int h) {
  AppState st = make_state();
  st.ui_scale = default_ui_scale(h);
  st.fonts = build_fonts_and_style(st.ui_scale, false);
  return st;
}

}  // namespace app::lecture

// The demo's frame, for every front end (frame.hpp).
#include "app/frame.hpp"

#include <optional>

#include "render/gl.hpp"
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "app/app.hpp"
#include "app/canvas.hpp"
#include "app/lecture/host.hpp"
#include "app/window_damage.hpp"

namespace app {
namespace {

void advance_clock(AppState& st, double now) {
  if (st.options.fixed_dt) {  // reproducible: frame k is at k·S whatever the machine's speed
    st.dt = *st.options.fixed_dt;
    st.time = static_cast<double>(st.frame) * st.dt;
  } else {
    st.dt = st.frame == 0 ? 1.0 / 60.0 : now - st.time;
    st.time = now;
  }
}

void rebuild_fonts_if_needed(AppState& st) {
  if (!st.fonts_dirty) return;
  st.fonts = build_fonts_and_style(st.ui_scale * st.content_scale, st.frame > 0);
  st.fonts_dirty = false;
  st.window_exposed = true;  // a new atlas under the same texture name: the damage hashes cannot tell
  if (st.frame == 0) st.stats.milestone("fonts");
}

bool whole(const std::vector<render::PixelRect>& parts, const AppState& st) {
  return parts.size() == 1 && parts[0] == render::PixelRect{0, 0, st.layout.fb_width, st.layout.fb_height};
}

void read_screenshots(AppState& st, int& count, bool with_ui, unsigned framebuffer) {
  for (; count > 0; --count) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    glReadBuffer(framebuffer == 0 ? GL_BACK : GL_COLOR_ATTACHMENT0);
    take_screenshot(st, with_ui, st.screenshot_path);
  }
}

void draw_ui_parts(AppState& st, const std::vector<render::PixelRect>& parts, unsigned framebuffer) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, st.layout.fb_width, st.layout.fb_height);
  clear_panel_background(st, parts);
  std::optional<DrawDataClip> only_parts;  // (a whole frame is ImGui's own, untouched)
  if (!whole(parts, st)) only_parts.emplace(*ImGui::GetDrawData(), parts, st.layout.fb_height);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

std::vector<render::PixelRect> whole_rect(const AppState& st) {
  return {render::PixelRect{0, 0, st.layout.fb_width, st.layout.fb_height}};
}

}  // namespace

void build_frame(AppState& st, const FrameInput& in) {
  advance_clock(st, in.now);
  update_layout(st, in.fb_width, in.fb_height, in.win_width, in.win_height);
  rebuild_fonts_if_needed(st);
  ImGui_ImplOpenGL3_NewFrame();
  if (st.options.fixed_dt) ImGui::GetIO().DeltaTime = static_cast<float>(st.dt);
  ImGui::NewFrame();
  collect_screenshot_writes(st, false);
  handle_input(st);
  update_layout(st, in.fb_width, in.fb_height, in.win_width, in.win_height);  // Tab may have hidden the panel
  update_animation(st);
  lecture::update(st);
  draw_panel(st);
  lecture::draw_overlay(st);  // first: the tile labels and caption, the app's overlay goes on top
  draw_view_overlay(st);
  sync_scene(st);
  ImGui::Render();
}

FramePlan draw_frame(AppState& st, render::Renderer& renderer, Presentation& presentation, unsigned framebuffer) {
  draw_canvas(st, renderer);  // the app's frame, or the lecture view's small multiples
  // Hand the 3D view to the driver now: llvmpipe rasterizes only at a flush, so its threads draw the
  // view while this one submits the UI.
  glFlush();
  FramePlan plan = presentation.plan(st, renderer);
  present_canvas(st, renderer, framebuffer, plan.parts);
  read_screenshots(st, st.screenshots_view_only, false, framebuffer);  // (read before the UI is drawn)
  draw_ui_parts(st, plan.parts, framebuffer);
  read_screenshots(st, st.screenshots_with_ui, true, framebuffer);  // (the framebuffer holds all of the frame)
  return plan;
}

void draw_view(AppState& st, render::Renderer& renderer, unsigned framebuffer) {
  draw_canvas(st, renderer);
  present_canvas(st, renderer, framebuffer, whole_rect(st));
}

void draw_ui(AppState& st, unsigned framebuffer) { draw_ui_parts(st, whole_rect(st), framebuffer); }

}  // namespace app

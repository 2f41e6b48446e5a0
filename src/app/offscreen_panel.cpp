#include "app/offscreen_panel.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <stdexcept>

#include "render/gl.hpp"
#include "render/read_pixels.hpp"
#include <imgui.h>
#include <imgui_internal.h>  // (panel_overflow: the window's content size)

#include "app/app.hpp"
#include "app/frame.hpp"
#include "app/imgui_context.hpp"
#include "app/lecture/host.hpp"
#include "app/scene_bridge.hpp"
#include "render/gl_types.hpp"

namespace app {
namespace {

// The lecture step's state: the slide (checked against the lecture), its moment, and the frames
// that reach it at a fixed 1/60 s — at least 2, the ImGui layout's.
int prepare_lecture_step(AppState& st, const scene::Scene& s, const render::Mesh* mesh) {
  check_lecture_step(s);
  if (mesh != nullptr) throw std::invalid_argument("/mesh: a lecture step draws the built-in airplane");
  st.options.fixed_dt = 1.0 / 60.0;
  st.options.slide = s.lecture->slide;  // the host opens it on first use, as the window's --slide
  st.show_ui = s.overlays.ui_panel;
  st.drawer_open = s.lecture->drawer;  // (closed unless the screenshot had it open)
  const lecture::Slide& slide = lecture::slides()[static_cast<std::size_t>(s.lecture->slide - 1)];
  const double at = s.lecture->time.value_or(slide.figure_s);
  return std::max(2, static_cast<int>(std::ceil(at * 60.0 - 1e-9)));
}

}  // namespace

void check_lecture_step(const scene::Scene& s) {
  if (!s.lecture) return;
  const int n = static_cast<int>(lecture::slides().size());
  if (s.lecture->slide > n)
    throw std::invalid_argument("/lecture/slide: the lecture has " + std::to_string(n) + " slides, got " +
                                std::to_string(s.lecture->slide));
  if (s.mesh != scene::kBuiltinAirplane)
    throw std::invalid_argument("/mesh: a lecture step draws the built-in airplane");
}

struct OffscreenWindowFrame::Impl {
  AppState st;
  std::optional<ImGuiSession> imgui;
  std::unique_ptr<Presentation> presentation = whole_frame_presentation();
  FrameInput input;  // the scene's size, no events
};

OffscreenWindowFrame::OffscreenWindowFrame(const scene::Scene& s, const render::Mesh* mesh, float ui_scale)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  AppState& st = m.st;
  st.scene = s;
  st.scene.lecture.reset();
  st.start_scene = st.scene;
  st.mesh = mesh;
  load_body(st.rep, st.scene);
  st.shown = st.shown_target = st.rep.rotation();
  st.gimbal_rings = s.overlays.gimbal_rings.show;
  st.show_ui = s.overlays.ui_panel;
  st.options.no_settings = true;
  st.ui_scale = ui_scale > 0.0f ? ui_scale : default_ui_scale(s.height);
  st.options.ui_scale = st.ui_scale;  // given: the frame does not fit it to the window
  st.options.fixed_dt = 1.0 / 60.0;   // frame k at k/60 s
  const int frames = s.lecture ? prepare_lecture_step(st, s, mesh) : 2;
  // (the panel with its selector row, as the window draws it: a screenshot's --from-png is the same picture)
  m.input.fb_width = m.input.win_width = s.width;
  m.input.fb_height = m.input.win_height = s.height;
  m.imgui.emplace();
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(s.width), static_cast<float>(s.height));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  // The step opened before the first frame, and its enlarged tile (E in the window: the host opens
  // a slide with all tiles).
  if (s.lecture) {
    lecture::ViewHost& h = lecture::host(st);
    if (s.lecture->enlarged) h.enlarged = *s.lecture->enlarged;
  }
  for (int i = 0; i < frames; ++i) advance();  // the last two lay the panel out
}

OffscreenWindowFrame::~OffscreenWindowFrame() = default;

void OffscreenWindowFrame::advance() {  // the window's frame, without input
  Impl& m = *impl_;
  m.imgui->make_current();
  build_frame(m.st, m.input);
  ++m.st.frame;
}

float OffscreenWindowFrame::panel_overflow() const {
  impl_->imgui->make_current();
  const ImGuiWindow* w = ImGui::FindWindowByName("orientlab");
  if (!w) return -1.0f;  // (no panel window: the caller's test must not pass on nothing)
  // (the ideal content size: as wide as the rows want, from the frame before)
  return std::max(0.0f, w->ContentSizeIdeal.x - w->ContentRegionRect.GetWidth());
}

void OffscreenWindowFrame::draw(render::Renderer& renderer, unsigned framebuffer) {
  impl_->imgui->make_current();
  draw_frame(impl_->st, renderer, *impl_->presentation, framebuffer);
}

void OffscreenWindowFrame::draw_3d(render::Renderer& renderer, unsigned framebuffer) {
  impl_->imgui->make_current();
  draw_view(impl_->st, renderer, framebuffer);
}

void OffscreenWindowFrame::draw_ui(unsigned framebuffer) {
  impl_->imgui->make_current();
  app::draw_ui(impl_->st, framebuffer);
}

pixels::Rgba8Image render_with_panel(const scene::Scene& s, render::Renderer& renderer, const render::Mesh* mesh) {
  const int width = s.width, height = s.height;
  OffscreenWindowFrame frame(s, mesh);
  render::Renderbuffer colour;
  glBindRenderbuffer(GL_RENDERBUFFER, colour.id());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  render::Framebuffer fbo;
  glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour.id());
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("cannot create the framebuffer for the UI panel frame");
  glViewport(0, 0, width, height);
  glClearColor(static_cast<float>(s.background[0]), static_cast<float>(s.background[1]),
               static_cast<float>(s.background[2]), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  // The window's frame function, with this framebuffer in place of the window's.
  frame.draw(renderer, fbo.id());
  pixels::Rgba8Image img;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo.id());
  render::read_pixels(width, height, img);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  render::make_opaque(img);
  return img;
}

}  // namespace app

// Drawn over the 3D view with ImGui's background draw list (screen space, window coordinates):
// the arcball's rim and the drag arc while dragging (Shoemake draws both), the constraint circle,
// the key hints, the toast and the gimbal demo's captions.
#include <algorithm>
#include <string>
#include <utility>
#include <vector>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "app/app.hpp"
#include "app/lecture/host.hpp"
#include "app/lecture/rotation_between.hpp"
#include "render/scene_sizes.hpp"
#include "app/panel_widgets.hpp"
#include "orient/euler_sequence.hpp"

namespace app {
namespace {

ImU32 col(ImVec4 c, float alpha = 1.0f) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.x, c.y, c.z, c.w * alpha)); }

ImVec2 to_screen(const Arcball& b, const glm::dvec3& p) {
  return ImVec2(static_cast<float>(b.center().x + b.radius() * p.x), static_cast<float>(b.center().y - b.radius() * p.y));
}

// The great-circle arc from a to b on the unit ball, projected orthographically as Shoemake does.
void draw_arc(ImDrawList* dl, const Arcball& b, glm::dvec3 a, glm::dvec3 c, ImU32 colour, float thickness) {
  const double angle = std::acos(std::clamp(glm::dot(a, c), -1.0, 1.0));
  const int n = std::max(2, static_cast<int>(angle / 0.03));
  for (int i = 0; i < n; ++i) {
    const double t0 = static_cast<double>(i) / n, t1 = static_cast<double>(i + 1) / n;
    auto at = [&](double t) {
      if (angle < 1e-6) return a;
      return (std::sin((1 - t) * angle) * a + std::sin(t * angle) * c) / std::sin(angle);
    };
    dl->AddLine(to_screen(b, at(t0)), to_screen(b, at(t1)), colour, thickness);
  }
}

void draw_arcball(AppState& st, ImDrawList* dl, float s) {
  const Arcball& b = st.arcball;
  if (!b.dragging()) return;
  // Only inside the tile the drag started in: each tile is a ball of its own (lecture/tile_ball.cpp).
  const AppState::BallTile& t = st.ball_tile;
  dl->PushClipRect(ImVec2(t.x0, t.y0), ImVec2(t.x1, t.y1), true);
  const ImVec2 c(static_cast<float>(b.center().x), static_cast<float>(b.center().y));
  dl->AddCircle(c, static_cast<float>(b.radius()), col(ui::kAccent, 0.55f), 96, 2.0f * s);
  if (auto axis = b.constraint_axis()) {
    // The constraint's great circle (front half): the drag can only move along it.
    const glm::dvec3 a = *axis;
    glm::dvec3 u = glm::normalize(glm::cross(a, std::abs(a.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0)));
    const glm::dvec3 v = glm::cross(a, u);
    const ImU32 cc = col(ui::kAxis[b.constraint_index() % 3], 0.85f);
    for (int i = 0; i < 96; ++i) {
      const double t0 = 2 * 3.14159265358979 * i / 96, t1 = 2 * 3.14159265358979 * (i + 1) / 96;
      const glm::dvec3 p0 = std::cos(t0) * u + std::sin(t0) * v, p1 = std::cos(t1) * u + std::sin(t1) * v;
      if (p0.z >= 0 && p1.z >= 0) dl->AddLine(to_screen(b, p0), to_screen(b, p1), cc, 2.5f * s);
    }
  }
  // v (where the drag started) → w (where it is now): the arc whose rotation is applied.
  const ImU32 arc = IM_COL32(235, 120, 0, 255);
  draw_arc(dl, b, b.start_point(), b.current_point(), arc, 4.0f * s);
  dl->AddCircleFilled(to_screen(b, b.start_point()), 6.0f * s, arc);
  dl->AddCircle(to_screen(b, b.current_point()), 8.0f * s, arc, 24, 3.0f * s);
  dl->PopClipRect();
}

// fit > 0: the text shrinks to that width if it is wider (a small window, a large UI scale).
void boxed_text(ImDrawList* dl, ImFont* font, float size, ImVec2 pos, const char* text, ImU32 fg, ImU32 bg, bool centre,
                float fit = 0.0f) {
  ImVec2 ts = font->CalcTextSizeA(size, 1e9f, 0.0f, text);
  if (fit > 0.0f && ts.x > fit) {
    size *= fit / ts.x;
    ts = font->CalcTextSizeA(size, 1e9f, 0.0f, text);
  }
  const float pad = size * 0.35f;
  if (centre) pos.x -= ts.x / 2;
  dl->AddRectFilled(ImVec2(pos.x - pad, pos.y - pad), ImVec2(pos.x + ts.x + pad, pos.y + ts.y + pad), bg, pad);
  dl->AddText(font, size, pos, fg, text);
}

// Where Explore's frame has its axis letters and body axes, window coordinates: what a banner over
// the 3D view must not cover. (Only Explore has the gimbal demo; another view has no obstacles here.)
std::vector<lecture::PxRect> explore_obstacles(const AppState& st) {
  const lecture::ViewHost* h = lecture::host_if_any(st);
  if (h && h->active != 0) return {};
  const float ratio = st.layout.pixel_ratio > 0 ? st.layout.pixel_ratio : 1.0f;
  render::FrameDesc f = make_frame(st);
  f.width = std::max(st.layout.view_width, 1);
  f.height = lecture::tiles_height(st);
  std::vector<lecture::PxRect> out;
  for (const lecture::PxRect& r : lecture::axis_label_rects(f)) out.push_back({r.x0 / ratio, r.y0 / ratio, r.x1 / ratio, r.y1 / ratio});
  lecture::ViewProjection vp;
  vp.camera = f.camera;
  vp.width = f.width;
  vp.height = f.height;
  const float half = 6.0f * f.ui_scale;  // the arrow's width and head, generously
  for (int a = 0; a < 3; ++a)
    for (int i = 1; i <= 8; ++i) {
      const glm::dvec2 p = vp.project(f.body[a] * (render::sizes::kBodyAxisScale * i / 8.0)) / static_cast<double>(ratio);
      out.push_back({static_cast<float>(p.x) - half, static_cast<float>(p.y) - half, static_cast<float>(p.x) + half,
                     static_cast<float>(p.y) + half});
    }
  return out;
}

const char* demo_caption(const AppState& st, char* buf, std::size_t n) {
  const orient::EulerSequence& seq = st.rep.sequence();
  const char a0 = orient::axis_name(seq.axes[0], seq.intrinsic), a1 = orient::axis_name(seq.axes[1], seq.intrinsic),
             a2 = orient::axis_name(seq.axes[2], seq.intrinsic);
  switch (st.demo.phase) {
    case GimbalDemo::Phase::IntoLock: std::snprintf(buf, n, "a₂ (about %c) turns into the lock…", a1); break;
    case GimbalDemo::Phase::TurnFirst: std::snprintf(buf, n, "slider a₁ (about %c) turns the airplane…", a0); break;
    case GimbalDemo::Phase::TurnThird:
      std::snprintf(buf, n, "…and a₃ (about %c) turns it about the SAME axis", a2);
      break;
    case GimbalDemo::Phase::Locked:
      if (st.demo.phase_time < 6.0) std::snprintf(buf, n, "now drag: the angles race and jump");
      else return nullptr;
      break;
    default: return nullptr;
  }
  return buf;
}

// Explore's hint bar at the bottom left of its frame; returns its top, window coordinates (vh when
// it is not drawn).
float draw_hint_bar(AppState& st, ImDrawList* dl, const UiFonts& fonts, float vw, float vh) {
  // (in lecture mode and in a tiled view the keys are in the band below the tiles: caption.cpp)
  if (!st.show_ui || lecture::caption_band_pixels(st) > 0) return vh;
  // The current view's own keys and mouse (lecture::key_hints: from the tables that handle them),
  // wrapped at the items to the view's width, at the in-view text's least size (a slide's smallest
  // type, from the back of a hall: in_view_text_px), from the caption font's larger raster when the
  // text font's would be magnified; smaller only if one item cannot fit.
  float hs = std::max(fonts.text->FontSize * 0.8f, lecture::in_view_text_px(st));
  ImFont* text = hs > fonts.text->FontSize ? fonts.caption : fonts.text;
  const float fit = vw - hs * 1.4f;
  std::string hints, line;
  for (const std::string& item : lecture::key_hints(st)) {
    const std::string wider = line.empty() ? std::string(item) : line + "   " + item;
    if (!line.empty() && text->CalcTextSizeA(hs, 1e9f, 0.0f, wider.c_str()).x > fit) {
      hints += (hints.empty() ? "" : "\n") + line;
      line = item;
    } else {
      line = wider;
    }
  }
  hints += (hints.empty() ? "" : "\n") + line;
  ImVec2 ts = text->CalcTextSizeA(hs, 1e9f, 0.0f, hints.c_str());
  if (ts.x > fit) {  // a very narrow view: smaller, never cut off
    hs *= fit / ts.x;
    ts = text->CalcTextSizeA(hs, 1e9f, 0.0f, hints.c_str());
  }
  const ImVec2 at(hs * 0.6f, vh - ts.y - hs * 0.6f);
  boxed_text(dl, text, hs, at, hints.c_str(), IM_COL32(40, 40, 48, 255), IM_COL32(255, 255, 255, 190), false);
  const float pad = hs * 0.35f;  // (boxed_text's)
  lecture::host(st).view_texts.push_back({"hint bar", {at.x - pad, at.y - pad, at.x + ts.x + pad, at.y + ts.y + pad}, hs, false});
  return vh - ts.y - hs * 0.95f;
}

}  // namespace

void draw_view_overlay(AppState& st) {
  const ViewOverlayClip clip(st);
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const float s = st.ui_scale * st.content_scale;
  const float ratio = st.layout.pixel_ratio;
  const float vw = static_cast<float>(st.layout.view_width) / ratio, vh = static_cast<float>(st.layout.fb_height) / ratio;
  ImFont* text = st.fonts.text ? st.fonts.text : ImGui::GetFont();
  ImFont* caption = st.fonts.caption ? st.fonts.caption : text;
  const float fs = text->FontSize;

  draw_arcball(st, dl, s);

  // The gimbal demo's banners: at the top, centred, or left or right where centred they would cover
  // an axis letter or a body axis (at the lock the nose arrow and the world Z point up the middle).
  char buf[160];
  std::vector<std::pair<std::string, ImU32>> banners;
  if (const char* c = demo_caption(st, buf, sizeof buf)) banners.emplace_back(c, col(ui::kAccent, 0.92f));
  const GimbalStatus g = gimbal_status(st);
  if (g.euler && g.locked) {  // the panel's wording: "lock" only at the lock, "near gimbal lock (…)" within 1°
    const ui::GimbalWording w = ui::gimbal_wording(g.distance_deg, kGimbalLockDisplayDeg, kGimbalNearDeg, kGimbalLockMessage);
    banners.emplace_back(w.line, col(ui::kAlarm, 0.92f));
  }
  const float hint_top = draw_hint_bar(st, dl, {text, st.fonts.numbers, caption}, vw, vh);
  float y = fs * 0.8f;
  if (!banners.empty()) {
    const float cs = caption->FontSize, pad = cs * 0.35f;
    const std::vector<lecture::PxRect> busy = explore_obstacles(st);
    // At the top (centred, left, right), else at the bottom above the hint bar; each line as wide
    // as the view allows, else wrapped to half of it (a narrow view at the lock: world Z and the
    // nose arrow up the middle, the rings across it).
    struct Placed {
      std::vector<std::string> lines;
      float bw = 0, bh = 0, x = 0, y = 0;
    };
    const auto place = [&](float wrap) {
      Placed p;
      for (const auto& b : banners) {
        p.lines.push_back(ui::wrap_at_spaces(caption, cs, wrap, b.first));
        const ImVec2 ts = caption->CalcTextSizeA(cs, 1e9f, 0.0f, p.lines.back().c_str());
        p.bw = std::max(p.bw, std::min(ts.x, vw - fs));
        p.bh += ts.y + cs * 0.6f;
      }
      return p;
    };
    const auto clear = [&](const Placed& p, float x0, float y0) {
      const lecture::PxRect r{x0 - pad, y0 - pad, x0 + p.bw + pad, y0 + p.bh};
      return std::none_of(busy.begin(), busy.end(), [&](const lecture::PxRect& o) { return r.overlaps(o); });
    };
    const float tiles_bottom = std::min(hint_top, static_cast<float>(lecture::tiles_height(st)) / ratio);
    Placed chosen = place(vw - fs);
    chosen.x = (vw - chosen.bw) / 2;
    chosen.y = y;
    bool found = false;
    for (const float wrap : {vw - fs, vw * 0.45f}) {
      Placed p = place(wrap);
      const float bottom = tiles_bottom - p.bh - fs * 0.3f;
      for (const float yy : {y, bottom})
        for (const float x : {(vw - p.bw) / 2, fs * 0.6f, vw - p.bw - fs * 0.6f})
          if (!found && clear(p, x, yy)) {
            chosen = p;
            chosen.x = x;
            chosen.y = yy;
            found = true;
          }
    }
    y = chosen.y;
    for (std::size_t i = 0; i < banners.size(); ++i) {
      const std::string& line = chosen.lines[i];
      boxed_text(dl, caption, cs, ImVec2(chosen.x + chosen.bw / 2, y), line.c_str(), IM_COL32(255, 255, 255, 255),
                 banners[i].second, true, vw - fs);
      const float th = caption->CalcTextSizeA(cs, 1e9f, 0.0f, line.c_str()).y;
      if (lecture::lecture_on(st))  // (tests check it against the step's other texts)
        lecture::host(st).view_texts.push_back(
            {"banner", {chosen.x - pad, y - pad, chosen.x + chosen.bw + pad, y + th + pad}, cs, true});
      y += th + cs * 0.6f;
    }
  }
  // Not in a screenshot: the toast is feedback to the one at the keyboard ("saved …" of the shot
  // before), not part of the picture.
  if (st.time < st.toast.until && !st.toast.text.empty() && st.screenshots_with_ui == 0) {
    const float fade = static_cast<float>(std::min(1.0, (st.toast.until - st.time) / 0.5));
    boxed_text(dl, text, fs, ImVec2(vw / 2, y), st.toast.text.c_str(), col(ImVec4(1, 1, 1, 1), fade),
               col(ImVec4(0.1f, 0.1f, 0.12f, 0.85f), fade), true, vw - fs);
  }

}

}  // namespace app

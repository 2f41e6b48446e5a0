// The views' host: selector, keys, per-frame update, tiles into the window, captions, state.
#include "app/lecture/host.hpp"

#include <algorithm>
#include <cstdio>
#include <string_view>

#include "render/gl.hpp"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "app/frame_cache.hpp"
#include "app/panel_widgets.hpp"
#include "render/renderer.hpp"

namespace app::lecture {
namespace {

ImU32 u32(glm::vec4 c, float alpha = 1.0f) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a * alpha)); }

bool same_tiles(const std::vector<Tile>& a, const std::vector<AppState::DrawnTile>& b) {
  if (a.size() != b.size() || a.empty()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y || !same_frame(a[i].frame, b[i].frame)) return false;
  return true;
}

// Another view chosen by hand (V, the view list) leaves lecture mode: the caption band would
// otherwise go on describing the slide left (PageDown comes back to it).
void choose_view(AppState& st, std::string_view id) {
  stop_lecture(st);
  select_view(st, id);
}

void cycle_view(AppState& st, int step) {
  ViewHost& h = host(st);
  const int n = static_cast<int>(h.views.size());
  choose_view(st, h.views[static_cast<std::size_t>(((h.active + step) % n + n) % n)]->id());
}

}  // namespace

int ViewHost::find(std::string_view id) const {
  for (std::size_t i = 0; i < views.size(); ++i)
    if (id == views[i]->id()) return static_cast<int>(i);
  return -1;
}

ViewHost& host(AppState& st) {
  if (!st.lecture_host) {
    st.lecture_host = std::make_shared<ViewHost>();
    if (st.options.slide > 0) go_to_slide(st, st.options.slide - 1);
    else if (!st.options.view.empty()) select_view(st, st.options.view);
  }
  return *st.lecture_host;
}

const ViewHost* host_if_any(const AppState& st) { return st.lecture_host.get(); }

bool select_view(AppState& st, std::string_view id) {
  ViewHost& h = host(st);
  const int i = h.find(id.empty() ? std::string_view("explore") : id);
  if (i < 0) return false;
  h.active = i;
  h.enlarged = -1;
  h.views[static_cast<std::size_t>(i)]->enter(st);
  return true;
}

std::vector<std::string> view_ids() {
  std::vector<std::string> ids;
  for (const auto& v : make_views()) ids.emplace_back(v->id());
  return ids;
}

namespace {

// E: the tile under the cursor (or the first) to the whole 3D view, or back to all of them.
void toggle_enlarged(AppState& st) {
  ViewHost& h = host(st);
  if (h.enlarged >= 0) {
    h.enlarged = -1;
    return;
  }
  const ImVec2 m = ImGui::GetCurrentContext() ? ImGui::GetIO().MousePos : ImVec2(-1, -1);
  const float ratio = st.layout.pixel_ratio > 0 ? st.layout.pixel_ratio : 1.0f;
  const std::vector<Tile> tiles = view_tiles(st);
  h.enlarged = 0;
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const Tile& t = tiles[i];
    const float x = m.x * ratio, y = m.y * ratio;
    if (x >= t.x && x < t.x + t.frame.width && y >= t.y && y < t.y + t.frame.height) h.enlarged = static_cast<int>(i);
  }
}

// The host's keys, in every view (before the view's own): one table for the key and its hint.
std::vector<KeyBinding> host_bindings(const AppState& /*st*/, const ViewHost& h) {
  const int n = static_cast<int>(slides().size());
  std::vector<KeyBinding> b{{{GLFW_KEY_PAGE_DOWN}, h.lecture.on ? "PgDn / PgUp: next / previous slide" : "PgDn: lecture",
           [n](AppState& st, bool) {
             const ViewHost& hh = host(st);
             go_to_slide(st, hh.lecture.on ? std::min(hh.lecture.slide + 1, n - 1) : hh.lecture.slide);
           }},
          {{GLFW_KEY_PAGE_UP}, "",
           [](AppState& st, bool) {
             const ViewHost& hh = host(st);
             go_to_slide(st, hh.lecture.on ? std::max(hh.lecture.slide - 1, 0) : hh.lecture.slide);
           }},
          {{GLFW_KEY_ESCAPE}, h.lecture.on ? "Esc: leave the lecture" : h.active != 0 ? "Esc: back to Explore" : "",
           [](AppState& st, bool) {  // "stop": out of lecture mode, and whatever moves on its own stops
             stop_lecture(st);
             select_view(st, "explore");
             stop_gimbal_demo(st);
             st.spin = glm::dvec3(0.0);
           }},
          {{GLFW_KEY_V}, "V: next view", [](AppState& st, bool shift) { cycle_view(st, shift ? -1 : 1); }}};
  // (only where there are tiles to enlarge: a view of one frame has nothing to do with E)
  if (h.enlarged >= 0 || h.current()->tiled())
    b.push_back({{GLFW_KEY_E}, h.enlarged >= 0 ? "E: all tiles" : "E: enlarge a tile",
                 [](AppState& st, bool) { toggle_enlarged(st); }});
  return b;
}

}  // namespace

bool handle_key(AppState& st, int key, bool shift) {
  ViewHost& h = host(st);
  for (const KeyBinding& b : host_bindings(st, h))
    for (const int k : b.keys)
      if (k == key) {
        b.run(st, shift);
        return true;
      }
  if (View* v = h.current()) return v->key(st, key, shift);
  return false;
}

std::vector<std::string> key_hints(const AppState& st, HintSet set) {
  const ViewHost* h = host_if_any(st);
  if (!h) return {};
  std::vector<std::string> out;
  if (set == HintSet::All) out = h->current()->mouse_hints();
  if (set == HintSet::Band)  // the lecture's own keys first
    for (const KeyBinding& b : host_bindings(st, *h)) out.push_back(b.hint);
  for (const KeyBinding& b : h->current()->bindings()) out.push_back(b.hint);
  if (set == HintSet::All) {
    for (const KeyBinding& b : host_bindings(st, *h)) out.push_back(b.hint);
    for (std::string& s : app_key_hints()) out.push_back(std::move(s));
  } else {
    out.emplace_back("Tab: hide the panel");
  }
  out.erase(std::remove(out.begin(), out.end(), std::string()), out.end());  // (keys that share a hint)
  return out;
}

void update(AppState& st) {
  if (View* v = host(st).current()) v->update(st);
}

void draw_panel(AppState& st) {
  ViewHost& h = host(st);
  const float half = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) / 2.0f;
  // The view selector: explore (the app's own panel) and every registered view.
  ImGui::SetNextItemWidth(half);
  View* cur = h.current();
  if (ImGui::BeginCombo("##view", cur->title())) {
    for (const auto& v : h.views)
      if (ImGui::Selectable(v->title(), v.get() == cur) && v.get() != cur) choose_view(st, v->id());  // (the same: stays)
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("V / Shift+V: next / previous view");
  ImGui::SameLine();
  // Lecture mode: the slide list (any slide in two clicks) and PageDown / PageUp.
  const auto& ss = slides();
  char label[160];
  if (h.lecture.on)
    ui::format(label, sizeof label, "%d/%d %s", h.lecture.slide + 1, static_cast<int>(ss.size()),
                  ss[static_cast<std::size_t>(h.lecture.slide)].title);
  else
    ui::format(label, sizeof label, "Lecture… (PgDn)");
  ImGui::SetNextItemWidth(half);
  if (ImGui::BeginCombo("##slide", label, ImGuiComboFlags_HeightLargest)) {
    for (int i = 0; i < static_cast<int>(ss.size()); ++i) {
      char item[160];
      ui::format(item, sizeof item, "%2d  %s", i + 1, ss[static_cast<std::size_t>(i)].title);
      if (ImGui::Selectable(item, h.lecture.on && i == h.lecture.slide)) go_to_slide(st, i);
    }
    if (h.lecture.on && ImGui::Selectable("leave lecture mode  (Esc)")) stop_lecture(st);
    ImGui::EndCombo();
  }
  ImGui::Separator();
  const bool scroll = h.lecture.on && h.lecture.scroll_pending;
  const char* focus = h.lecture.on ? slides()[static_cast<std::size_t>(h.lecture.slide)].focus : nullptr;
  if (scroll && focus == nullptr) ImGui::SetScrollY(0.0f);  // a new step opens at the panel's top
  h.panel_view.focus_y = -1;
  h.current()->panel(st);
  if (scroll && h.lecture.scroll_pending) ImGui::SetScrollY(0.0f);  // its focus was not drawn: the top
  h.lecture.scroll_pending = false;
  h.panel_view.scroll = ImGui::GetScrollY();
  h.panel_view.height = ImGui::GetWindowHeight();
}

void panel_anchor(AppState& st, const char* id) {
  ViewHost& h = host(st);
  if (!h.lecture.on) return;
  const char* focus = slides()[static_cast<std::size_t>(h.lecture.slide)].focus;
  if (focus == nullptr || std::string_view(focus) != id) return;
  // Relative to the panel's visible top, in this frame's scroll.
  const float y = ImGui::GetCursorScreenPos().y - ImGui::GetWindowPos().y;
  h.panel_view.focus_y = y;
  if (!h.lecture.scroll_pending) return;
  // The section's top a line below the panel's top (ImGui applies the scroll at the next frame).
  ImGui::SetScrollFromPosY(y - ImGui::GetFrameHeightWithSpacing(), 0.0f);
  h.lecture.scroll_pending = false;
}

bool lecture_on(const AppState& st) {
  const ViewHost* h = host_if_any(st);
  return h && h->lecture.on;
}

int tiles_height(const AppState& st) { return std::max(st.layout.fb_height - caption_band_pixels(st), 1); }

std::vector<Tile> view_tiles(const AppState& st) {
  const ViewHost* h = host_if_any(st);
  if (!h) return {};
  const int width = st.layout.view_width, height = tiles_height(st);
  std::vector<Tile> tiles = h->current()->tiles(st, width, height);
  const auto e = static_cast<std::size_t>(h->enlarged);
  if (h->enlarged < 0 || e >= tiles.size() || tiles.size() < 2) return tiles;
  // Enlarged: that tile alone, the whole view (its camera as it was: the airplane grows with the tile).
  Tile t = std::move(tiles[e]);
  t.x = t.y = 0;
  t.frame.width = std::max(width, 1);
  t.frame.height = height;
  return {std::move(t)};
}

namespace {

// A tile's label (boxed, in its colour) and note (boxed, wrapped) as one block; offsets from the
// block's text origin, window coordinates.
struct CaptionBlock {
  float label_size = 0, note_size = 0;
  std::string note_text;  // wrapped at spaces (a number never split)
  PxRect label, note;  // the boxes, relative to the origin
  float width = 0, height = 0;
  bool has_note = false;
};

CaptionBlock caption_block(const Tile& t, ImFont* caption, ImFont* text, float inner, float note_wrap) {
  CaptionBlock b;
  const float fs = text->FontSize;
  // The label shrinks to fit the tile's width (down to a readable size), the note wraps.
  b.label_size = caption->FontSize * 0.8f;
  const float lw = caption->CalcTextSizeA(b.label_size, 1e9f, 0.0f, t.label.c_str()).x;
  if (lw > inner) b.label_size = std::max(b.label_size * inner / lw, fs * 0.8f);
  const ImVec2 ls = caption->CalcTextSizeA(b.label_size, 1e9f, 0.0f, t.label.c_str());
  const float lp = b.label_size * 0.3f;
  b.label = {-lp, -lp, ls.x + lp, ls.y + lp};
  b.width = ls.x + lp;
  b.height = ls.y + lp;
  b.has_note = !t.note.empty();
  if (b.has_note) {
    b.note_size = fs * 0.85f;
    b.note_text = ui::wrap_at_spaces(text, b.note_size, note_wrap, t.note);
    const ImVec2 ns = text->CalcTextSizeA(b.note_size, 1e9f, 0.0f, b.note_text.c_str());
    const float np = b.note_size * 0.3f, y = ls.y + 2 * lp + fs * 0.2f;  // the note's text, under the label's box
    b.note = {-np, y - np, ns.x + np, y + ns.y + np};
    b.width = std::max(b.width, ns.x + np);
    b.height = y + ns.y + np;
  }
  return b;
}

PxRect moved(const PxRect& r, ImVec2 o) { return {r.x0 + o.x, r.y0 + o.y, r.x1 + o.x, r.y1 + o.y}; }

}  // namespace

void draw_overlay(AppState& st) {
  ViewHost& h = host(st);
  const ViewOverlayClip clip(st);
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const float ratio = st.layout.pixel_ratio > 0 ? st.layout.pixel_ratio : 1.0f;
  ImFont* text = st.fonts.text ? st.fonts.text : ImGui::GetFont();
  ImFont* caption = st.fonts.caption ? st.fonts.caption : text;
  const float fs = text->FontSize;
  const auto tiles = view_tiles(st);
  if (h.captions_view != h.active || h.tile_captions.size() != tiles.size()) h.tile_captions.assign(tiles.size(), {});
  h.captions_view = h.active;
  for (std::size_t k = 0; k < tiles.size(); ++k) {
    const Tile& t = tiles[k];
    ViewHost::TileCaption& tc = h.tile_captions[k];
    tc.boxes.clear();
    tc.labels.clear();
    if (t.label.empty()) continue;  // explore: the app's own frame, no caption
    const ImVec2 p(static_cast<float>(t.x) / ratio, static_cast<float>(t.y) / ratio);
    const float w = static_cast<float>(t.frame.width) / ratio, hgt = static_cast<float>(t.frame.height) / ratio;
    if (tiles.size() > 1) dl->AddRect(p, ImVec2(p.x + w, p.y + hgt), IM_COL32(190, 190, 200, 255), 0.0f, 0, 1.0f);
    const float inner = std::max(w - fs * 1.2f, fs * 2.0f);
    for (const PxRect& r : axis_label_rects(t.frame))
      tc.labels.push_back({p.x + r.x0 / ratio, p.y + r.y0 / ratio, p.x + r.x1 / ratio, p.y + r.y1 / ratio});
    {  // the airplane itself: a caption on its wing or fin hides the step's point (counted as a letter)
      const PxRect r = body_rect(t.frame);
      tc.body = {p.x + r.x0 / ratio, p.y + r.y0 / ratio, p.x + r.x1 / ratio, p.y + r.y1 / ratio};
    }
    // The block in each corner, its note wrapped to the tile's width or, where that covers a letter
    // everywhere (a small window, a large UI scale), narrower and taller.
    const float wraps[3] = {inner, std::max(inner * 0.6f, fs * 8.0f), std::max(inner * 0.42f, fs * 6.0f)};
    const auto origin = [&](const CaptionBlock& b, int c) {  // the block's text origin, inside the margins
      const float left = p.x + fs * 0.6f, right = std::max(left, p.x + w - fs * 0.6f - b.width);
      const float top = p.y + fs * 0.5f, bottom = std::max(top, p.y + hgt - fs * 0.5f - b.height);
      return ImVec2(c % 2 == 0 ? left : right, c < 2 ? top : bottom);
    };
    const auto hidden = [&](const CaptionBlock& b, int c) {  // axis letters the block would cover
      int n = 0;
      const ImVec2 o = origin(b, c);
      for (const PxRect& l : tc.labels) n += (moved(b.label, o).overlaps(l) || (b.has_note && moved(b.note, o).overlaps(l))) ? 1 : 0;
      n += (moved(b.label, o).overlaps(tc.body) || (b.has_note && moved(b.note, o).overlaps(tc.body))) ? 1 : 0;
      n += (moved(b.label, o).overlaps(h.hint_bar) || (b.has_note && moved(b.note, o).overlaps(h.hint_bar))) ? 1 : 0;
      return n;
    };
    // The corner of the last frame while it stays clear (its note as wide as clear); else the first
    // clear corner, widest note first; if none is clear, the one covering the fewest letters.
    CaptionBlock b = caption_block(t, caption, text, inner, wraps[0]);
    if (tc.wrap != 0 && hidden(b, tc.corner) == 0) tc.wrap = 0;  // the same corner, the note wide again
    else b = caption_block(t, caption, text, inner, wraps[std::clamp(tc.wrap, 0, 2)]);
    if (hidden(b, tc.corner) > 0) {
      int fewest = hidden(b, tc.corner), best_c = tc.corner, best_w = tc.wrap;
      for (int wi = 0; wi < 3 && fewest > 0; ++wi) {
        const CaptionBlock cand = caption_block(t, caption, text, inner, wraps[wi]);
        for (int c = 0; c < 4 && fewest > 0; ++c)
          if (const int n = hidden(cand, c); n < fewest) fewest = n, best_c = c, best_w = wi;
      }
      tc.corner = best_c;
      tc.wrap = best_w;
      b = caption_block(t, caption, text, inner, wraps[std::clamp(tc.wrap, 0, 2)]);
    }
    const ImVec2 o = origin(b, tc.corner);
    tc.boxes.push_back(moved(b.label, o));
    if (b.has_note) tc.boxes.push_back(moved(b.note, o));
    // Whatever still does not fit is clipped at the tile's edge, never drawn over the neighbour.
    dl->PushClipRect(p, ImVec2(p.x + w, p.y + hgt), true);
    const PxRect lr = tc.boxes[0];
    dl->AddRectFilled(ImVec2(lr.x0, lr.y0), ImVec2(lr.x1, lr.y1), u32(t.color, 0.92f), b.label_size * 0.3f);
    dl->AddText(caption, b.label_size, o, IM_COL32(255, 255, 255, 255), t.label.c_str());
    if (b.has_note) {
      const PxRect nr = tc.boxes[1];
      const float np = b.note_size * 0.3f;
      dl->AddRectFilled(ImVec2(nr.x0, nr.y0), ImVec2(nr.x1, nr.y1), IM_COL32(255, 255, 255, 200), np);
      dl->AddText(text, b.note_size, ImVec2(nr.x0 + np, nr.y0 + np), IM_COL32(30, 30, 36, 255), b.note_text.c_str());
    }
    dl->PopClipRect();
  }
  draw_caption(st);
}

render::PixelRect canvas_rect(const AppState& st) {
  const int fbh = st.layout.fb_height;
  return {0, fbh - tiles_height(st), st.layout.view_width, fbh};
}

render::PixelRect band_rect(const AppState& st) { return {0, 0, st.layout.view_width, caption_band_pixels(st)}; }

void draw_3d(AppState& st, render::Renderer& renderer, unsigned framebuffer) {
  draw_canvas(st, renderer);
  present_3d(st, renderer, framebuffer, {render::PixelRect{0, 0, st.layout.fb_width, st.layout.fb_height}});
}

void draw_canvas(AppState& st, render::Renderer& renderer) {
  const int width = st.layout.view_width, height = tiles_height(st);
  // The 3D view fills [0, view_width) down to lecture mode's caption band (cleared below), and the
  // opaque panel covers the rest, so the window needs no full clear (on llvmpipe a
  // full-window clear costs ~1 ms). The tiles are drawn into one canvas of the view's size, and
  // drawn again only when one of them changed (frame_cache.hpp: a still airplane costs no CPU).
  std::vector<Tile> tiles = view_tiles(st);
  if (tiles.empty() || same_tiles(tiles, st.last_tiles)) return;
  // (an uncovered corner, with an odd tile count, shows the background)
  const render::FrameDesc& first = tiles.front().frame;
  std::vector<render::CanvasTile> canvas;
  for (const Tile& t : tiles) canvas.push_back({&t.frame, t.x, height - t.y - t.frame.height});
  renderer.draw_canvas(width, height, first.msaa_samples, first.background, canvas);
  st.last_tiles.clear();
  for (Tile& t : tiles) st.last_tiles.push_back({std::move(t.frame), t.x, t.y});
}

void present_3d(const AppState& st, render::Renderer& renderer, unsigned framebuffer,
                const std::vector<render::PixelRect>& only) {
  const render::PixelRect canvas = canvas_rect(st);
  std::vector<render::PixelRect> in_canvas;  // canvas pixels
  for (const render::PixelRect& r : only)
    if (const render::PixelRect c = render::intersect(r, canvas); !c.empty()) in_canvas.push_back(c.moved(0, -canvas.y0));
  // (again, if nothing changed: the samples stay)
  renderer.resolve_into(framebuffer, canvas.x0, canvas.y0, in_canvas);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, st.layout.fb_width, st.layout.fb_height);
  // Lecture mode's caption band: this clear IS its background (caption.cpp draws only the text and
  // boxes over it), done now so that a "3D view only" screenshot, read before the UI is drawn, has
  // a clean strip too. Without it the strip would show stale pixels.
  const render::PixelRect band = band_rect(st);
  if (band.empty()) return;
  glEnable(GL_SCISSOR_TEST);
  set_clear_color_8bit(232, 235, 241);
  for (const render::PixelRect& r : only)
    if (const render::PixelRect c = render::intersect(r, band); !c.empty()) {
      glScissor(c.x0, c.y0, c.x1 - c.x0, c.y1 - c.y0);
      glClear(GL_COLOR_BUFFER_BIT);
    }
  glDisable(GL_SCISSOR_TEST);
}

void state(const AppState& st, nlohmann::json& out) {
  const ViewHost* h = host_if_any(st);
  const View* v = h ? h->current() : nullptr;
  out["view"] = v ? v->id() : "explore";
  nlohmann::json vs = nlohmann::json::object();
  if (v) v->state(vs);
  out["view_state"] = vs;
  const bool on = h && h->lecture.on;
  out["lecture"] = {{"on", on}, {"slide", on ? h->lecture.slide + 1 : 0},
                    {"title", on ? slides()[static_cast<std::size_t>(h->lecture.slide)].title : ""},
                    {"slides", slides().size()}};
  if (h) {
    const char* focus = on ? slides()[static_cast<std::size_t>(h->lecture.slide)].focus : nullptr;
    out["panel"] = {{"scroll", h->panel_view.scroll}, {"height", h->panel_view.height},
                    {"focus", focus ? focus : ""}, {"focus_y", h->panel_view.focus_y},
                    {"scroll_when_shown", h->panel_view.scroll_when_shown}};
    // Each tile's caption boxes and axis letters as last drawn (window coordinates): tests check
    // that no box covers a letter with the real fonts.
    nlohmann::json caps = nlohmann::json::array();
    const auto rect = [](const PxRect& r) { return nlohmann::json{r.x0, r.y0, r.x1, r.y1}; };
    for (const ViewHost::TileCaption& c : h->tile_captions) {
      nlohmann::json boxes = nlohmann::json::array(), letters = nlohmann::json::array();
      for (const PxRect& r : c.boxes) boxes.push_back(rect(r));
      for (const PxRect& r : c.labels) letters.push_back(rect(r));
      caps.push_back({{"corner", c.corner}, {"boxes", boxes}, {"letters", letters}, {"body", rect(c.body)}});
    }
    out["tile_captions"] = caps;
  }
  nlohmann::json tiles = nlohmann::json::array();  // where each tile was last drawn, window coordinates
  const float ratio = st.layout.pixel_ratio > 0 ? st.layout.pixel_ratio : 1.0f;
  for (const AppState::DrawnTile& t : st.last_tiles)
    tiles.push_back({t.x / ratio, t.y / ratio, (t.x + t.frame.width) / ratio, (t.y + t.frame.height) / ratio});
  out["tiles"] = tiles;
  ball_state(st, out);
}

}  // namespace app::lecture

// The views' host: selector, keys, per-frame update, tiles into the window, captions, state.
#include "app/lecture/host.hpp"

#include <algorithm>
#include <cstdio>
#include <string_view>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include "app/app.hpp"
#include "app/lecture/comparison.hpp"
#include "app/lecture/explore.hpp"
#include "app/panel_widgets.hpp"

namespace app::lecture {
namespace {

ImU32 u32(glm::vec4 c, float alpha = 1.0f) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a * alpha)); }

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
  const std::vector<KeyBinding> lecture_keys = host_bindings(st, *h);
  if (set == HintSet::All) out = h->current()->mouse_hints();
  // The band: the next slide's key first, then the view's, then the lecture's other keys and Tab
  // (the least useful last: a band without room drops them first, caption.cpp).
  if (set == HintSet::Band) out.push_back(lecture_keys.front().hint);
  for (const KeyBinding& b : h->current()->bindings()) out.push_back(b.hint);
  for (std::size_t i = set == HintSet::Band ? 1 : 0; i < lecture_keys.size(); ++i) out.push_back(lecture_keys[i].hint);
  if (set == HintSet::All) {
    for (std::string& s : app_key_hints()) out.push_back(std::move(s));
  } else {
    out.emplace_back("Tab: the panel");
  }
  out.erase(std::remove(out.begin(), out.end(), std::string()), out.end());  // (keys that share a hint)
  return out;
}

void update(AppState& st) {
  if (View* v = host(st).current()) v->update(st);
}

void draw_view_section(AppState& st) {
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
  // In lecture mode the slide's name takes a row of its own, the panel's whole width: beside the
  // view's selector, half of it cut "13/24 Quaternion Composition" to "13/24 Quaternion Con".
  if (!h.lecture.on) ImGui::SameLine();
  // Lecture mode: the slide list (any slide in two clicks) and PageDown / PageUp.
  const auto& ss = slides();
  char label[160];
  if (h.lecture.on)
    ui::format(label, sizeof label, "%d/%d %s", h.lecture.slide + 1, static_cast<int>(ss.size()),
                  ss[static_cast<std::size_t>(h.lecture.slide)].title);
  else
    ui::format(label, sizeof label, "Lecture… (PgDn)");
  ImGui::SetNextItemWidth(h.lecture.on ? ImGui::GetContentRegionAvail().x : half);
  // (what its preview has room for — the combo less its arrow and padding — against the name: tests)
  h.panel_view.slide_name_room = ImGui::CalcItemWidth() - ImGui::GetFrameHeight() - 2.0f * ImGui::GetStyle().FramePadding.x;
  h.panel_view.slide_name_width = ImGui::CalcTextSize(label).x;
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

float in_view_text_px(const AppState& st) {
  const float ratio = st.layout.pixel_ratio > 0 ? st.layout.pixel_ratio : 1.0f;
  return kInViewTextFraction * static_cast<float>(st.layout.fb_height) / ratio;
}

int tiles_height(const AppState& st) { return std::max(st.layout.fb_height - caption_band_pixels(st), 1); }

namespace {

// A tile's label (boxed, in its colour) and note (boxed, wrapped) as one block; offsets from the
// block's text origin, window coordinates.
struct CaptionBlock {
  float label_size = 0, note_size = 0;
  ImFont* note_font = nullptr;
  std::string label_text, note_text;  // wrapped at spaces (a number never split)
  PxRect label, note;  // the boxes, relative to the origin
  float width = 0, height = 0;
  bool has_note = false;
};

CaptionBlock caption_block(const Tile& t, ImFont* caption, ImFont* text, float inner, float note_wrap, float least,
                           float scale) {
  CaptionBlock b;
  const float fs = text->FontSize;
  // The label shrinks to fit the tile's width (down to the least size a step's text may have), the
  // note wraps; both at least `least` (in_view_text_px), drawn from the caption font's larger
  // raster when the text font's would be magnified; all of it times `scale` (tile_caption).
  least *= scale;
  b.label_size = std::max(caption->FontSize * 0.8f * scale, least);
  const float lw = caption->CalcTextSizeA(b.label_size, 1e9f, 0.0f, t.label.c_str()).x;
  if (lw > inner) b.label_size = std::max(b.label_size * inner / lw, least);
  // (at the least size and still wider than the tile: wrapped at its spaces, never cut at the edge)
  b.label_text = ui::wrap_at_spaces(caption, b.label_size, inner, t.label);
  ImVec2 ls = caption->CalcTextSizeA(b.label_size, 1e9f, 0.0f, b.label_text.c_str());
  if (ls.x > inner) {  // (one word wider than the tile: smaller, never cut)
    b.label_size *= inner / ls.x;
    ls = caption->CalcTextSizeA(b.label_size, 1e9f, 0.0f, b.label_text.c_str());
  }
  const float lp = b.label_size * 0.3f;
  b.label = {-lp, -lp, ls.x + lp, ls.y + lp};
  b.width = ls.x + lp;
  b.height = ls.y + lp;
  b.has_note = !t.note.empty();
  if (b.has_note) {
    b.note_size = std::max(fs * 0.85f * scale, least);
    b.note_font = b.note_size > fs ? caption : text;
    b.note_text = ui::wrap_at_spaces(b.note_font, b.note_size, note_wrap, t.note);
    ImVec2 ns = b.note_font->CalcTextSizeA(b.note_size, 1e9f, 0.0f, b.note_text.c_str());
    if (ns.x > note_wrap) {  // (a number group wider than the tile, e.g. a narrow tile beside the panel)
      b.note_size *= note_wrap / ns.x;
      ns = b.note_font->CalcTextSizeA(b.note_size, 1e9f, 0.0f, b.note_text.c_str());
    }
    const float np = b.note_size * 0.3f, y = ls.y + 2 * lp + fs * 0.2f;  // the note's text, under the label's box
    b.note = {-np, y - np, ns.x + np, y + ns.y + np};
    b.width = std::max(b.width, ns.x + np);
    b.height = y + ns.y + np;
  }
  return b;
}

PxRect moved(const PxRect& r, ImVec2 o) { return {r.x0 + o.x, r.y0 + o.y, r.x1 + o.x, r.y1 + o.y}; }

// The fonts a tile's caption is drawn in, and its sizes (window coordinates); none before the first
// frame (no font to measure: the tiles then have no caption strip).
struct CaptionFonts {
  ImFont* text = nullptr;
  ImFont* caption = nullptr;
  float fs = 0, least = 0;
};

CaptionFonts caption_fonts(const AppState& st) {
  CaptionFonts f;
  f.text = st.fonts.text ? st.fonts.text : ImGui::GetCurrentContext() ? ImGui::GetFont() : nullptr;
  if (f.text == nullptr) return f;
  f.caption = st.fonts.caption ? st.fonts.caption : f.text;
  f.fs = f.text->FontSize;
  f.least = in_view_text_px(st);
  return f;
}

// A tile's caption block, its note wrapped to the tile's width (`w` × `h`: the whole tile, window
// coordinates). At most half the tile with its margins (a small tile keeps a picture): a taller
// block is drawn smaller, never over the picture.
CaptionBlock tile_caption(const Tile& t, const CaptionFonts& f, float w, float h) {
  const float inner = std::max(w - f.fs * 1.2f, f.fs * 2.0f), room = h / 2 - f.fs * 0.9f;
  float scale = 1.0f;
  CaptionBlock b = caption_block(t, f.caption, f.text, inner, inner, f.least, scale);
  for (int i = 0; i < 4 && b.height > room && room > 0; ++i) {  // (wrapped anew at each size)
    scale *= room / b.height;
    b = caption_block(t, f.caption, f.text, inner, inner, f.least, scale);
  }
  return b;
}

// The strip at the top of a labelled tile that holds its caption, framebuffer pixels: the picture
// is drawn below it, so a caption never covers the airplane, its trails or an axis letter however
// large the text (at most half the tile: a tiny tile keeps a picture).
int caption_strip_pixels(const AppState& st, const Tile& t, const CaptionFonts& f) {
  if (t.label.empty() || f.text == nullptr) return 0;
  const float ratio = st.layout.pixel_ratio > 0 ? st.layout.pixel_ratio : 1.0f;
  const CaptionBlock b = tile_caption(t, f, static_cast<float>(t.frame.width) / ratio, static_cast<float>(t.frame.height) / ratio);
  const int px = static_cast<int>(std::ceil((b.height + f.fs * 0.9f) * ratio));
  return std::min(px, t.frame.height / 2);
}

// A tile's camera fitted to its points (fit_camera), from the memo when nothing it depends on changed:
// the picture's size, the camera, the UI scale, the zoom and the points — their generation when the
// view caches them (Tile::fit_generation), else a checksum of them all.
render::Camera fitted_camera(const Tile& t, double zoom, ViewHost::FitMemo& memo) {
  const render::FrameDesc& f = t.frame;
  double sum = 0.0, weighted = 0.0;
  if (t.fit_generation == 0)
    for (std::size_t i = 0; i < t.fit.size(); ++i) {
      const FitPoint& p = t.fit[i];
      const double v = p.p.x + 3.0 * p.p.y + 7.0 * p.p.z + 11.0 * p.margin_px + (p.letter ? 13.0 : 0.0);
      sum += v;
      weighted += v * static_cast<double>(i % 97 + 1);
    }
  const std::array<double, 11> key{static_cast<double>(f.width), static_cast<double>(f.height), f.camera.yaw_deg,
                                   f.camera.pitch_deg, f.camera.fov_deg, f.ui_scale, zoom,
                                   static_cast<double>(t.fit.size()), static_cast<double>(t.fit_generation), sum,
                                   weighted};
  if (key != memo.key) memo = {key, fit_camera(f, t.fit, zoom)};
  return memo.camera;
}

}  // namespace

namespace {

// The tiles as view_tiles lays them out, and each one's caption strip (framebuffer pixels).
std::vector<Tile> placed_tiles(const AppState& st, std::vector<int>& strips) {
  const ViewHost* h = host_if_any(st);
  if (!h) return {};
  const int width = st.layout.view_width, height = tiles_height(st);
  std::vector<Tile> tiles = h->current()->tiles(st, width, height);
  const auto e = static_cast<std::size_t>(h->enlarged);
  if (h->enlarged >= 0 && e < tiles.size() && tiles.size() >= 2) {
    // Enlarged: that tile alone, the whole view (its camera fitted again below: the airplane grows with the tile).
    Tile t = std::move(tiles[e]);
    t.x = t.y = 0;
    t.frame.width = std::max(width, 1);
    t.frame.height = height;
    tiles = {std::move(t)};
  }
  // Each labelled tile's picture below its caption strip (draw_overlay draws the caption there),
  // its camera then as close as what it shows allows (Tile::fit), times the lecturer's zoom.
  const CaptionFonts f = caption_fonts(st);
  strips.clear();
  for (Tile& t : tiles) {
    const int strip = caption_strip_pixels(st, t, f);
    t.y += strip;
    t.frame.height -= strip;
    strips.push_back(strip);
  }
  h->fit_memo.resize(tiles.size());
  for (std::size_t i = 0; i < tiles.size(); ++i)
    if (!tiles[i].fit.empty()) tiles[i].frame.camera = fitted_camera(tiles[i], zoom_factor(st), h->fit_memo[i]);
  return tiles;
}

}  // namespace

std::vector<Tile> view_tiles(const AppState& st) {
  std::vector<int> strips;
  return placed_tiles(st, strips);
}

void draw_overlay(AppState& st) {
  ViewHost& h = host(st);
  const ViewOverlayClip clip(st);
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const float ratio = st.layout.pixel_ratio > 0 ? st.layout.pixel_ratio : 1.0f;
  const CaptionFonts cf = caption_fonts(st);
  ImFont* text = cf.text ? cf.text : ImGui::GetFont();
  ImFont* caption = cf.caption ? cf.caption : text;
  const float fs = text->FontSize, least = in_view_text_px(st);
  std::vector<int> strips;
  const auto tiles = placed_tiles(st, strips);
  h.view_texts.clear();
  h.tile_captions.resize(tiles.size());
  for (std::size_t k = 0; k < tiles.size(); ++k) {
    const Tile& t = tiles[k];
    ViewHost::TileCaption& tc = h.tile_captions[k];
    tc.boxes.clear();
    tc.labels.clear();
    tc.tags.clear();
    if (t.label.empty()) continue;  // explore: the app's own frame, no caption
    // The picture (t.frame at t.x, t.y) and, above it, the tile's caption strip.
    const ImVec2 p(static_cast<float>(t.x) / ratio, static_cast<float>(t.y) / ratio);
    const float w = static_cast<float>(t.frame.width) / ratio, hgt = static_cast<float>(t.frame.height) / ratio;
    // (the strip view_tiles took above the picture: the block is measured on the whole tile)
    const float top = p.y - static_cast<float>(strips[k]) / ratio;
    const CaptionBlock b = tile_caption(t, cf, w, hgt + static_cast<float>(strips[k]) / ratio);
    if (tiles.size() > 1 || t.frame.width < st.layout.view_width)
      dl->AddRect(ImVec2(p.x, top), ImVec2(p.x + w, p.y + hgt), IM_COL32(190, 190, 200, 255), 0.0f, 0, 1.0f);
    for (const PxRect& r : axis_label_rects(t.frame))
      tc.labels.push_back({p.x + r.x0 / ratio, p.y + r.y0 / ratio, p.x + r.x1 / ratio, p.y + r.y1 / ratio});
    {  // the airplane itself as far as the picture shows it (tests check no caption covers it; a
       // drifting matrix grows out of its picture, clipped there)
      const PxRect r = body_rect(t.frame);
      tc.body = {p.x + std::max(r.x0, 0.0f) / ratio, p.y + std::max(r.y0, 0.0f) / ratio,
                 p.x + std::min(r.x1, static_cast<float>(t.frame.width)) / ratio,
                 p.y + std::min(r.y1, static_cast<float>(t.frame.height)) / ratio};
    }
    const ImVec2 o(p.x + fs * 0.6f, top + fs * 0.5f);
    tc.boxes.push_back(moved(b.label, o));
    if (b.has_note) tc.boxes.push_back(moved(b.note, o));
    // Whatever still does not fit is clipped at the tile's edge, never drawn over the neighbour.
    dl->PushClipRect(ImVec2(p.x, top), ImVec2(p.x + w, p.y + hgt), true);
    const PxRect lr = tc.boxes[0];
    dl->AddRectFilled(ImVec2(lr.x0, lr.y0), ImVec2(lr.x1, lr.y1), u32(t.color, 0.92f), b.label_size * 0.3f);
    dl->AddText(caption, b.label_size, o, IM_COL32(255, 255, 255, 255), b.label_text.c_str());
    if (b.has_note) {
      const PxRect nr = tc.boxes[1];
      const float np = b.note_size * 0.3f;
      dl->AddRectFilled(ImVec2(nr.x0, nr.y0), ImVec2(nr.x1, nr.y1), IM_COL32(255, 255, 255, 200), np);
      dl->AddText(b.note_font, b.note_size, ImVec2(nr.x0 + np, nr.y0 + np), IM_COL32(30, 30, 36, 255), b.note_text.c_str());
    }
    dl->PopClipRect();
    h.view_texts.push_back({t.label, tc.boxes[0], b.label_size, true});
    if (b.has_note) h.view_texts.push_back({t.note, tc.boxes[1], b.note_size, true});
    if (!t.tags.empty()) draw_tile_tags(h, dl, t, p, ratio, least > fs ? caption : text, std::max(least, fs), tc);
  }
  // The comparison step's table, across the view right of its one airplane.
  if (const auto* c = dynamic_cast<const ComparisonView*>(h.current()); c && c->table_in_view && !tiles.empty()) {
    const float size = std::max(fs, least), m = size * 0.8f;
    const float x0 = static_cast<float>(tiles[0].frame.width) / ratio + m;
    const float x1 = static_cast<float>(st.layout.view_width) / ratio - m;
    const float y1 = static_cast<float>(tiles_height(st)) / ratio - m;
    if (const float used = c->draw_table(dl, size > fs ? caption : text, size, x0, m, x1, y1); used > 0)
      h.view_texts.push_back({"comparison table", {x0 - m * 0.3f, m * 0.7f, x1 + m * 0.3f, m + used}, size, true});
  }
  draw_slide_board(st, dl, tiles);  // the Criteria and Operations steps' numbers, right of Explore's tile
  h.current()->draw_board(st, dl, tiles);
  draw_caption(st);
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
      caps.push_back({{"boxes", boxes}, {"letters", letters}, {"body", rect(c.body)}});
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

// Lecture mode's caption band: a strip at the bottom of the 3D view, reserved (the tiles are laid
// out above it, so the caption never hides a tile's body or figure), holding the slide's two lines
// — the claim and what to look at — and the lecture's keys. Each line wraps to the view's width,
// and the band grows with it: a long caption, a small window or a large UI scale stay readable.
// Outside lecture mode a tiled view's hint bar is the band's one line (its tiles above it too).
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <imgui.h>

#include "app/app.hpp"
#include "app/lecture/host.hpp"
#include "app/panel_widgets.hpp"

namespace app::lecture {
namespace {

// Hint items 4 spaces apart, each held together by no-break spaces, so a narrow view breaks the
// line between items only ("V:" / "next view" was a 1024 px projector's).
std::string joined(const std::vector<std::string>& items, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n && i < items.size(); ++i) {
    if (!out.empty()) out += "    ";
    for (const char c : items[i]) out += c == ' ' ? std::string("\u00a0") : std::string(1, c);
  }
  return out;
}

struct Line {
  std::string text;
  ImFont* font = nullptr;
  float size = 0, pad = 0;
  ImVec2 box;  // the wrapped text's size
};

struct Band {
  float height = 0, wrap = 0, gap = 0;  // window coordinates
  Line head, body, keys;
  float button_w = 0, button_h = 0;  // the drawer's button at the keys line's right end (0: none)
  bool lecture = false;  // the slide's lines above the keys (else the keys alone: a tiled view's hint bar)
};

// The drawer's button (lecture mode, the panel closed): its words and width, window coordinates.
constexpr const char* kDrawerButton = "Panel  (Tab)";
float drawer_button_width(ImFont* font, float size) {
  return font->CalcTextSizeA(size, FLT_MAX, 0.0f, kDrawerButton).x + size * 1.2f;
}

Line line(const std::string& text, ImFont* font, float size, float pad, float wrap) {
  Line l{ui::wrap_at_spaces(font, size, wrap, text), font, size, pad, {}};  // (never inside a number)
  l.box = font->CalcTextSizeA(size, FLT_MAX, 0.0f, l.text.c_str());
  return l;
}

// The keys line: the hint items wrapped to `wrap`, in at most `max_lines` lines; the last items (the
// least useful: the app's keys, everywhere the same and in the panel) dropped when they do not fit.
Line keys_line(const std::vector<std::string>& items, ImFont* font, float size, float wrap, int max_lines) {
  const float most = font->CalcTextSizeA(size, FLT_MAX, 0.0f, "X").y * static_cast<float>(max_lines) + 0.5f;
  for (std::size_t n = items.size();; --n) {
    Line l = line(joined(items, n), font, size, 0.0f, wrap);
    if (l.box.y <= most || n <= 1) return l;
  }
}

// The keys and the drawer's button at the in-view text's least size (read from the back row like
// the captions; from the caption font's raster when the text font's would be magnified): the keys
// from the left, wrapped clear of the button at their right end.
void add_keys(Band& b, const AppState& st, const std::vector<std::string>& items, ImFont* text, ImFont* caption,
              int max_lines) {
  const float fs = text->FontSize, ks = std::max(fs * 0.8f, in_view_text_px(st));
  ImFont* kf = ks > fs ? caption : text;
  if (st.layout.drawer && st.layout.drawer_width == 0) b.button_w = drawer_button_width(kf, ks);
  const float room = std::max(b.wrap - (b.button_w > 0 ? b.button_w + ks : 0.0f), fs * 4.0f);
  b.keys = keys_line(items, kf, ks, room, max_lines);
  b.button_h = ks * 1.4f;  // (the text and a frame's padding, given: no style needed to measure)
  b.keys.box.y = std::max(b.keys.box.y, b.button_w > 0 ? b.button_h : 0.0f);  // (the button's row)
}

// Window coordinates (what ImGui draws in). In lecture mode the slide's two lines and the keys;
// outside it a tiled view's hint bar alone (its tiles laid out above it, so the keys cover none of
// their airplanes); else empty (Explore's hint bar floats over its frame: overlay.cpp).
Band band(const AppState& st) {
  Band b;
  const ViewHost* h = host_if_any(st);
  if (!h || (!h->lecture.on && (!st.show_ui || !h->current()->tiled()))) return b;
  const float ratio = st.layout.pixel_ratio > 0 ? st.layout.pixel_ratio : 1.0f;
  const float vw = static_cast<float>(st.layout.view_width) / ratio, vh = static_cast<float>(st.layout.fb_height) / ratio;
  ImFont* text = st.fonts.text ? st.fonts.text : ImGui::GetCurrentContext() ? ImGui::GetFont() : nullptr;
  if (text == nullptr) return b;  // no font yet (before the first frame): nothing to measure
  ImFont* caption = st.fonts.caption ? st.fonts.caption : text;
  const float fs = text->FontSize;
  b.wrap = std::max(vw - fs * 2.0f, fs * 4.0f);  // inside the margins and the boxes' padding
  const float gap = b.gap = fs * 0.45f;
  if (!h->lecture.on) {
    add_keys(b, st, key_hints(st), text, caption, 3);
    b.height = std::min(gap + b.keys.box.y + gap, vh * 0.4f);
    return b;
  }
  b.lecture = true;
  const Slide& s = slides()[static_cast<std::size_t>(h->lecture.slide)];
  char head[240];
  ui::format(head, sizeof head, "%d/%d  %s", h->lecture.slide + 1, static_cast<int>(slides().size()), s.caption1);
  // The slide's two lines at least in_view_text_px (from the caption font's raster when larger than
  // the text font's: scaled down, not magnified).
  const float least = in_view_text_px(st);
  const float hs = std::max(caption->FontSize * 0.8f, least), bs = std::max(fs, least);
  b.head = line(head, caption, hs, hs * 0.3f, b.wrap);
  b.body = line(s.caption2, bs > fs ? caption : text, bs, bs * 0.3f, b.wrap);
  if (st.show_ui) add_keys(b, st, key_hints(st, HintSet::Band), text, caption, 2);
  b.height = gap + b.head.box.y + 2 * b.head.pad + gap + b.body.box.y + 2 * b.body.pad + gap;
  if (!b.keys.text.empty()) b.height += b.keys.box.y + gap * 0.5f;
  b.height = std::min(b.height, vh * 0.6f);  // a tiny window: the tiles keep at least 40 %
  return b;
}

void boxed(ImDrawList* dl, const Line& l, float centre_x, float y, ImU32 fg, ImU32 bg) {
  const ImVec2 p(centre_x - l.box.x / 2, y + l.pad);
  if (bg != 0)
    dl->AddRectFilled(ImVec2(p.x - l.pad, p.y - l.pad), ImVec2(p.x + l.box.x + l.pad, p.y + l.box.y + l.pad), bg, l.pad);
  dl->AddText(l.font, l.size, p, fg, l.text.c_str());  // (wrapped already: line())
}

}  // namespace

int caption_band_pixels(const AppState& st) {
  const float ratio = st.layout.pixel_ratio > 0 ? st.layout.pixel_ratio : 1.0f;
  return static_cast<int>(std::ceil(band(st).height * ratio));
}

void draw_caption(AppState& st) {
  const Band b = band(st);
  if (b.height <= 0) return;
  const ViewOverlayClip clip(st);
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const float ratio = st.layout.pixel_ratio > 0 ? st.layout.pixel_ratio : 1.0f;
  const float vw = static_cast<float>(st.layout.view_width) / ratio, vh = static_cast<float>(st.layout.fb_height) / ratio;
  // The band's colour is already there: present_canvas (app/canvas.cpp) clears the strip (the tiles end above it) before
  // ImGui draws — an opaque rectangle here too was a second textured fill of the whole strip.
  const float top = vh - static_cast<float>(caption_band_pixels(st)) / ratio;
  dl->AddLine(ImVec2(0, top), ImVec2(vw, top), IM_COL32(170, 176, 190, 255), 1.0f);
  const float gap = b.gap;  // (band()'s: what the band's height was measured with)
  float y = top + gap;
  ViewHost& h = host(st);
  const auto record = [&](const Line& l, float cy) {
    const float x = vw / 2 - l.box.x / 2;
    h.view_texts.push_back({"caption", {x - l.pad, cy, x + l.box.x + l.pad, cy + l.box.y + 2 * l.pad}, l.size, true});
  };
  if (b.lecture) {
    boxed(dl, b.head, vw / 2, y, IM_COL32(255, 255, 255, 255), IM_COL32(26, 82, 191, 240));
    record(b.head, y);
    y += b.head.box.y + 2 * b.head.pad + gap;
    boxed(dl, b.body, vw / 2, y, IM_COL32(25, 25, 30, 255), IM_COL32(255, 255, 255, 255));
    record(b.body, y);
    y += b.body.box.y + 2 * b.body.pad + gap * 0.5f;
  }
  if (b.keys.text.empty()) return;
  // The keys: centred without the drawer's button, else from the left margin (the button at the right).
  const float kx = b.button_w > 0 ? (vw - b.wrap) / 2 : vw / 2 - b.keys.box.x / 2;
  dl->AddText(b.keys.font, b.keys.size, ImVec2(kx, y), IM_COL32(70, 74, 88, 255), b.keys.text.c_str());
  h.view_texts.push_back({b.lecture ? "keys" : "hint bar", {kx, y, kx + b.keys.box.x, y + b.keys.box.y}, b.keys.size, false});
  if (b.button_w <= 0) return;
  // The drawer's button, at the keys line's right end: the one visible way to the panel's controls.
  const ImVec2 at(vw - b.button_w - (vw - b.wrap) / 2, y);
  // (sized here, not auto-resized: an auto-resized window is hidden in its first frame, and the
  // window would then show the button a frame later than the offscreen frames do)
  ImGui::SetNextWindowPos(at);
  ImGui::SetNextWindowSize(ImVec2(b.button_w, b.button_h));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin("##drawer_button", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoFocusOnAppearing);
  ImGui::PushFont(b.keys.font);
  ImGui::SetWindowFontScale(b.keys.size / b.keys.font->FontSize);
  if (ImGui::Button(kDrawerButton, ImVec2(b.button_w, b.button_h))) st.drawer_open = true;
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  ImGui::PopFont();
  ImGui::End();
  ImGui::PopStyleVar();
  h.view_texts.push_back({"drawer button", {lo.x, lo.y, hi.x, hi.y}, b.keys.size, false});
}

}  // namespace app::lecture

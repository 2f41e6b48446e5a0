// Lecture mode's caption band: a strip at the bottom of the 3D view, reserved (the tiles are laid
// out above it, so the caption never hides a tile's body or figure), holding the slide's two lines
// — the claim and what to look at — and the lecture's keys. Each line wraps to the view's width,
// and the band grows with it: a long caption, a small window or a large UI scale stay readable.
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "app/app.hpp"
#include "app/lecture/host.hpp"
#include "app/panel_widgets.hpp"

namespace app::lecture {
namespace {

// The lecture's keys and the step's view's (key_hints: the tables the keys are handled by), 4
// spaces apart; each item held together by no-break spaces, so a narrow view breaks the line
// between items only ("V:" / "next view" was a 1024 px projector's).
std::string keys_line(const AppState& st) {
  std::string out;
  for (const std::string& item : key_hints(st, HintSet::Band)) {
    if (!out.empty()) out += "    ";
    for (const char c : item) out += c == ' ' ? std::string("\u00a0") : std::string(1, c);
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
  float height = 0, wrap = 0;  // window coordinates
  Line head, body, keys;
  float button_w = 0;  // the drawer's button at the keys line's right end (0: none)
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

// Window coordinates (what ImGui draws in); the band is empty when lecture mode is off.
Band band(const AppState& st) {
  Band b;
  const ViewHost* h = host_if_any(st);
  if (!h || !st.model.lecture().on) return b;
  const float ratio = st.layout.pixel_ratio > 0 ? st.layout.pixel_ratio : 1.0f;
  const float vw = static_cast<float>(st.layout.view_width) / ratio, vh = static_cast<float>(st.layout.fb_height) / ratio;
  ImFont* text = st.fonts.text ? st.fonts.text : ImGui::GetCurrentContext() ? ImGui::GetFont() : nullptr;
  if (text == nullptr) return b;  // no font yet (before the first frame): nothing to measure
  ImFont* caption = st.fonts.caption ? st.fonts.caption : text;
  const float fs = text->FontSize;
  const Slide& s = slides()[static_cast<std::size_t>(st.model.lecture().slide)];
  char head[240];
  ui::format(head, sizeof head, "%d/%d  %s", st.model.lecture().slide + 1, static_cast<int>(slides().size()), s.caption1);
  // The slide's two lines at least in_view_text_px (from the caption font's raster when larger than
  // the text font's: scaled down, not magnified).
  const float least = in_view_text_px(st);
  const float hs = std::max(caption->FontSize * 0.8f, least), bs = std::max(fs, least);
  b.wrap = std::max(vw - fs * 2.0f, fs * 4.0f);  // inside the margins and the boxes' padding
  b.head = line(head, caption, hs, hs * 0.3f, b.wrap);
  b.body = line(s.caption2, bs > fs ? caption : text, bs, bs * 0.3f, b.wrap);
  if (st.show_ui) {
    // (the keys centred, clear of the drawer's button at their right end)
    if (st.layout.drawer && st.layout.drawer_width == 0) b.button_w = drawer_button_width(text, fs);
    b.keys = line(keys_line(st), text, fs * 0.8f, 0.0f, std::max(b.wrap - 2.0f * (b.button_w + fs), fs * 4.0f));
    b.keys.box.y = std::max(b.keys.box.y, b.button_w > 0 ? fs * 1.6f : 0.0f);  // (the button's row)
  }
  const float gap = fs * 0.45f;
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
  const float gap = b.body.size * 0.45f;
  float y = top + gap;
  ViewHost& h = host(st);
  const auto record = [&](const Line& l, float cy, const char* what, bool point) {
    const float x = vw / 2 - l.box.x / 2;
    h.view_texts.push_back({what, {x - l.pad, cy, x + l.box.x + l.pad, cy + l.box.y + 2 * l.pad}, l.size, point});
  };
  boxed(dl, b.head, vw / 2, y, IM_COL32(255, 255, 255, 255), IM_COL32(26, 82, 191, 240));
  record(b.head, y, "caption", true);
  y += b.head.box.y + 2 * b.head.pad + gap;
  boxed(dl, b.body, vw / 2, y, IM_COL32(25, 25, 30, 255), IM_COL32(255, 255, 255, 255));
  record(b.body, y, "caption", true);
  y += b.body.box.y + 2 * b.body.pad + gap * 0.5f;
  if (b.keys.text.empty()) return;
  boxed(dl, b.keys, vw / 2, y, IM_COL32(70, 74, 88, 255), 0);
  record(b.keys, y, "keys", false);
  if (b.button_w <= 0) return;
  // The drawer's button, at the keys line's right end: the one visible way to the panel's controls.
  const ImVec2 at(vw - b.button_w - b.keys.size, y);
  // (sized here, not auto-resized: an auto-resized window is hidden in its first frame, and the
  // window would then show the button a frame later than the offscreen frames do)
  ImGui::SetNextWindowPos(at);
  ImGui::SetNextWindowSize(ImVec2(b.button_w, ImGui::GetFrameHeight()));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin("##drawer_button", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoFocusOnAppearing);
  if (ImGui::Button(kDrawerButton, ImVec2(b.button_w, 0))) st.drawer_open = true;
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  ImGui::End();
  ImGui::PopStyleVar();
  h.view_texts.push_back({"drawer button", {lo.x, lo.y, hi.x, hi.y}, ImGui::GetFontSize(), false});
}

}  // namespace app::lecture

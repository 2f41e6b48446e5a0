#pragma once
// Fonts and style for a lecture hall: large, high-contrast, readable from the back row.
// The UI scale multiplies everything (Ctrl +/− in the window, remembered in settings.json);
// fonts are re-rasterised at the new size instead of stretched, so text stays crisp.
struct ImFont;

namespace app {

struct UiFonts {
  ImFont* text = nullptr;     // explainer text and widgets
  ImFont* numbers = nullptr;  // live numbers (monospace, so columns line up)
  ImFont* caption = nullptr;  // big captions over the 3D view (the gimbal-lock demo)
};

inline constexpr float kBaseFontPx = 19.0f;  // at UI scale 1; the default scale grows with the window
inline constexpr float kMinUiScale = 0.5f;
inline constexpr float kMaxUiScale = 4.0f;
// The side panel: wide enough for a 3×3 matrix of signed numbers at UI scale 1, and at most this
// fraction of the window (layout.cpp update_layout). Ctrl + stops where the panel would be cut off.
inline constexpr float kPanelWidthAtScale1 = 470.0f;
inline constexpr float kPanelMaxFraction = 0.45f;
// Lecture mode's drawer lies over the view: it may take nearly the whole width, so Ctrl + reaches
// past 200 % on a 1024 px projector before any of its rows is cut off.
inline constexpr float kDrawerMaxFraction = 0.96f;
// The narrowest panel whose rows are not cut off, at UI scale 1, in every view and slide: measured
// by tests/app/offscreen_panel_test.cpp (NoSlidesPanelRowIsCutOffAtTheLargestFittingScale) — the
// interpolation view's rows clip a 1024 px window's panel from scale 1.09, the comparison table's a
// 1024 px drawer's from 2.27 (385, the explore panel's widest row, let the lecture views' rows be cut
// off at 1.2).
inline constexpr float kPanelFitWidthAtScale1 = 434.0f;

// (Re)builds the font atlas and the style for `scale` (in framebuffer pixels per 1 UI unit, i.e.
// already multiplied by the display's content scale). Call between frames (before
// ImGui::NewFrame); with recreate_backend_objects the GL3 backend's font texture is re-uploaded.
UiFonts build_fonts_and_style(float scale, bool recreate_backend_objects);

// A default scale for a window `fb_height` pixels tall: 1 at 720p, growing with the height.
float default_ui_scale(int fb_height);

}  // namespace app

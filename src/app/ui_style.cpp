#include "app/ui_style.hpp"

#include <algorithm>
#include <filesystem>

#include <imgui.h>
#include <imgui_impl_opengl3.h>

namespace app {
namespace {

// Debian's fonts-dejavu-core: covers Greek, arrows and the mathematical operators the formulas use
// (θ, ω, ‖, ×, ·, ←, ², ⁻¹). Without it ImGui's built-in font is used and those show as '?'.
constexpr const char* kTextFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr const char* kMonoFont = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";

// Only the glyphs the panel uses: rasterising whole Unicode blocks (arrows, operators, …) for
// three fonts took seconds on llvmpipe machines and delayed the first frame.
const ImWchar* glyph_ranges() {
  static ImVector<ImWchar> ranges;
  if (ranges.empty()) {
    ImFontGlyphRangesBuilder b;
    b.AddRanges(ImGui::GetIO().Fonts->GetGlyphRangesDefault());  // Basic Latin + Latin-1 (°, ·, ², ±)
    b.AddText("αβγδεθλμπρσφψωΔΘΣΦΨΩ"              // Greek
              "ȧ"                                  // the angle rates
              "ᵀ⁻¹⁰²³⁴ⁿ₀₁₂₃"                       // Rᵀ, q⁻¹, a₁ a₂ a₃, log₁₀
              "–—‘’“”…‖•"                          // punctuation, norms
              "←→↑↓↔⇒⇐"                            // arrows
              "−×÷·≈≠≤≥∞∥⊥√∂∑∘"                    // operators
              "●○■□▶▼▲");                          // shapes
    b.BuildRanges(&ranges);
  }
  return ranges.Data;
}

ImFont* add_font(const char* path, float px) {
  ImGuiIO& io = ImGui::GetIO();
  ImFontConfig cfg;
  cfg.OversampleH = 2;
  cfg.OversampleV = 1;
  if (std::filesystem::exists(path)) return io.Fonts->AddFontFromFileTTF(path, px, &cfg, glyph_ranges());
  cfg.SizePixels = px;
  return io.Fonts->AddFontDefault(&cfg);
}

void apply_style(float scale) {
  ImGuiStyle style;  // fresh, so repeated scale changes do not compound
  ImGui::StyleColorsLight(&style);
  style.WindowRounding = 6.0f;
  // Square widgets (frames, buttons, slider grabs, the scrollbar): a rounded one is a fan of thin
  // triangles with an anti-aliased fringe, and on llvmpipe each thin triangle costs per 4×4 block
  // it touches — slide 18's UI went from 3975 to 3335 triangles (2002 → 1469 under 20 px²).
  style.FrameRounding = 0.0f;
  style.GrabRounding = 0.0f;
  style.ScrollbarRounding = 0.0f;
  style.WindowBorderSize = 0.0f;
  style.FramePadding = ImVec2(7.0f, 4.0f);
  style.ItemSpacing = ImVec2(8.0f, 6.0f);
  style.WindowPadding = ImVec2(12.0f, 10.0f);
  style.ScrollbarSize = 16.0f;
  style.GrabMinSize = 14.0f;
  // High contrast for projectors: near-black text on a light panel, a saturated accent.
  ImVec4* c = style.Colors;
  c[ImGuiCol_Text] = ImVec4(0.08f, 0.08f, 0.10f, 1.0f);
  c[ImGuiCol_WindowBg] = ImVec4(0.975f, 0.975f, 0.97f, 1.0f);  // opaque: nothing shows through
  c[ImGuiCol_Header] = ImVec4(0.80f, 0.86f, 0.97f, 1.0f);
  c[ImGuiCol_HeaderHovered] = ImVec4(0.70f, 0.80f, 0.97f, 1.0f);
  c[ImGuiCol_Button] = ImVec4(0.86f, 0.89f, 0.95f, 1.0f);
  c[ImGuiCol_ButtonHovered] = ImVec4(0.72f, 0.80f, 0.96f, 1.0f);
  c[ImGuiCol_ButtonActive] = ImVec4(0.55f, 0.68f, 0.95f, 1.0f);
  c[ImGuiCol_FrameBg] = ImVec4(0.90f, 0.91f, 0.93f, 1.0f);
  c[ImGuiCol_PlotLines] = ImVec4(0.80f, 0.20f, 0.15f, 1.0f);
  style.ScaleAllSizes(scale);
  ImGui::GetStyle() = style;
}

}  // namespace

UiFonts build_fonts_and_style(float scale, bool recreate_backend_objects) {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  UiFonts f;
  f.text = add_font(kTextFont, kBaseFontPx * scale);
  f.numbers = add_font(kMonoFont, kBaseFontPx * scale);
  f.caption = add_font(kTextFont, 1.7f * kBaseFontPx * scale);
  io.Fonts->Build();
  io.FontDefault = f.text;
  apply_style(scale);
  // Upload the new atlas. Only the font texture is replaced: destroying all of the GL3 backend's
  // device objects here (its program and buffers) left it drawing nothing, with GL_INVALID_VALUE,
  // once the renderer had run.
  if (recreate_backend_objects) {
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
  }
  return f;
}

float default_ui_scale(int fb_height) {
  return std::clamp(static_cast<float>(fb_height) / 720.0f, 1.0f, kMaxUiScale);
}

}  // namespace app

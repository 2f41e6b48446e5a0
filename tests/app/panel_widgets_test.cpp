// The panel's numbers (number_text.hpp, ui_sliders.hpp): normalised before printf, so no negative zeros; the gimbal wording; sliders.
#include <cfloat>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/panel_widgets.hpp"

namespace {

using app::ui::shown;
using app::ui::str;

TEST(PanelNumbers, AValueThatRoundsToZeroAtTheShownPrecisionIsPositiveZero) {
  EXPECT_FALSE(std::signbit(shown(-0.0, 3))) << "−0 itself";
  EXPECT_FALSE(std::signbit(shown(-1e-17, 5)));
  EXPECT_EQ(shown(-0.0004, 3), 0.0);
  EXPECT_EQ(shown(-0.4, 0), 0.0);
  EXPECT_EQ(shown(-0.004, 2), 0.0);
  EXPECT_EQ(shown(-0.004, 3), -0.004) << "prints -0.004 at 3 places: a real negative, kept";
  EXPECT_EQ(shown(-0.006, 2), -0.006) << "prints -0.01";
  EXPECT_EQ(shown(-0.0005001, 3), -0.0005001) << "prints -0.001";
  EXPECT_EQ(shown(0.25, 0), 0.25) << "positive values untouched (printf rounds them)";
  EXPECT_EQ(shown(-170.0, 0), -170.0);
  EXPECT_TRUE(std::isnan(shown(NAN, 3)));
  EXPECT_EQ(shown(-INFINITY, 3), -INFINITY);
}

TEST(PanelNumbers, NormalisedNumbersPrintWithoutANegativeZero) {
  // What every caller writes: the value through shown() at its conversion's precision, then printf.
  EXPECT_EQ(str("%.3f", shown(-0.0, 3)), "0.000");
  EXPECT_EQ(str("%.3f", shown(-1e-17, 3)), "0.000");
  EXPECT_EQ(str("%+.3f", shown(-1e-17, 3)), "+0.000") << "the + flag keeps its column: + for zero";
  EXPECT_EQ(str("%6.2f|", shown(-0.001, 2)), "  0.00|") << "width kept";
  EXPECT_EQ(str("%.0f°", shown(-0.4, 0)), "0°");
  EXPECT_EQ(str("(%+.3f, %+.3f, %+.3f)", shown(0.5, 3), shown(-0.0, 3), shown(-2e-16, 3)), "(+0.500, +0.000, +0.000)");
  EXPECT_EQ(str("%.3f", shown(-0.0005001, 3)), "-0.001");
  // At every precision the threshold is where printf itself turns to a non-zero digit.
  for (int d = 0; d <= 8; ++d) {
    const double unit = std::pow(10.0, -d);
    for (double v : {-0.49 * unit, -0.4999 * unit, -0.51 * unit, -0.6 * unit, -1e-20}) {
      const std::string raw = str("%.*f", d, v);
      const bool prints_zero = raw.find_first_of("123456789") == std::string::npos;
      EXPECT_EQ(shown(v, d) == 0.0, prints_zero) << v << " at " << d << " places prints " << raw;
    }
  }
}

TEST(PanelNumbers, FormatAndStrArePrintf) {
  EXPECT_EQ(str("%.2e", -1e-20), "-1.00e-20") << "small but not zero in %e";
  EXPECT_EQ(str("%d/%d %s", 3, 24, "SQUAD"), "3/24 SQUAD");
  EXPECT_EQ(str("%lld mul, %zu keys, %u, %x", 16LL, std::size_t{4}, 7u, 255u), "16 mul, 4 keys, 7, ff");
  EXPECT_EQ(str("100%% %c", 'x'), "100% x");
  char buf[6];
  EXPECT_EQ(app::ui::format(buf, sizeof buf, "abc %.3f", 1.0), 9) << "the full length, as snprintf";
  EXPECT_STREQ(buf, "abc 1");
  const std::string long_text(1000, 'x');
  EXPECT_EQ(str("%s!", long_text.c_str()).size(), 1001u);
}

TEST(PanelNumbers, WidgetValuesThatWouldShowANegativeZeroAreShownAsZero) {
  EXPECT_FALSE(std::signbit(shown(-1e-17, "%+.5f")));
  EXPECT_FALSE(std::signbit(shown(-0.0, "%+7.1f°"))) << "−0 itself";
  EXPECT_EQ(shown(-0.004, "%.2f"), 0.0);
  EXPECT_EQ(shown(-0.004, "t = %.2f  (← →)"), 0.0) << "text around the number";
  EXPECT_EQ(shown(-0.006, "%.2f"), -0.006) << "prints -0.01: a real negative, kept";
  EXPECT_EQ(shown(-0.004, "%.3f"), -0.004);
  EXPECT_EQ(shown(0.25, "%.0f°"), 0.25);
  EXPECT_EQ(shown(-0.4, "%.0f°"), 0.0);
  EXPECT_EQ(shown(-170.0, "%.0f°"), -170.0);
}

TEST(PanelGimbalWording, LockOnlyAtTheLockNearWithinADegree) {
  using app::ui::gimbal_wording;
  const char* lock = "gimbal lock: one degree of freedom lost";  // at the lock
  const auto at = gimbal_wording(0.0, 1.0, 15.0, lock);
  EXPECT_TRUE(at.at_lock);
  EXPECT_EQ(at.line, lock);
  EXPECT_EQ(gimbal_wording(1e-12, 1.0, 15.0, lock).line, lock) << "the demo's lock, up to rounding";
  EXPECT_EQ(gimbal_wording(0.049, 1.0, 15.0, lock).line, lock) << "prints as 0.0° from it";
  const auto near = gimbal_wording(0.6, 1.0, 15.0, lock);
  EXPECT_FALSE(near.at_lock);
  EXPECT_EQ(near.line, "near gimbal lock (0.6° from it)");
  EXPECT_EQ(near.line.find("one degree of freedom lost"), std::string::npos) << "not lost yet";
  EXPECT_NE(near.detail.find("nearly the same axis"), std::string::npos);
  EXPECT_EQ(gimbal_wording(0.05, 1.0, 15.0, lock).line, "near gimbal lock (0.1° from it)");
  EXPECT_EQ(gimbal_wording(1.0, 1.0, 15.0, lock).line, "near gimbal lock (1.0° from it)");
  EXPECT_EQ(gimbal_wording(5.0, 1.0, 15.0, lock).line, "approaching gimbal lock: a₂ is 5.0° from it");
  EXPECT_EQ(gimbal_wording(30.0, 1.0, 15.0, lock).line, "a₂ is 30.0° from gimbal lock");
  EXPECT_TRUE(gimbal_wording(30.0, 1.0, 15.0, lock).detail.empty());
}

}  // namespace

namespace app::ui {
namespace {

// The steps/s, t and h sliders (lecture views): the value is written beside the slider, inside the
// width given, so the grab never sits on it; the slider keeps its width whatever the value.
TEST(PanelSliderValue, TheValueSitsBesideTheSliderNotUnderItsGrab) {
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(800, 600);
  unsigned char* px = nullptr;
  int w = 0, h = 0;
  io.Fonts->GetTexDataAsRGBA32(&px, &w, &h);
  float slider_w[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    io.DeltaTime = 1.0f / 60.0f;
    ImGui::NewFrame();
    ImGui::Begin("panel");
    double v = k == 0 ? 5.0 : 400.0;
    const ImVec2 start = ImGui::GetCursorScreenPos();
    slider_value("##sps", v, 5.0, 400.0, "%.0f steps/s", 300.0f, ImGuiSliderFlags_Logarithmic);
    const ImVec2 text_min = ImGui::GetItemRectMin(), text_max = ImGui::GetItemRectMax();
    ImGui::End();
    ImGui::Render();
    slider_w[k] = text_min.x - ImGui::GetStyle().ItemInnerSpacing.x - start.x;
    EXPECT_GT(slider_w[k], 100.0f) << "the slider takes what the text leaves";
    EXPECT_LE(text_max.x, start.x + 300.0f + 0.5f) << "inside the width given";
    EXPECT_NEAR(text_min.y, start.y + ImGui::GetStyle().FramePadding.y, 1.0f) << "on the slider's line";
  }
  EXPECT_NEAR(slider_w[0], slider_w[1], 0.5f) << "5 or 400 steps/s: the slider does not change width";
  ImGui::DestroyContext();
}

}  // namespace
}  // namespace app::ui

namespace {

// Lines of `s`, split at '\n'.
std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out(1);
  for (char c : s)
    if (c == '\n') out.emplace_back();
    else out.back().push_back(c);
  return out;
}

struct FontContext {  // ImGui's default font, no display
  FontContext() {
    ImGui::CreateContext();
    unsigned char* px = nullptr;
    int w = 0, h = 0;
    ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&px, &w, &h);
  }
  ~FontContext() { ImGui::DestroyContext(); }
  ImFont* font() const { return ImGui::GetIO().Fonts->Fonts[0]; }
};

// A projector's narrow tile broke "(+0.50, +0.50, +0.50, +0.50)" as "… +0." / "50)" (ImGui also
// breaks after '.' and ','): broken at spaces only, each line a run of whole words within the width.
TEST(PanelWrap, LinesBreakAtSpacesOnlyNeverInsideANumber) {
  const FontContext ctx;
  const std::string text = "q2 q1 = (+0.50, +0.50, +0.50, +0.50)   error 0.54°";
  const float size = 13.0f;
  const float full = ctx.font()->CalcTextSizeA(size, FLT_MAX, 0.0f, text.c_str()).x;
  for (float width : {full * 0.9f, full * 0.6f, full * 0.3f}) {
    const std::string wrapped = app::ui::wrap_at_spaces(ctx.font(), size, width, text);
    const std::vector<std::string> lines = lines_of(wrapped);
    EXPECT_GT(lines.size(), 1u) << width;
    std::string joined;
    for (const std::string& l : lines) {
      EXPECT_FALSE(l.empty());
      EXPECT_NE(l.front(), ' ') << "a break drops its spaces";
      EXPECT_LE(ctx.font()->CalcTextSizeA(size, FLT_MAX, 0.0f, l.c_str()).x, width) << l;
      joined += (joined.empty() ? "" : " ") + l;
    }
    // Nothing lost, nothing split: the lines' words are the text's words, in order (a break inside
    // "+0.50," would give the words "+0." and "50,").
    const auto words = [](const std::string& s) {
      std::vector<std::string> out;
      std::string w;
      for (char c : s + ' ')
        if (c != ' ') w += c;
        else if (!w.empty()) out.push_back(std::move(w)), w.clear();
      return out;
    };
    EXPECT_EQ(words(joined), words(text));
  }
  // Wide enough: unchanged, its runs of spaces kept; given line breaks kept.
  EXPECT_EQ(app::ui::wrap_at_spaces(ctx.font(), size, full + 1.0f, text), text);
  EXPECT_EQ(app::ui::wrap_at_spaces(ctx.font(), size, 1e6f, "a\nb  c"), "a\nb  c");
  // A no-break space holds a formula; a word wider than the width stays whole.
  EXPECT_EQ(app::ui::wrap_at_spaces(ctx.font(), size, 1.0f, "‖q‖\u00A0=\u00A01 x"), "‖q‖\u00A0=\u00A01\nx");
}

}  // namespace

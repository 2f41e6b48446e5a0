// The panel's number formatting (panel_widgets.hpp): printf, without negative zeros.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "app/panel_widgets.hpp"

namespace {

using app::ui::str;

TEST(PanelFormat, ANegativeValueThatRoundsToZeroPrintsWithoutItsMinus) {
  EXPECT_EQ(str("%.3f", -0.0), "0.000");
  EXPECT_EQ(str("%.3f", -1e-17), "0.000");
  EXPECT_EQ(str("%.3f", -0.0004), "0.000");
  EXPECT_EQ(str("%+.3f", -1e-17), "+0.000") << "the + flag keeps its column: + for zero";
  EXPECT_EQ(str("%6.2f|", -0.001), "  0.00|") << "width kept";
  EXPECT_EQ(str("%.0f°", -0.4), "0°");
  EXPECT_EQ(str("%g", -0.0), "0");
  EXPECT_EQ(str("%.2e", -0.0), "0.00e+00");
  EXPECT_EQ(str("(%+.3f, %+.3f, %+.3f)", 0.5, -0.0, -2e-16), "(+0.500, +0.000, +0.000)");
}

TEST(PanelFormat, RealNegativesAndEverythingElseAsPrintf) {
  EXPECT_EQ(str("%.3f", -0.0005001), "-0.001");
  EXPECT_EQ(str("%+.4f", -0.25), "-0.2500");
  EXPECT_EQ(str("%.2e", -1e-20), "-1.00e-20") << "small but not zero in %e";
  EXPECT_EQ(str("%.1f", -INFINITY), "-inf");
  EXPECT_EQ(str("%d/%d %s", 3, 24, "SQUAD"), "3/24 SQUAD");
  EXPECT_EQ(str("%lld mul, %zu keys, %u, %x", 16LL, std::size_t{4}, 7u, 255u), "16 mul, 4 keys, 7, ff");
  EXPECT_EQ(str("%*.*f|%-5s|", 7, 2, -0.0, "ab"), "   0.00|ab   |") << "* width and precision";
  EXPECT_EQ(str("100%% %c", 'x'), "100% x");
  EXPECT_EQ(str("no conversions"), "no conversions");
}

TEST(PanelFormat, FormatTruncatesLikeSnprintfAndReturnsTheFullLength) {
  char buf[6];
  EXPECT_EQ(app::ui::format(buf, sizeof buf, "%.3f", -0.0), 5);
  EXPECT_STREQ(buf, "0.000");
  EXPECT_EQ(app::ui::format(buf, sizeof buf, "abc %.3f", 1.0), 9);
  EXPECT_STREQ(buf, "abc 1");
  const std::string long_text(1000, 'x');
  EXPECT_EQ(str("%s!", long_text.c_str()).size(), 1001u);
}

TEST(PanelFormat, WidgetValuesThatWouldShowANegativeZeroAreShownAsZero) {
  using app::ui::shown;
  EXPECT_EQ(std::signbit(shown(-1e-17, "%+.5f")), false);
  EXPECT_EQ(shown(-1e-17, "%+.5f"), 0.0);
  EXPECT_EQ(shown(-0.004, "%.2f"), 0.0);
  EXPECT_EQ(shown(-0.004, "t = %.2f  (← →)"), 0.0) << "text around the number";
  EXPECT_EQ(shown(-0.006, "%.2f"), -0.006) << "prints -0.01: a real negative, kept";
  EXPECT_EQ(shown(-0.004, "%.3f"), -0.004);
  EXPECT_EQ(shown(0.25, "%.0f°"), 0.25);
  EXPECT_EQ(shown(-0.4, "%.0f°"), 0.0);
  EXPECT_EQ(shown(-170.0, "%.0f°"), -170.0);
}

}  // namespace

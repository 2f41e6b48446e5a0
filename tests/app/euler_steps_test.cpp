// The Euler-angles step (slide 4) built rotation by rotation: intrinsic ZYX and extrinsic XYZ arrive
// at the same orientation (the library's own Euler conversion, an independent path) by different
// ways; the same angles as XYZ end elsewhere; ← → step one rotation; on the 1024×768 projector the
// airplane is large in each of the four tiles.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <imgui.h>
#include <nlohmann/json.hpp>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/app.hpp"
#include "app/lecture/euler_steps.hpp"
#include "app/lecture/host.hpp"
#include "app/lecture/lecture.hpp"
#include "app/ui_style.hpp"
#include "headless_gui.hpp"
#include "orient/euler.hpp"
#include "orient/quaternion.hpp"

namespace app::lecture {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

double apart_deg(const orient::Quat<double>& a, const orient::Quat<double>& b) {
  return orient::angle_between(a, b) / kDeg;
}

TEST(EulerSteps, IntrinsicAndExtrinsicArriveAtTheSameOrientationByDifferentWays) {
  const EulerStepsView v;
  const auto& d = v.deg;
  using orient::Axis;
  const orient::Quat<double> zyx = orient::quat_from_euler(
      orient::Euler<double>{orient::EulerSequence{{Axis::Z, Axis::Y, Axis::X}, true}, {d[0] * kDeg, d[1] * kDeg, d[2] * kDeg}});
  EXPECT_LT(apart_deg(v.intrinsic(3.0), zyx), 1e-9);
  EXPECT_LT(apart_deg(v.extrinsic(3.0), zyx), 1e-9) << "extrinsic X, Y, Z is intrinsic Z, Y, X";
  for (const double s : {0.5, 1.5, 2.5})
    EXPECT_GT(apart_deg(v.intrinsic(s), v.extrinsic(s)), 5.0) << "s = " << s << ": the two ways are the same way";
  EXPECT_LT(apart_deg(v.intrinsic(0.0), {1, 0, 0, 0}), 1e-12);
  // The same angles in the order XYZ.
  const orient::Quat<double> xyz = orient::quat_from_euler(
      orient::Euler<double>{orient::EulerSequence{{Axis::X, Axis::Y, Axis::Z}, true}, {d[2] * kDeg, d[1] * kDeg, d[0] * kDeg}});
  EXPECT_LT(apart_deg(v.xyz(), xyz), 1e-9);
  EXPECT_GT(apart_deg(v.xyz(), v.zyx()), 20.0) << "no standard order: ZYX and XYZ must end apart";
}

TEST(EulerSteps, ArrowKeysStepOneRotationAndPause) {
  HeadlessImGui gui;
  AppState st = make_state();
  go_to_slide(st, 3);
  ASSERT_STREQ(host(st).current()->id(), "euler-steps");
  auto& v = static_cast<EulerStepsView&>(*host(st).current());
  EXPECT_TRUE(v.playing);
  v.s = 1.4;
  EXPECT_TRUE(handle_key(st, GLFW_KEY_RIGHT, false));
  EXPECT_FALSE(v.playing);
  EXPECT_DOUBLE_EQ(v.s, 2.0);
  EXPECT_TRUE(handle_key(st, GLFW_KEY_RIGHT, false));
  EXPECT_TRUE(handle_key(st, GLFW_KEY_RIGHT, false));
  EXPECT_DOUBLE_EQ(v.s, 3.0) << "at most the three rotations";
  EXPECT_TRUE(handle_key(st, GLFW_KEY_LEFT, false));
  EXPECT_DOUBLE_EQ(v.s, 2.0);
  const auto hints = key_hints(st, HintSet::Band);
  EXPECT_NE(std::find(hints.begin(), hints.end(), "← →: one rotation"), hints.end());
}

TEST(EulerSteps, TheAirplaneIsLargeInEachTileAtTheProjectorSize) {
  constexpr int kW = 1024, kH = 768;
  HeadlessImGui gui(kW, kH);
  AppState st = make_state();
  st.ui_scale = default_ui_scale(kH);
  st.fonts = build_fonts_and_style(st.ui_scale, false);
  go_to_slide(st, 3);
  for (int f = 0; f < 200; ++f) {  // through the three rotations
    window_frame(st, kW, kH);
    if (f % 20 != 2) continue;
    const std::vector<Tile> tiles = view_tiles(st);
    ASSERT_EQ(tiles.size(), 4u);
    for (std::size_t k = 0; k < tiles.size(); ++k) {
      // (app.TileFit's rule, here through the whole animation: the body's screen box's longer side
      // against the tile's picture, below its caption strip)
      const PxRect r = body_rect(tiles[k].frame);
      const double picture_h = tiles[k].frame.height, size = std::max(r.x1 - r.x0, r.y1 - r.y0);
      EXPECT_GE(size, 0.35 * picture_h) << "frame " << f << ", tile " << k << ": the airplane " << size
                                        << " px in a picture " << picture_h << " px high";
      EXPECT_GE(r.y0, -1.0f) << "frame " << f << ", tile " << k << ": the airplane leaves its picture";
      EXPECT_LE(r.y1, tiles[k].frame.height + 1.0f) << "frame " << f << ", tile " << k;
    }
  }
}

}  // namespace
}  // namespace app::lecture

// The window's frame with its side panel, rendered offscreen (no display): laid out as the window
// does, deterministic, and the panel shows the scene's own representation.
#include "app/offscreen_panel.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include "app/ui_style.hpp"
#include "image/image.hpp"
#include "platform/offscreen_render.hpp"

namespace {

scene::Scene euler_scene() {
  scene::Scene s;
  s.width = 1280;
  s.height = 720;
  s.background = {1.0, 1.0, 1.0};
  s.body = scene::Orientation{"euler-ZYX", {30, 90, 10}, true};
  s.overlays.gimbal_rings.show = true;
  s.overlays.ui_panel = true;
  return s;
}

std::array<int, 3> pixel(const pixels::Rgba8Image& img, int x, int y) {
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x)) * 4;
  return {img.rgba[i], img.rgba[i + 1], img.rgba[i + 2]};
}

TEST(OffscreenPanel, DrawsTheSceneLeftAndThePanelRight) {
  platform::OffscreenRenderer off(platform::Backend::osmesa);
  const pixels::Rgba8Image img = app::render_with_panel(euler_scene(), off.renderer(), nullptr);
  if (const char* dump = std::getenv("ORIENTLAB_TEST_DUMP"))  // to look at it: a PNG path
    image::write_png(dump, img, "", image::Overwrite::yes);
  ASSERT_EQ(img.width, 1280);
  ASSERT_EQ(img.height, 720);
  // Count non-background pixels in a column band of the panel (its text and widgets) and check the
  // panel's own background (light grey, not the scene's white) fills its top-right corner.
  const auto corner = pixel(img, 1240, 5);
  EXPECT_LT(corner[0], 252);
  EXPECT_GT(corner[0], 230);
  int dark = 0;
  for (int y = 0; y < 720; ++y)
    for (int x = 830; x < 1270; ++x)
      if (pixel(img, x, y)[0] < 100) ++dark;
  EXPECT_GT(dark, 2000) << "the panel has text";
  // The 3D view is centred in the left part: the airplane covers its centre.
  const auto centre = pixel(img, (1280 - 470) / 2, 360);
  EXPECT_NE(centre, (std::array<int, 3>{255, 255, 255}));
}

TEST(OffscreenPanel, IsDeterministic) {
  platform::OffscreenRenderer off(platform::Backend::osmesa);
  const pixels::Rgba8Image a = app::render_with_panel(euler_scene(), off.renderer(), nullptr);
  const pixels::Rgba8Image b = app::render_with_panel(euler_scene(), off.renderer(), nullptr);
  EXPECT_EQ(a.rgba, b.rgba);
}

// A 1024 px projector at the largest UI scale Ctrl + allows in lecture mode (the drawer "fits"):
// no row of any slide's drawer reaches past it (the quaternion algebra's q rows, the integration
// toggles and the interpolation legend are the widest).
TEST(OffscreenPanel, NoSlidesPanelRowIsCutOffAtTheLargestFittingScale) {
  platform::OffscreenRenderer off(platform::Backend::osmesa);
  const float scale = app::kDrawerMaxFraction * 1024.0f / app::kPanelFitWidthAtScale1;
  ASSERT_GE(scale, 2.0f) << "a 1024 px projector allows at least 200 %";
  for (int slide = 1; slide <= 24; ++slide) {
    scene::Scene s;
    s.width = 1024;
    s.height = 768;
    s.overlays.ui_panel = true;
    s.lecture = scene::LectureStep{slide, 1.0, true, -1};  // the drawer open
    app::OffscreenWindowFrame frame(s, nullptr, scale);
    frame.advance();
    EXPECT_LE(frame.panel_overflow(), 0.5f) << "slide " << slide;
    EXPECT_GE(frame.panel_overflow(), 0.0f) << "slide " << slide << ": the panel was drawn";
  }
}

}  // namespace

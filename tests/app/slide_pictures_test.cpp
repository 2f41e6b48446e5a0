// "A picture of its own for every slide": each lecture step's 3D view (its tiles, without the
// captions, the band or the panel) rendered offscreen at one fixed tile size at the step's figure
// moment, and compared with every other step's. Two steps whose pictures differ in fewer than 0.5 %
// of their pixels show the same picture. The steps that still share one are listed below; a new
// pair fails, and so does a listed one that has become distinct (then it leaves the list).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "app/app.hpp"
#include "app/lecture/host.hpp"
#include "app/lecture/lecture.hpp"
#include "headless_gui.hpp"
#include "image/image.hpp"
#include "platform/offscreen_render.hpp"

namespace app::lecture {
namespace {

constexpr int kTileW = 240, kTileH = 180;

// The steps (1-based) that still show the same 3D picture as an earlier one: none.
const std::set<std::pair<int, int>> kStillTheSame = {};

// The step's tiles at its figure moment, each rendered at kTileW × kTileH (the band's height, which
// the caption sets, does not change the picture), one after another.
std::vector<std::vector<std::uint8_t>> pictures(platform::OffscreenRenderer& off) {
  HeadlessImGui gui;
  AppState st = make_state();
  std::vector<std::vector<std::uint8_t>> out;
  for (int i = 0; i < static_cast<int>(slides().size()); ++i) {
    go_to_slide(st, i);
    const int frames = std::max(2, static_cast<int>(std::ceil(slides()[static_cast<std::size_t>(i)].figure_s * 60.0)));
    for (int f = 0; f < frames; ++f) {  // (the window's order: animation, the views, the scene)
      st.time += st.dt;
      update_animation(st);
      gui.frame(st);
      sync_scene(st);
    }
    std::vector<std::uint8_t> px;
    for (Tile& t : view_tiles(st)) {
      t.frame.width = kTileW;
      t.frame.height = kTileH;
      const pixels::Rgba8Image img = off.render(t.frame);
      px.insert(px.end(), img.rgba.begin(), img.rgba.end());
      if (const char* dir = std::getenv("ORIENTLAB_TEST_DUMP_DIR"))  // to look at them: step_NN_tile_K.png
        image::write_png(std::string(dir) + "/step_" + std::to_string(i + 1) + "_" + std::to_string(px.size()) + ".png",
                         img, "", image::Overwrite::yes);
    }
    out.push_back(std::move(px));
  }
  return out;
}

// The share of pixels in which some channel differs by more than 24 of 255 (a different pose,
// trail or figure; not the anti-aliasing of one pixel's shift).
double differing(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  if (a.size() != b.size()) return 1.0;  // another number of tiles: another picture
  std::size_t n = 0;
  for (std::size_t p = 0; p + 3 < a.size(); p += 4)
    for (std::size_t c = 0; c < 3; ++c)
      if (std::abs(a[p + c] - b[p + c]) > 24) {
        ++n;
        break;
      }
  return static_cast<double>(n) / static_cast<double>(a.size() / 4);
}

TEST(SlidePictures, NoTwoLectureStepsShowTheSame3DPicture) {
  platform::OffscreenRenderer off(platform::Backend::osmesa);
  const auto pics = pictures(off);
  std::set<std::pair<int, int>> same;
  for (std::size_t a = 0; a < pics.size(); ++a)
    for (std::size_t b = a + 1; b < pics.size(); ++b)
      if (differing(pics[a], pics[b]) < 0.005) same.insert({static_cast<int>(a) + 1, static_cast<int>(b) + 1});
  for (const auto& [a, b] : same)
    EXPECT_TRUE(kStillTheSame.count({a, b}) > 0) << "steps " << a << " (" << slides()[static_cast<std::size_t>(a - 1)].title
                                                 << ") and " << b << " (" << slides()[static_cast<std::size_t>(b - 1)].title
                                                 << ") show the same 3D picture";
  for (const auto& [a, b] : kStillTheSame)
    EXPECT_TRUE(same.count({a, b}) > 0) << "steps " << a << " and " << b << " now differ: take them off the list";
}

}  // namespace
}  // namespace app::lecture

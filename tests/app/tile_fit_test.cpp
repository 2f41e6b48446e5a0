// The tiled lecture steps' pictures, as a projector shows them (1024×768, and 1280×720): each tile's
// picture (below its caption strip) rendered offscreen at its own size at the step's figure moment.
// The airplane spans at least 35 % of the picture's height (its screen box's longer side, from the
// hull of the mesh the renderer draws), and nothing drawn touches the picture's edge (a letter, a
// wingtip or a trail cut there would).
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <imgui.h>

#include "app/app.hpp"
#include "app/lecture/host.hpp"
#include "app/lecture/lecture.hpp"
#include "app/ui_style.hpp"
#include "headless_gui.hpp"
#include "platform/offscreen_render.hpp"

namespace app::lecture {
namespace {

constexpr double kLeastShare = 0.35;


// The pixels on the image's outermost rows and columns that are not the background: something cut.
int edge_pixels(const pixels::Rgba8Image& img, glm::vec4 bg) {
  const auto differs = [&](int x, int y) {
    const std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * img.width + x) * 4];
    for (int c = 0; c < 3; ++c)
      if (std::abs(p[c] - static_cast<int>(std::lround(bg[c] * 255.0f))) > 24) return true;
    return false;
  };
  int n = 0;  // (the outer two rows and columns: a line's anti-aliased end stops a pixel short)
  for (int k = 0; k < 2; ++k) {
    for (int x = 0; x < img.width; ++x) n += differs(x, k) + differs(x, img.height - 1 - k);
    for (int y = 2; y + 2 < img.height; ++y) n += differs(k, y) + differs(img.width - 1 - k, y);
  }
  return n;
}

struct Size {
  int w, h;
};

TEST(TileFit, EveryTiledStepsAirplaneIsLargeAndNothingIsCutAtItsTilesEdge) {
  platform::OffscreenRenderer off(platform::Backend::osmesa);
  for (const Size size : {Size{1024, 768}, Size{1280, 720}}) {
    HeadlessImGui gui(static_cast<float>(size.w), static_cast<float>(size.h));
    AppState st = projector_state(size.h);
    int fitted = 0, sized = 0;  // (tiles checked: a view that stopped fitting its tiles would check none)
    for (int i = 0; i < static_cast<int>(slides().size()); ++i) {
      go_to_slide(st, i);
      const Slide& s = slides()[static_cast<std::size_t>(i)];
      const int frames = std::max(2, static_cast<int>(std::ceil(s.figure_s * 60.0)));
      for (int f = 0; f < frames; ++f) {  // (the app's animation too: the gimbal demo, the spin)
        update_animation(st);
        window_frame(st, size.w, size.h);
      }
      const std::vector<Tile> tiles = view_tiles(st);
      for (std::size_t k = 0; k < tiles.size(); ++k) {
        const Tile& t = tiles[k];
        if (t.fit.empty()) continue;  // (the views that fit their tiles: the tiled ones)
        ++fitted;
        const std::string at = std::to_string(size.w) + "×" + std::to_string(size.h) + ", step " +
                               std::to_string(i + 1) + " (" + s.title + "), tile " + t.label;
        // (a matrix that is no rotation — matrix lerp's squash, a drifting matrix — is drawn at its
        // size: that is the step's point)
        if (std::abs(glm::determinant(t.frame.body) - 1.0) > 0.05) continue;
        ++sized;
        const PxRect body = body_rect(t.frame);
        const double span = std::max(body.x1 - body.x0, body.y1 - body.y0);
        EXPECT_GE(span, kLeastShare * t.frame.height) << at << ": the airplane spans " << span << " px of a "
                                                      << t.frame.height << " px picture";
        EXPECT_EQ(edge_pixels(off.render(t.frame), t.frame.background), 0) << at << ": something is cut at the edge";
      }
    }
    // Slides 4 and 12–23 are tiled, four tiles each (slide 24's table leaves one): most are rotations.
    EXPECT_GE(fitted, 40) << size.w << "×" << size.h << ": tiles with a fitted camera";
    EXPECT_GE(sized, 30) << size.w << "×" << size.h << ": tiles whose airplane size was checked";
  }
}

}  // namespace
}  // namespace app::lecture

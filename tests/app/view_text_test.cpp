// The lecture hall's text over the 3D view, from the layout's own measurements (ViewHost::
// view_texts, tile_captions), with the real fonts at the window's start-up UI scale, on a 1024×768
// projector, a 1280×720 window and 1920×1080: every text carrying a step's point is at least 24 px
// at 768 lines and 3 % of the window's height at the others, and no text covers another, an axis
// letter or the airplane (a tile's caption, a board beside Explore's tile).
#include <algorithm>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>
#include <imgui.h>

#include "app/app.hpp"
#include "app/lecture/host.hpp"
#include "app/lecture/lecture.hpp"
#include "app/ui_style.hpp"
#include "headless_gui.hpp"

namespace app::lecture {
namespace {

struct WindowSize {
  int w, h;
};
constexpr WindowSize kSizes[] = {{1024, 768}, {1280, 720}, {1920, 1080}};


std::string where(const PxRect& r) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.0f, %.0f)–(%.0f, %.0f)", r.x0, r.y0, r.x1, r.y1);
  return buf;
}

// The frames checked: the step's opening, then every half second of its first two and a half.
bool checked(int frame) { return frame == 2 || (frame > 0 && frame % 30 == 0); }

TEST(ViewText, EveryStepsTextIsLargeAndOverlapsNothingAtThreeWindowSizes) {
  for (const WindowSize size : kSizes) {
    HeadlessImGui gui(static_cast<float>(size.w), static_cast<float>(size.h));
    AppState st = make_state();
    st.ui_scale = default_ui_scale(size.h);
    st.fonts = build_fonts_and_style(st.ui_scale, false);
    // The rule itself, not the layout's constant: 24 px on the 768-line projector, 3 % of the height
    // at any size.
    const float least = size.h == 768 ? 24.0f : 0.03f * static_cast<float>(size.h);
    for (int i = 0; i < static_cast<int>(slides().size()); ++i) {
      go_to_slide(st, i);
      const std::string at = std::to_string(size.w) + "×" + std::to_string(size.h) + ", step " + std::to_string(i + 1) +
                             " (" + slides()[static_cast<std::size_t>(i)].title + ")";
      for (int f = 0; f <= 150; ++f) {
        window_frame(st, size.w, size.h);
        if (!checked(f)) continue;
        const ViewHost& h = host(st);
        ASSERT_EQ(st.layout.view_width, size.w) << at << ": lecture mode gives the view the whole width";
        ASSERT_FALSE(h.view_texts.empty()) << at;
        for (const ViewHost::ViewText& t : h.view_texts) {
          if (t.point) {
            EXPECT_GE(t.size, least - 0.01f) << at << ": '" << t.what << "' at " << t.size << " px";
          }
        }
        for (std::size_t a = 0; a < h.view_texts.size(); ++a)
          for (std::size_t b = a + 1; b < h.view_texts.size(); ++b)
            EXPECT_FALSE(h.view_texts[a].box.overlaps(h.view_texts[b].box))
                << at << ", frame " << f << ": '" << h.view_texts[a].what << "' " << where(h.view_texts[a].box)
                << " covers '" << h.view_texts[b].what << "' " << where(h.view_texts[b].box);
        // A tile without a caption (Explore's frame, a board beside it): no text on its airplane or
        // its letters.
        for (const Tile& t : view_tiles(st)) {
          if (!t.label.empty()) continue;
          const auto moved = [&](const PxRect& r) {
            const float x = static_cast<float>(t.x), y = static_cast<float>(t.y);
            return PxRect{x + std::max(r.x0, 0.0f), y + std::max(r.y0, 0.0f), x + std::min(r.x1, static_cast<float>(t.frame.width)),
                          y + std::min(r.y1, static_cast<float>(t.frame.height))};
          };
          const PxRect body = moved(body_rect(t.frame));
          for (const ViewHost::ViewText& v : h.view_texts) {
            EXPECT_FALSE(v.box.overlaps(body)) << at << ", frame " << f << ": '" << v.what << "' " << where(v.box)
                                               << " covers the airplane " << where(body);
            for (const PxRect& l : axis_label_rects(t.frame))
              EXPECT_FALSE(v.box.overlaps(moved(l))) << at << ", frame " << f << ": '" << v.what << "' " << where(v.box)
                                                     << " covers an axis letter " << where(moved(l));
          }
        }
        for (const ViewHost::TileCaption& c : h.tile_captions)
          for (const PxRect& box : c.boxes) {
            EXPECT_FALSE(box.overlaps(c.body)) << at << ", frame " << f << ": a tile's text " << where(box)
                                               << " covers the airplane " << where(c.body);
            for (const PxRect& l : c.labels)
              EXPECT_FALSE(box.overlaps(l)) << at << ", frame " << f << ": a tile's text " << where(box)
                                            << " covers an axis letter " << where(l);
          }
      }
    }
  }
}

// The drawer's slide selector shows each slide's whole name (it read "13/24 Quaternion Con" at
// 1024 px when it shared its row with the view's selector).
TEST(ViewText, TheDrawersSlideSelectorShowsTheWholeName) {
  for (const WindowSize size : kSizes) {
    HeadlessImGui gui(static_cast<float>(size.w), static_cast<float>(size.h));
    AppState st = make_state();
    st.ui_scale = default_ui_scale(size.h);
    st.fonts = build_fonts_and_style(st.ui_scale, false);
    st.drawer_open = true;
    for (int i = 0; i < static_cast<int>(slides().size()); ++i) {
      go_to_slide(st, i);
      window_frame(st, size.w, size.h);
      window_frame(st, size.w, size.h);
      const ViewHost::PanelView& p = host(st).panel_view;
      ASSERT_GT(p.slide_name_width, 0.0f) << "the drawer was drawn";
      EXPECT_LE(p.slide_name_width, p.slide_name_room)
          << size.w << "×" << size.h << ", step " << i + 1 << " (" << slides()[static_cast<std::size_t>(i)].title << ")";
    }
  }
}

}  // namespace
}  // namespace app::lecture

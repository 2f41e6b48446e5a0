// The lecture hall's text over the 3D view, from the layout's own measurements (ViewHost::
// view_texts, tile_captions), with the real fonts at the window's start-up UI scale, on a 1024×768
// projector, a 1280×720 window and 1920×1080: every text carrying a step's point is at least 24 px
// at 768 lines and 3 % of the window's height at the others, and no text covers another, an axis
// letter or the airplane (a tile's caption, a board beside Explore's tile).
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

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

// A tile's airplane and axis letters in window coordinates (the picture clips what grows out of it).
struct Obstacles {
  PxRect body;
  std::vector<PxRect> letters;
};
Obstacles obstacles(const Tile& t) {
  const float x = static_cast<float>(t.x), y = static_cast<float>(t.y);
  const float w = static_cast<float>(t.frame.width), h = static_cast<float>(t.frame.height);
  const auto moved = [&](const PxRect& r) {
    return PxRect{x + std::max(r.x0, 0.0f), y + std::max(r.y0, 0.0f), x + std::min(r.x1, w), y + std::min(r.y1, h)};
  };
  Obstacles o{moved(body_rect(t.frame)), {}};
  for (const PxRect& l : axis_label_rects(t.frame)) o.letters.push_back(moved(l));
  return o;
}

bool inside(const PxRect& r, float x0, float y0, float x1, float y1) {
  const float e = 0.5f;  // (half a pixel: a box's edge on the view's edge is not cut)
  return r.x0 >= x0 - e && r.y0 >= y0 - e && r.x1 <= x1 + e && r.y1 <= y1 + e;
}

// One frame's texts: each at least `least` (the key hints and the drawer's button too), inside the
// view, a tile's caption inside its tile, none over another, the airplane or a letter of any tile.
void check_texts(const AppState& st, float least, const std::string& at, bool lecture = true) {
  ASSERT_NE(host_if_any(st), nullptr) << at;
  const ViewHost& h = *host_if_any(st);
  const float vw = static_cast<float>(st.layout.view_width), vh = static_cast<float>(st.layout.fb_height);
  for (const ViewHost::ViewText& t : h.view_texts) {
    if (lecture || t.what == "hint bar") {  // (outside lecture mode the panel beside narrows the tiles)
      EXPECT_GE(t.size, least - 0.01f) << at << ": '" << t.what << "' at " << t.size << " px";
    }
    EXPECT_TRUE(inside(t.box, 0, 0, vw, vh)) << at << ": '" << t.what << "' " << where(t.box) << " is cut at the view's edge";
  }
  for (std::size_t a = 0; a < h.view_texts.size(); ++a)
    for (std::size_t b = a + 1; b < h.view_texts.size(); ++b)
      EXPECT_FALSE(h.view_texts[a].box.overlaps(h.view_texts[b].box))
          << at << ": '" << h.view_texts[a].what << "' " << where(h.view_texts[a].box) << " covers '"
          << h.view_texts[b].what << "' " << where(h.view_texts[b].box);
  const std::vector<Tile> tiles = view_tiles(st);
  for (const Tile& t : tiles) {
    const Obstacles o = obstacles(t);
    for (const ViewHost::ViewText& v : h.view_texts) {
      EXPECT_FALSE(v.box.overlaps(o.body)) << at << ": '" << v.what << "' " << where(v.box) << " covers the airplane "
                                           << where(o.body);
      for (const PxRect& l : o.letters)
        EXPECT_FALSE(v.box.overlaps(l)) << at << ": '" << v.what << "' " << where(v.box) << " covers an axis letter "
                                        << where(l);
    }
  }
  // A tile's caption sits in its strip above its picture, within the tile's width (draw_overlay
  // clips it to the tile: a box past the edge is cut text).
  for (std::size_t k = 0; k < h.tile_captions.size() && k < tiles.size(); ++k) {
    const Tile& t = tiles[k];
    const float x0 = static_cast<float>(t.x), x1 = x0 + static_cast<float>(t.frame.width);
    for (const PxRect& box : h.tile_captions[k].boxes)
      EXPECT_TRUE(inside(box, x0, 0, x1, static_cast<float>(t.y)))
          << at << ": tile " << k << "'s text " << where(box) << " is cut at its tile's edge (" << x0 << "–" << x1
          << ") or reaches into its picture (from " << t.y << ")";
  }
}

TEST(ViewText, EveryStepsTextIsLargeAndOverlapsNothingAtThreeWindowSizes) {
  for (const WindowSize size : kSizes) {
    HeadlessImGui gui(static_cast<float>(size.w), static_cast<float>(size.h));
    AppState st = projector_state(size.h);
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
        const auto drawn = [&](const char* what) {
          return std::any_of(h.view_texts.begin(), h.view_texts.end(), [&](const auto& t) { return t.what == what; });
        };
        ASSERT_TRUE(drawn("keys") && drawn("drawer button")) << at << ": the keys and the drawer's button are checked";
        check_texts(st, least, at + ", frame " + std::to_string(f));
      }
    }
  }
}

// Outside lecture mode (the panel beside the view), every view's hint bar at least the in-view
// text's size; it and the tiles' captions inside the view, over no airplane, letter or other text.
TEST(ViewText, EveryViewsHintBarIsLargeAndOverlapsNothingAtThreeWindowSizes) {
  for (const WindowSize size : kSizes) {
    HeadlessImGui gui(static_cast<float>(size.w), static_cast<float>(size.h));
    AppState st = projector_state(size.h);
    const float least = size.h == 768 ? 24.0f : 0.03f * static_cast<float>(size.h);
    for (const std::string& id : view_ids()) {
      ASSERT_TRUE(select_view(st, id));
      for (int f = 0; f < 3; ++f) window_frame(st, size.w, size.h);
      const ViewHost& h = host(st);
      ASSERT_FALSE(lecture_on(st));
      ASSERT_TRUE(std::any_of(h.view_texts.begin(), h.view_texts.end(), [](const auto& t) { return t.what == "hint bar"; }))
          << id << ": the hint bar was drawn";
      check_texts(st, least, std::to_string(size.w) + "×" + std::to_string(size.h) + ", view " + id, false);
    }
  }
}

// The drawer's slide selector shows each slide's whole name (it read "13/24 Quaternion Con" at
// 1024 px when it shared its row with the view's selector).
TEST(ViewText, TheDrawersSlideSelectorShowsTheWholeName) {
  for (const WindowSize size : kSizes) {
    HeadlessImGui gui(static_cast<float>(size.w), static_cast<float>(size.h));
    AppState st = projector_state(size.h);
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

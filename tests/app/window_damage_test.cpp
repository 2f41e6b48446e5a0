// Where the window must be drawn again (app/window_damage.hpp): ImGui draw data built by hand, no
// display and no GL. The window test partial_frames checks the pixels; these check the cells.
#include <gtest/gtest.h>

#include <imgui.h>

#include <vector>

#include "app/window_damage.hpp"

namespace {

using app::WindowDamage;
using render::PixelRect;

constexpr int kW = 320, kH = 192;  // 10 × 6 cells

// One draw list of triangles, each {x0, y0, x1, y1} (ImGui's display pixels, y down) as the two
// triangles of a rectangle, all in one command clipped to `clip`.
struct Ui {
  ImDrawList list{nullptr};
  ImDrawList* lists[1] = {&list};
  ImDrawData data;

  Ui(const std::vector<ImVec4>& rects, ImVec4 clip = ImVec4(0, 0, kW, kH), ImU32 col = IM_COL32(10, 20, 30, 255)) {
    ImDrawCmd cmd;
    cmd.ClipRect = clip;
    cmd.TextureId = reinterpret_cast<ImTextureID>(7);
    for (const ImVec4& r : rects) {
      const auto base = static_cast<ImDrawIdx>(list.VtxBuffer.Size);
      for (ImVec2 p : {ImVec2(r.x, r.y), ImVec2(r.z, r.y), ImVec2(r.z, r.w), ImVec2(r.x, r.w)})
        list.VtxBuffer.push_back(ImDrawVert{p, ImVec2(0.5f, 0.5f), col});
      for (int k : {0, 1, 2, 0, 2, 3}) list.IdxBuffer.push_back(static_cast<ImDrawIdx>(base + k));
      cmd.ElemCount += 6;
    }
    list.CmdBuffer.push_back(cmd);
    data.Valid = true;
    data.CmdLists = lists;
    data.CmdListsCount = 1;
    data.DisplayPos = ImVec2(0, 0);
    data.DisplaySize = ImVec2(kW, kH);
    data.FramebufferScale = ImVec2(1, 1);
  }
};

std::vector<PixelRect> frame(WindowDamage& d, const Ui& ui, PixelRect marked = {}) {
  d.begin(kW, kH);
  d.add_base({0, 0, kW, kH}, app::base_tag(1, {0, 0, kW, kH}));
  d.mark(marked);
  d.add_ui(ui.data);
  return d.finish();
}

long long area(const std::vector<PixelRect>& rects) {
  long long a = 0;
  for (const PixelRect& r : rects) a += r.area();
  return a;
}

bool covers(const std::vector<PixelRect>& rects, int x, int y) {
  for (const PixelRect& r : rects)
    if (x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1) return true;
  return false;
}

}  // namespace

TEST(WindowDamage, TheFirstFrameIsAllOfItThenAnUnchangedOneIsNothing) {
  WindowDamage d;
  const Ui ui({{40, 40, 100, 60}});
  EXPECT_EQ(frame(d, ui), (std::vector<PixelRect>{{0, 0, kW, kH}}));
  EXPECT_TRUE(frame(d, ui).empty());
  d.begin(kW + 32, kH);  // another size: all of it
  d.add_ui(ui.data);
  EXPECT_EQ(d.finish(), (std::vector<PixelRect>{{0, 0, kW + 32, kH}}));
}

TEST(WindowDamage, AMovedRectangleDamagesWhereItWasAndIsOnly) {
  WindowDamage d;
  frame(d, Ui({{40, 40, 60, 50}, {200, 150, 210, 160}}));
  const std::vector<PixelRect> r = frame(d, Ui({{40, 40, 60, 50}, {230, 150, 240, 160}}));
  // y down 150…160 is GL rows 32…42: cell row 1; x 200…210 and 230…240: cell columns 6 and 7.
  EXPECT_EQ(area(r), 2LL * 32 * 32);
  EXPECT_TRUE(covers(r, 205, 40) && covers(r, 235, 40));
  EXPECT_FALSE(covers(r, 50, kH - 45));  // the still one
}

TEST(WindowDamage, ColourClipAndOrderCount) {
  WindowDamage d;
  frame(d, Ui({{40, 40, 60, 50}}));
  EXPECT_FALSE(frame(d, Ui({{40, 40, 60, 50}}, ImVec4(0, 0, kW, kH), IM_COL32(10, 20, 31, 255))).empty());
  frame(d, Ui({{40, 40, 60, 50}}));
  EXPECT_FALSE(frame(d, Ui({{40, 40, 60, 50}}, ImVec4(0, 0, 50, kH))).empty()) << "clipped differently";
  frame(d, Ui({{40, 40, 60, 50}, {45, 42, 70, 48}}));
  EXPECT_FALSE(frame(d, Ui({{45, 42, 70, 48}, {40, 40, 60, 50}})).empty()) << "overlapping, drawn in the other order";
  // Clipped away entirely, a change is no change.
  frame(d, Ui({{40, 40, 60, 50}}, ImVec4(100, 0, kW, kH)));
  EXPECT_TRUE(frame(d, Ui({{41, 40, 60, 50}}, ImVec4(100, 0, kW, kH))).empty());
}

TEST(WindowDamage, MarkedPixelsAndAMovedBaseAreDamaged) {
  WindowDamage d;
  const Ui ui({});
  frame(d, ui);
  const std::vector<PixelRect> r = frame(d, ui, {70, 10, 75, 12});
  EXPECT_EQ(r, (std::vector<PixelRect>{{64, 0, 96, 32}}));
  // The panel's edge moving from x = 256 to 224: both regions' tags say where they are, so all
  // their cells are damaged (a moved panel is drawn again whole).
  auto with_panel = [&](int edge) {
    d.begin(kW, kH);
    d.add_base({0, 0, edge, kH}, app::base_tag(1, {0, 0, edge, kH}));
    d.add_base({edge, 0, kW, kH}, app::base_tag(3, {edge, 0, kW, kH}));
    return d.finish();
  };
  with_panel(256);
  EXPECT_TRUE(with_panel(256).empty());
  const std::vector<PixelRect> moved = with_panel(224);
  EXPECT_EQ(area(moved), static_cast<long long>(kW) * kH);
}

TEST(WindowDamage, ManyChangesBecomeAFewRectanglesApartThatHoldThemAll) {
  WindowDamage d;
  std::vector<ImVec4> dots, moved;
  for (int i = 0; i < 20; ++i) {
    const float x = 5.0f + 15.0f * static_cast<float>(i), y = 5.0f + 9.0f * static_cast<float>(i % 7);
    dots.push_back({x, y, x + 2, y + 2});
    moved.push_back({x + 1, y, x + 3, y + 2});
  }
  frame(d, Ui(dots));
  const std::vector<PixelRect> r = frame(d, Ui(moved));
  EXPECT_LE(r.size(), WindowDamage::kMaxRects);
  for (std::size_t i = 0; i < r.size(); ++i)
    for (std::size_t j = i + 1; j < r.size(); ++j) EXPECT_TRUE(render::intersect(r[i], r[j]).empty()) << i << " " << j;
  for (const ImVec4& m : moved) EXPECT_TRUE(covers(r, static_cast<int>(m.x), kH - 1 - static_cast<int>(m.y)));
}

TEST(WindowDamage, ClipAsDrawnTruncatesAsTheBackendDoes) {
  // glScissor((int)x0, (int)(H - y1), (int)(x1 - x0), (int)(y1 - y0)) with H = 100.
  EXPECT_EQ(app::clip_as_drawn(10.5f, 20.0f, 30.0f, 40.7f, 100), (PixelRect{10, 59, 29, 79}));
  EXPECT_TRUE(app::clip_as_drawn(10, 20, 10, 40, 100).empty());
}

TEST(WindowDamage, DrawDataClipDrawsEachCommandOncePerPartItReachesAndGivesThemBack) {
  // Two rectangles (y down): one at the bottom left, GL rows 172…191; one in the middle, rows 70…90.
  Ui ui({{0, 0, 10, 20}, {130, 102, 150, 122}}, ImVec4(0.0f, 0.0f, 200.5f, kH));
  const std::vector<PixelRect> parts = {{0, 160, 64, 192}, {128, 64, 160, 96}, {250, 0, 300, 10}, {64, 0, 96, 32}};
  {
    const app::DrawDataClip clip(ui.data, parts, kH);
    // The third part is beyond the command's scissor (x < 200); the fourth is reached by no triangle.
    ASSERT_EQ(ui.list.CmdBuffer.Size, 2);
    const ImDrawCmd& a = ui.list.CmdBuffer[0];
    const ImDrawCmd& b = ui.list.CmdBuffer[1];
    EXPECT_EQ(app::clip_as_drawn(a.ClipRect.x, a.ClipRect.y, a.ClipRect.z, a.ClipRect.w, kH), parts[0]);
    EXPECT_EQ(app::clip_as_drawn(b.ClipRect.x, b.ClipRect.y, b.ClipRect.z, b.ClipRect.w, kH), parts[1]);
    EXPECT_EQ(a.ElemCount, 6u);  // each part: its own rectangle's two triangles only
    EXPECT_EQ(b.ElemCount, 6u);
    EXPECT_EQ(ui.list.IdxBuffer[static_cast<int>(b.IdxOffset)], 4);  // the second rectangle's first vertex
  }
  ASSERT_EQ(ui.list.CmdBuffer.Size, 1);
  EXPECT_EQ(ui.list.CmdBuffer[0].ClipRect.z, 200.5f);
  EXPECT_EQ(ui.list.IdxBuffer.Size, 12);
}

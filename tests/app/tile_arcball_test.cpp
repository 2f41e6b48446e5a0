// The lecture hall, headless (no display, no GL): the hint bar lists the current view's own keys
// (from the tables that handle them), E enlarges a tile and back, a drag takes the ball of the
// tile it starts in, and a tile's caption stays off the airplane.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <imgui.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/app.hpp"
#include "app/lecture/host.hpp"
#include "app/lecture/lecture.hpp"
#include "headless_gui.hpp"

namespace app::lecture {
namespace {

bool has(const std::vector<std::string>& hints, const std::string& start) {
  return std::any_of(hints.begin(), hints.end(), [&](const std::string& h) { return h.rfind(start, 0) == 0; });
}

TEST(HintBar, ShowsTheCurrentViewsOwnKeysOnly) {
  HeadlessImGui gui;
  AppState st = make_state();
  gui.frame(st);
  auto hints = key_hints(st);
  for (const char* k : {"drag: turn", "1–4:", "G:", "R:", "V:", "S:", "Tab:"}) EXPECT_TRUE(has(hints, k)) << "explore: " << k;
  EXPECT_FALSE(has(hints, "E:")) << "one frame: nothing to enlarge";
  ASSERT_TRUE(select_view(st, "interpolation"));
  hints = key_hints(st);
  for (const char* k : {"Space:", "← →:", "Home:", "A / B:", "N:", "K:", "E:", "drag: turn key B"})
    EXPECT_TRUE(has(hints, k)) << "interpolation race: " << k;
  for (const char* k : {"1–4:", "G:", "R:", "M:", "Q:", "P "}) EXPECT_FALSE(has(hints, k)) << "interpolation race: " << k;
  EXPECT_FALSE(handle_key(st, GLFW_KEY_G, false)) << "G is not the race's: not consumed, and not shown";
  ASSERT_TRUE(select_view(st, "integration"));
  hints = key_hints(st);
  for (const char* k : {"Space:", "Home:", "M:", "Q:", "P / Shift+P:"}) EXPECT_TRUE(has(hints, k)) << "integration: " << k;
  for (const char* k : {"A / B:", "N:", "K:", "← →:", "1–4:", "drag: turn"}) EXPECT_FALSE(has(hints, k)) << "integration: " << k;
  // Every hint of every view names a key the view (or the host, or the app) handles: pressing
  // the keys a view binds is consumed by it.
  for (const char* id : {"interpolation", "integration", "quaternion", "comparison", "v-to-w", "explore"}) {
    ASSERT_TRUE(select_view(st, id));
    for (const KeyBinding& b : host(st).current()->bindings())
      for (const int k : b.keys) EXPECT_TRUE(host(st).current()->key(st, k, false)) << id << ": " << b.hint;
    ASSERT_TRUE(select_view(st, id));  // (a key may have changed the view's state)
  }
  // Lecture mode's band: the lecture's keys and the step's view's.
  go_to_slide(st, 17);  // LERP: the interpolation race
  hints = key_hints(st, HintSet::Band);
  for (const char* k : {"PgDn / PgUp:", "Esc: leave", "Space:", "K:"}) EXPECT_TRUE(has(hints, k)) << "band: " << k;
}

// The view's tiles after its first frame (the four of a race or of the quaternion algebra).
std::vector<Tile> first_tiles(HeadlessImGui& gui, AppState& st, const char* view) {
  EXPECT_TRUE(select_view(st, view));
  gui.frame(st);
  return view_tiles(st);
}

TEST(EnlargeATile, EShowsTheTileUnderTheMouseAloneAndBack) {
  HeadlessImGui gui;
  AppState st = make_state();
  const std::vector<Tile> four = first_tiles(gui, st, "interpolation");
  ASSERT_EQ(four.size(), 4u);
  ImGui::GetIO().MousePos = ImVec2(static_cast<float>(four[3].x + 10), static_cast<float>(four[3].y + 10));
  EXPECT_TRUE(handle_key(st, GLFW_KEY_E, false));
  const std::vector<Tile> one = view_tiles(st);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].label, four[3].label) << "the tile under the mouse";
  EXPECT_EQ(one[0].frame.width, st.layout.view_width);
  EXPECT_EQ(one[0].y + one[0].frame.height, tiles_height(st)) << "its picture down to the band, below its caption";
  EXPECT_TRUE(has(key_hints(st), "E: all tiles"));
  EXPECT_TRUE(handle_key(st, GLFW_KEY_E, false));
  EXPECT_EQ(view_tiles(st).size(), 4u) << "E again: all tiles";
  ImGui::GetIO().MousePos = ImVec2(-100, -100);  // not over a tile: the first
  EXPECT_TRUE(handle_key(st, GLFW_KEY_E, false));
  EXPECT_EQ(view_tiles(st)[0].label, four[0].label);
  ASSERT_TRUE(select_view(st, "integration"));
  EXPECT_EQ(view_tiles(st).size(), 4u) << "another view opens with all its tiles";
}

TEST(TileArcball, ADragTakesTheBallOfTheTileItStartsIn) {
  HeadlessImGui gui;
  AppState st = make_state();
  const std::vector<Tile> tiles = first_tiles(gui, st, "quaternion");
  ASSERT_EQ(tiles.size(), 4u);
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const Tile& t = tiles[i];
    const glm::dvec2 centre(t.x + t.frame.width / 2.0, t.y + t.frame.height / 2.0);
    const glm::dvec2 at = centre + glm::dvec2(5, -3);
    st.model.press(at, arcball_tile(st, at), false, st.time);
    EXPECT_EQ(st.model.ball_tile().index, static_cast<int>(i));
    EXPECT_NEAR(st.model.arcball().center().x, centre.x, 1e-9);
    EXPECT_NEAR(st.model.arcball().center().y, centre.y, 1e-9);
    EXPECT_NEAR(st.model.arcball().radius(), 0.42 * std::min(t.frame.width, t.frame.height), 1e-9);
    EXPECT_EQ(st.model.ball_tile().camera, t.frame.camera) << "the tile's own camera (the v' tile has its own)";
    st.model.release(st.time);
  }
  EXPECT_NE(tiles[3].frame.camera.yaw_deg, tiles[0].frame.camera.yaw_deg) << "the test covers a tile with its own camera";
}

TEST(TileCaptions, StayOffTheAirplaneAt1024) {
  HeadlessImGui gui;
  AppState st = make_state();
  st.layout.fb_width = 1024;
  st.layout.fb_height = 768;
  st.layout.view_width = 1024 - 460;
  ImGui::GetIO().DisplaySize = ImVec2(1024, 768);
  for (int slide : {13, 22, 23, 24}) {
    go_to_slide(st, slide - 1);
    for (int i = 0; i < 3; ++i) gui.frame(st);  // (the step settled: its layout from the frame before)
    for (const ViewHost::TileCaption& c : host(st).tile_captions)
      for (const PxRect& b : c.boxes) EXPECT_FALSE(b.overlaps(c.body)) << "slide " << slide;
  }
}

}  // namespace
}  // namespace app::lecture

// The Explore steps' figures, chosen by the slide list's typed Figure (not by a title): each one is
// drawn into the step's frame (its trails, ghosts or camera beyond the app's own frame), none
// outside lecture mode, and the boards' numbers are the slide's (q₁ + q₂, a·q, the criteria, a
// non-unit q scaling the body by ‖q‖² and Normalize).
#include <cmath>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "app/app.hpp"
#include "app/lecture/explore.hpp"
#include "app/lecture/host.hpp"
#include "app/lecture/lecture.hpp"
#include "headless_gui.hpp"
#include "orient/interpolate.hpp"
#include "orient/quat_matrix.hpp"

namespace app::lecture {
namespace {

// Every figure the enum names but none.
const std::set<Figure> kAllFigures = {Figure::basis,        Figure::axis_angle, Figure::vector_part, Figure::normalization,
                                      Figure::quarter_turn, Figure::criteria,   Figure::operations};

bool adds_something(const render::FrameDesc& with, const render::FrameDesc& plain) {
  return with.trails.size() > plain.trails.size() || with.ghosts.size() > plain.ghosts.size() ||
         with.body != plain.body || !(with.camera == plain.camera) || with.width != plain.width;
}

TEST(ExploreFigures, EachStepsTypedFigureIsDrawnInItsFrame) {
  HeadlessImGui gui;
  AppState st = make_state();
  std::set<Figure> used;
  for (int i = 0; i < static_cast<int>(slides().size()); ++i) {
    const Slide& s = slides()[static_cast<std::size_t>(i)];
    if (s.figure == Figure::none) continue;
    const std::string at = std::string("step ") + std::to_string(i + 1) + " (" + s.title + ")";
    EXPECT_STREQ(s.view, "explore") << at << ": only Explore draws a slide's figure";
    go_to_slide(st, i);
    gui.frame(st);
    sync_scene(st);
    EXPECT_EQ(slide_figure(st), s.figure) << at;
    const std::vector<Tile> tiles = view_tiles(st);
    ASSERT_EQ(tiles.size(), 1u) << at;
    render::FrameDesc plain = make_frame(st);
    plain.width = st.layout.view_width;
    plain.height = tiles[0].frame.height;
    EXPECT_TRUE(adds_something(tiles[0].frame, plain)) << at << ": its figure draws nothing";
    used.insert(s.figure);
  }
  EXPECT_EQ(used, kAllFigures) << "a figure no slide shows";
  stop_lecture(st);
  EXPECT_EQ(slide_figure(st), Figure::none) << "outside the lecture, Explore is the app's own frame";
}

int slide_of(Figure f) {
  for (int i = 0; i < static_cast<int>(slides().size()); ++i)
    if (slides()[static_cast<std::size_t>(i)].figure == f) return i;
  return -1;
}

TEST(ExploreFigures, OperationsShowsTheSumAndItsNormalizationHalfwayBetween) {
  HeadlessImGui gui;
  AppState st = make_state();
  go_to_slide(st, slide_of(Figure::operations));
  gui.frame(st);
  const Operations o = operations(st);
  EXPECT_NEAR(o.sum.w, o.q1.w + o.q2.w, 1e-15);
  EXPECT_NEAR(o.sum.z, o.q1.z + o.q2.z, 1e-15);
  EXPECT_NEAR(o.half.x, kOperationsScale * o.sum.x, 1e-15);
  EXPECT_GT(orient::norm(o.sum), 1.5) << "the sum of two unit quaternions is not one";
  // The normalized sum is the rotation halfway between: SLERP at ½.
  const orient::Quat<double> mid = orient::slerp(o.q1, o.q2, 0.5);
  EXPECT_NEAR(std::abs(orient::dot(mid, o.unit)), 1.0, 1e-12);
  // The airplane is drawn at it, q₁ and q₂ as ghosts.
  const render::FrameDesc f = view_tiles(st)[0].frame;
  const glm::dmat3 unit(orient::matrix_from_quat(o.unit));
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(f.body[c][r], unit[c][r], 1e-12);
  EXPECT_EQ(f.ghosts.size(), 2u);
  // A drag turns q₂: the sum and the airplane follow.
  st.rep.set_rotation(orient::quat_from_axis_angle(orient::AxisAngle<double>{{0, 1, 0}, 1.0}));
  EXPECT_NEAR(operations(st).sum.y, o.q1.y + operations(st).q2.y, 1e-15);
  EXPECT_GT(std::abs(operations(st).q2.y), 0.4);
}

TEST(ExploreFigures, ANonUnitQuaternionScalesTheBodyByItsNormSquaredAndNormalizeSnapsItBack) {
  HeadlessImGui gui;
  AppState st = make_state();
  go_to_slide(st, slide_of(Figure::normalization));
  gui.frame(st);
  const double n = orient::norm(st.rep.quat());
  EXPECT_GT(n, 1.2) << "the step opens with a non-unit q";
  const render::FrameDesc f = view_tiles(st)[0].frame;
  const glm::dmat3 unit(orient::matrix_from_quat(st.rep.rotation()));
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(f.body[c][r], n * n * unit[c][r], 1e-12) << "q v q* = ‖q‖² R(q̂) v";
  bool button = false;
  for (const ViewHost::ViewText& t : host(st).view_texts) button = button || t.what == "normalize button";
  EXPECT_TRUE(button);
  normalize_stored_quaternion(st);
  EXPECT_NEAR(orient::norm(st.rep.quat()), 1.0, 1e-15);
  const render::FrameDesc g = view_tiles(st)[0].frame;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(glm::length(g.body[c]), 1.0, 1e-12) << "normalized: the airplane's own size";
}

TEST(ExploreFigures, TheQuaternionTableIsHamiltons) {
  // Row × column, as Hamilton wrote it: i² = j² = k² = ijk = −1, ij = k = −ji, jk = i = −kj, ki = j = −ik.
  const char* expected[4][4] = {{"1", "i", "j", "k"}, {"i", "−1", "k", "−j"}, {"j", "−k", "−1", "i"}, {"k", "j", "−i", "−1"}};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(basis_product(r, c), expected[r][c]) << "row " << r << ", column " << c;
}

TEST(ExploreFigures, BoardStepsDrawTheirRowsRightOfTheAirplane) {
  for (const Figure f : {Figure::criteria, Figure::vector_part, Figure::operations, Figure::normalization}) {
    HeadlessImGui gui;
    AppState st = make_state();
    go_to_slide(st, slide_of(f));
    gui.frame(st);
    gui.frame(st);
    const ViewHost& h = host(st);
    const std::vector<Tile> tiles = view_tiles(st);
    const float right = static_cast<float>(tiles[0].frame.width);
    int rows = 0;
    for (const ViewHost::ViewText& t : h.view_texts)
      if (t.box.y1 <= static_cast<float>(tiles_height(st)) && t.what != "drawer button") {
        EXPECT_GE(t.box.x0, right) << "'" << t.what << "' over the airplane's tile";
        EXPECT_LE(t.box.x1, static_cast<float>(st.layout.view_width)) << "'" << t.what << "' past the view";
        ++rows;
      }
    EXPECT_GE(rows, 6) << "the board's rows";
  }
}

}  // namespace
}  // namespace app::lecture

namespace app::lecture {
namespace {

// Example (90° about z): the quarter turn played from the start's ghost — the nose along world x
// when the step opens, halfway (45°) after a second, along world y at the end of the turn and held
// there, the nose's path drawn from x to y; q(φ) live in the tile's caption. A drag shows q itself.
TEST(ExploreFigures, TheQuarterTurnIsPlayedFromTheStartsGhostToTheNoseAlongY) {
  HeadlessImGui gui;
  AppState st = make_state();
  const int i = slide_of(Figure::quarter_turn);
  ASSERT_GE(i, 0);
  go_to_slide(st, i);
  const auto nose_at = [&](double seconds) {
    st.time = host(st).lecture.opened_at + seconds;
    const Tile t = view_tiles(st)[0];
    EXPECT_FALSE(t.frame.ghosts.empty()) << "the start's ghost";
    return glm::dvec3(t.frame.body * glm::dvec3(1, 0, 0));
  };
  EXPECT_LT(glm::length(nose_at(0.0) - glm::dvec3(1, 0, 0)), 1e-9) << "from the start";
  const glm::dvec3 half = nose_at(1.0);
  EXPECT_NEAR(std::atan2(half.y, half.x) * 180.0 / 3.14159265358979323846, 45.0, 1e-6) << "at constant speed";
  EXPECT_LT(glm::length(nose_at(2.0) - glm::dvec3(0, 1, 0)), 1e-9) << "the nose along world y";
  EXPECT_LT(glm::length(nose_at(3.0) - glm::dvec3(0, 1, 0)), 1e-9) << "held at the end";
  const Tile t = view_tiles(st)[0];
  EXPECT_NE(t.note.find("(√2/2,\u00a00,\u00a00,\u00a0√2/2)"), std::string::npos) << t.note;
  const std::vector<glm::dvec3>& path = t.frame.trails.front().points;
  EXPECT_LT(glm::length(glm::normalize(path.front()) - glm::dvec3(1, 0, 0)), 1e-9);
  EXPECT_LT(glm::length(glm::normalize(path.back()) - glm::dvec3(0, 1, 0)), 1e-9);
  EXPECT_GT(t.frame.camera.pitch_deg, 60.0) << "looking down z: the x-to-y move is not foreshortened";
}

}  // namespace
}  // namespace app::lecture

// The lecture views' logic without a display: what each view claims to show is what
// its numbers say — SLERP's angular speed is flat, NLERP's is not, matrix lerp squashes, −q goes
// the long way; the unnormalized matrix drifts more and more, the Euler integrator breaks near the
// lock; lecture mode steps through every slide, panel and captions drawn in a headless ImGui frame.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>
#include <nlohmann/json.hpp>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app/app.hpp"
#include "app/lecture/comparison.hpp"
#include "app/lecture/host.hpp"
#include "app/lecture/integration.hpp"
#include "app/lecture/integration_model.hpp"
#include "app/lecture/interpolation.hpp"
#include "app/lecture/interpolation_model.hpp"
#include "app/lecture/lecture.hpp"
#include "app/lecture/negation.hpp"
#include "app/lecture/plot.hpp"
#include "app/lecture/quaternion.hpp"
#include "app/lecture/rotation_between.hpp"
#include <glm/gtc/matrix_transform.hpp>

#include "orient/axis_angle.hpp"
#include "orient/convert.hpp"
#include "orient/euler.hpp"
#include "orient/integrate.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"
#include "render/mesh.hpp"
#include "headless_gui.hpp"

namespace app::lecture {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

InterpolationKeys preset_keys(int i) {
  InterpolationKeys k;
  k.a = key_presets()[static_cast<std::size_t>(i)].a;
  k.b = key_presets()[static_cast<std::size_t>(i)].b;
  return k;
}

TEST(InterpolationModel, SlerpSpeedIsFlatWithinOnePercentNlerpIsNot) {
  for (int preset : {0, 2}) {
    const InterpolationKeys k = preset_keys(preset);
    const SpeedCurve slerp = speed_curve(Method::Slerp, k);
    const SpeedCurve nlerp = speed_curve(Method::Nlerp, k);
    EXPECT_LT(slerp.max_deviation, 0.01) << "preset " << preset;
    EXPECT_LT(slerp.ratio, 1.01);
    EXPECT_GT(nlerp.max_deviation, 0.01) << "preset " << preset;
    EXPECT_GT(nlerp.ratio, 1.2);
    // NLERP is faster in the middle than at the ends (slide "Quaternion Interpolations").
    EXPECT_GT(nlerp.deg_per_t[50], nlerp.deg_per_t[0] * 1.2f);
    // Both cover the same arc: mean speed = the angle between the keys.
    EXPECT_NEAR(slerp.mean, orient::angle_between(k.a, k.b) / kDeg, 0.5);
  }
}

TEST(InterpolationModel, MatrixLerpSquashesTheBody) {
  const InterpolationKeys k = preset_keys(2);  // pitch −65° → +65° (slide 17)
  const Squash mid = squash_at(Method::MatrixLerp, k, 0.5);
  EXPECT_LT(mid.det, 0.2);
  EXPECT_GT(mid.orthonormality_error, 0.5);
  // A squashed airplane, not a sliver: at t = ½ the body is the level airplane (the rotations'
  // midpoint) with the fuselage (x) and fin (z) shortened to cos 65° and the wings (y) untouched.
  const glm::dmat3 b = glm::dmat3(body_at(Method::MatrixLerp, k, 0.5));
  EXPECT_NEAR(glm::length(b[0]), std::cos(65 * kDeg), 1e-12) << "fuselage";
  EXPECT_NEAR(glm::length(b[1]), 1.0, 1e-12) << "wings";
  EXPECT_NEAR(glm::length(b[2]), std::cos(65 * kDeg), 1e-12) << "fin";
  EXPECT_GT(std::min(glm::length(b[0]), glm::length(b[2])), 0.3) << "every axis still readable";
  const glm::dmat3 slerp = glm::dmat3(body_at(Method::Slerp, k, 0.5));
  for (int c = 0; c < 3; ++c)
    EXPECT_GT(glm::dot(glm::normalize(b[c]), slerp[c]), 1 - 1e-12) << "the same pose as SLERP's, column " << c;
  const Squash end = squash_at(Method::MatrixLerp, k, 1.0);
  EXPECT_NEAR(end.det, 1.0, 1e-12);
  EXPECT_LT(end.orthonormality_error, 1e-12);
  for (Method m : {Method::EulerLerp, Method::Nlerp, Method::Slerp})
    EXPECT_NEAR(squash_at(m, k, 0.5).det, 1.0, 1e-9) << method_name(m);
}

TEST(InterpolationModel, NegatedKeyTakesTheLongWayRound) {
  InterpolationKeys k = preset_keys(1);  // 90° about z
  EXPECT_NEAR(arc_angle(k) / kDeg, 90.0, 1e-9);
  k.shortest = false;
  EXPECT_NEAR(arc_angle(k) / kDeg, 270.0, 1e-9);
  // Halfway along the long way: 135° the other way round (about −z), i.e. 135° from A.
  const orient::Quat<double> mid = rotation_at(Method::Slerp, k, 0.5);
  EXPECT_NEAR(orient::angle_between(k.a, mid) / kDeg, 135.0, 1e-6);
  const glm::dvec3 nose = glm::dmat3(body_at(Method::Slerp, k, 0.5)) * glm::dvec3(1, 0, 0);
  EXPECT_LT(nose.y, -0.5) << "turned clockwise seen from above (about −z)";
  // Still the same rotation at the end.
  EXPECT_NEAR(orient::angle_between(rotation_at(Method::Slerp, k, 1.0), k.b), 0.0, 1e-9);
  // Matrix and Euler lerp do not care about the quaternion's sign.
  EXPECT_NEAR(squash_at(Method::MatrixLerp, k, 0.5).det, squash_at(Method::MatrixLerp, preset_keys(1), 0.5).det, 1e-12);
}

// The SLERP slide's plane of q_A and q_B: the keys on the unit circle θ = arccos(q_A·q_B) apart,
// SLERP's equal-t points equal angles apart on it, LERP's equal steps along the chord, and NLERP's
// (those pushed out onto the circle) closer together at the ends than in the middle; the points are
// the quaternions the race draws (their 4D angle from q_A is their angle in the plane).
TEST(InterpolationModel, ThePlaneOfTheKeysHasSlerpEvenOnTheArcAndNlerpBunchedAtTheEnds) {
  for (const bool shortest : {true, false}) {
    InterpolationKeys k = preset_keys(0);
    k.shortest = shortest;
    const ArcPlane a = arc_plane(k, 0.3);
    ASSERT_EQ(a.slerp.size(), 11u);
    EXPECT_NEAR(a.theta, arc_angle(k) / 2.0, 1e-12) << "half the rotation's angle";
    EXPECT_LT(glm::length(a.slerp.front() - glm::dvec2(1, 0)), 1e-12);
    EXPECT_LT(glm::length(a.slerp.back() - glm::dvec2(std::cos(a.theta), std::sin(a.theta))), 1e-12);
    const auto angle = [](glm::dvec2 p) { return std::atan2(p.y, p.x); };
    for (std::size_t i = 0; i < 11; ++i) {
      const double t = static_cast<double>(i) / 10.0;
      EXPECT_NEAR(glm::length(a.slerp[i]), 1.0, 1e-12);
      EXPECT_NEAR(angle(a.slerp[i]), t * a.theta, 1e-9) << "SLERP at t = " << t;
      EXPECT_NEAR(glm::length(a.nlerp[i]), 1.0, 1e-12);
      EXPECT_NEAR(angle(a.nlerp[i]), std::acos(std::clamp(orient::dot(k.a, rotation_at(Method::Nlerp, k, t)), -1.0, 1.0)), 1e-7)
          << "NLERP at t = " << t;
      EXPECT_LT(glm::length(a.lerp[i] - ((1 - t) * a.lerp.front() + t * a.lerp.back())), 1e-12) << "on the chord";
    }
    const double end_step = angle(a.nlerp[1]) - angle(a.nlerp[0]), mid_step = angle(a.nlerp[6]) - angle(a.nlerp[5]);
    EXPECT_LT(end_step, 0.9 * a.theta / 10.0) << "NLERP's first step shorter than SLERP's";
    EXPECT_GT(mid_step, 1.1 * end_step) << "and its middle ones longer";
    EXPECT_NEAR(angle(a.slerp_now), 0.3 * a.theta, 1e-9);
  }
}

TEST(InterpolationModel, EulerLerpGoesTheLongWayWhenYawWraps) {
  const InterpolationKeys k = preset_keys(3);  // yaw 170° → −170°
  const orient::Quat<double> euler_mid = rotation_at(Method::EulerLerp, k, 0.5);
  const orient::Quat<double> slerp_mid = rotation_at(Method::Slerp, k, 0.5);
  EXPECT_GT(orient::angle_between(euler_mid, slerp_mid) / kDeg, 150.0);
  EXPECT_GT(speed_curve(Method::EulerLerp, k).mean, 10.0 * speed_curve(Method::Slerp, k).mean);
}

TEST(InterpolationModel, NosePathEndsAtTheBodysNose) {
  const InterpolationKeys k = preset_keys(0);
  const auto p = nose_path(Method::Slerp, k, 0.37, 50, {1, 0, 0});
  ASSERT_GE(p.size(), 2u);
  const glm::dvec3 want = glm::dmat3(body_at(Method::Slerp, k, 0.37)) * glm::dvec3(1, 0, 0);
  EXPECT_LT(glm::length(p.back() - want), 1e-12);
  for (const auto& q : nose_path(Method::Nlerp, k, 1.0, 50, {1, 0, 0})) EXPECT_NEAR(glm::length(q), 1.0, 1e-12);
}

TEST(IntegrationModel, UnnormalizedMatrixDriftGrowsRenormalizedDoesNot) {
  IntegrationRace raw;
  raw.h = 0.05;
  raw.reset();
  double last = 0;
  for (int k = 0; k < 5; ++k) {
    raw.step(100);
    EXPECT_GT(raw.last().matrix_drift, last * 1.2) << "after " << raw.steps() << " steps";
    last = raw.last().matrix_drift;
  }
  EXPECT_GT(last, 0.5) << "visibly sheared";
  EXPECT_GT(raw.last().quat_drift, 1e-3);
  IntegrationRace fixed;
  fixed.h = 0.05;
  fixed.reorthonormalize = fixed.normalize = true;
  fixed.reset();
  fixed.step(500);
  EXPECT_LT(fixed.last().matrix_drift, 1e-12);
  EXPECT_LT(fixed.last().quat_drift, 1e-14);
  // Renormalizing fixes the drift, not the first-order error (both stay close to each other).
  EXPECT_LT(fixed.last().quat_error, 5.0);
}

TEST(IntegrationModel, EulerIntegratorBreaksPastTheSingularity) {
  const OmegaPreset& p = omega_presets()[2];
  IntegrationRace race;
  race.omega = p.omega;
  race.h = p.h;
  race.normalize = true;
  race.reset();
  race.step(static_cast<int>(3.0 / p.h));  // 3 s: the path passes the lock at t ≈ π/2
  EXPECT_LT(race.closest_lock_deg(), 1.0);
  EXPECT_GT(race.max_euler_error_deg(), 4.0);
  EXPECT_GT(race.last().euler_error, 50.0 * race.last().quat_error);
  // Far from the lock (the first second) the Euler integrator is as good as the others.
  IntegrationRace early;
  early.omega = p.omega;
  early.h = p.h;
  early.reset();
  early.step(static_cast<int>(1.0 / p.h));
  EXPECT_LT(early.last().euler_error, 0.2);
}

// More than two keys: SQUAD passes through every key with a continuous angular velocity;
// piecewise SLERP passes through them too, but its ω jumps at each interior key.
TEST(InterpolationModel, SquadThroughMoreKeysIsC1PiecewiseSlerpIsNot) {
  for (const ChainPreset& p : chain_presets()) {
    const std::size_t n = p.keys.size();
    ASSERT_GE(n, 4u) << p.name;
    for (std::size_t k = 0; k < n; ++k)
      for (SplineMethod m : kSplineMethods)
        EXPECT_LT(orient::angle_between(spline_at(m, p.keys, static_cast<double>(k) / (n - 1)), p.keys[k]), 1e-12)
            << p.name << " key " << k << " " << spline_name(m);
    const std::vector<double> sq = velocity_jumps(SplineMethod::Squad, p.keys);
    const std::vector<double> sl = velocity_jumps(SplineMethod::PiecewiseSlerp, p.keys);
    ASSERT_EQ(sq.size(), n - 2);
    for (double j : sq) EXPECT_LT(j, 1e-3) << p.name;
    const bool one_axis = std::string(p.name).find("one axis") != std::string::npos;
    for (double j : sl) {
      if (one_axis) EXPECT_LT(j, 1e-3) << "evenly spaced about one axis: SLERP is already smooth";
      else EXPECT_GT(j, 0.1) << p.name;
    }
    // The speed curve shows it: piecewise SLERP is flat on each segment and steps at the keys.
    const SpeedCurve c = spline_speed_curve(SplineMethod::PiecewiseSlerp, p.keys, 200);
    const double seg0 = c.deg_per_t[10], seg0b = c.deg_per_t[35];
    EXPECT_NEAR(seg0, seg0b, 1e-3 * seg0) << "constant within a segment";
  }
  // The 4-keys-on-one-axis preset: SQUAD = SLERP there (a uniform turn).
  const ChainPreset& even = chain_presets()[2];
  for (double t : {0.1, 0.5, 0.8})
    EXPECT_LT(orient::angle_between(spline_at(SplineMethod::Squad, even.keys, t), spline_at(SplineMethod::PiecewiseSlerp, even.keys, t)), 1e-12);
}

// A time-varying ω: the exact ghost is the closed form, not a stepped approximation,
// and every integrator is fed the same ω(tₙ) — the race equals orient's integrators run on it.
TEST(IntegrationModel, TimeVaryingOmegaHasAnExactReferenceAndFeedsAllThree) {
  for (int preset : {4, 5}) {
    const OmegaPreset& p = omega_presets()[static_cast<std::size_t>(preset)];
    IntegrationRace race;
    race.omega = p.omega;
    race.h = p.h;
    race.wobble = p.wobble;
    race.period = p.period;
    race.precession = p.precession;
    race.reset();
    ASSERT_TRUE(race.time_varying()) << p.name;
    const int n = static_cast<int>(std::lround(5.0 / p.h));  // not a whole period: ω(T) ≠ ω(0)
    for (int k = 0; k < n; k += 10) race.step(10);
    const double t = race.time();
    const orient::PrecessingSpin<double> spin = race.profile();
    // ω really varies, and the exact answer is its closed form, not exp(ω₀ t).
    EXPECT_GT(glm::length(glm::dvec3(spin(0.0)) - glm::dvec3(spin(1.0))), 0.2) << p.name;
    EXPECT_LT(orient::angle_between(race.exact(), spin.flow(t)), 1e-12) << p.name;
    EXPECT_GT(orient::angle_between(race.exact(), orient::exact_rotation(orient::Vec3<double>(race.omega), t)) / kDeg, 5.0);
    // Each integrator matches orient's run on the same ω(t) with the same steps.
    const orient::IntegrationSettings s{p.h, static_cast<int>(race.steps()), orient::Frame::World, false};
    EXPECT_LT(orient::angle_between(orient::normalized(race.quat()), orient::integrate_quat(spin, s).orientation), 1e-12);
    const double qd = orient::integrate_quat(spin, s).drift, md = orient::integrate_matrix(spin, s).drift;
    EXPECT_GT(qd, 1e-4);  // unnormalized: both drift (the figures are floats: compare relatively)
    EXPECT_NEAR(race.last().quat_drift, qd, 1e-6 * qd);
    EXPECT_NEAR(race.last().matrix_drift, md, 1e-6 * md);
    const orient::Euler<double> e0{race.seq, orient::Vec3<double>(0.0)};
    EXPECT_LT(orient::angle_between(orient::quat_from_euler(race.euler()), orient::integrate_euler(spin, s, e0).orientation), 1e-9);
    // The error figures are against that exact answer: first order, halving h about halves them.
    IntegrationRace fine = race;
    fine.h = p.h / 2;
    fine.normalize = race.normalize = true;
    race.reset();
    fine.reset();
    race.step(n);
    fine.step(2 * n);
    EXPECT_NEAR(race.last().quat_error / fine.last().quat_error, 2.0, 0.3) << p.name;
  }
}

// Editing ω(t) while it runs: the exact answer carries on from where it is (no jump), as the new
// ω(t)'s solution through that point.
TEST(IntegrationModel, EditingOmegaWhileRunningKeepsTheExactAnswerContinuous) {
  IntegrationRace race;
  race.reset();
  race.step(100);
  const orient::Quat<double> before = race.exact();
  const double t0 = race.time();
  race.wobble = 1.5;
  race.precession = glm::dvec3(0.5, 0.0, 0.0);
  race.step(1);
  EXPECT_LT(orient::angle_between(before, race.exact()), 3.0 * glm::length(race.omega_now()) * race.h);
  race.step(99);
  EXPECT_LT(orient::angle_between(race.exact(), race.profile().exact(race.time(), t0, before)), 1e-12);
}

TEST(LectureMode, StepsThroughEverySlideWithPageDown) {
  HeadlessImGui gui;
  AppState st = make_state();
  const int n = static_cast<int>(slides().size());
  ASSERT_GE(n, 12);
  EXPECT_TRUE(handle_key(st, GLFW_KEY_PAGE_DOWN, false));  // starts the lecture at slide 1
  for (int i = 0; i < n; ++i) {
    const ViewHost& h = host(st);
    ASSERT_TRUE(h.lecture.on);
    ASSERT_EQ(h.lecture.slide, i);
    const Slide& s = slides()[static_cast<std::size_t>(i)];
    EXPECT_STREQ(h.current()->id(), s.view) << s.title;
    for (int f = 0; f < 3; ++f) gui.frame(st);
    const View* v = h.current();
    const auto tiles = v->tiles(st, 810, 720);
    ASSERT_FALSE(tiles.empty()) << s.title;
    for (const Tile& t : tiles) {
      EXPECT_GT(t.frame.width, 100);
      EXPECT_LE(t.x + t.frame.width, 810);
      EXPECT_LE(t.y + t.frame.height, 720);
      // Explore is the app's own frame (no caption but the Example's live q(φ)); every other view labels its tiles.
      EXPECT_EQ(t.label.empty(), std::string(v->id()) == "explore" && s.figure != Figure::quarter_turn) << s.title;
    }
    nlohmann::json j;
    state(st, j);
    EXPECT_EQ(j["lecture"]["slide"], i + 1);
    handle_key(st, GLFW_KEY_PAGE_DOWN, false);
  }
  EXPECT_EQ(host(st).lecture.slide, n - 1) << "PageDown stops at the last slide";
  handle_key(st, GLFW_KEY_PAGE_UP, false);
  EXPECT_EQ(host(st).lecture.slide, n - 2);
  handle_key(st, GLFW_KEY_ESCAPE, false);
  EXPECT_FALSE(host(st).lecture.on);
  EXPECT_STREQ(host(st).current()->id(), "explore");
}

// V chooses another view by hand: out of lecture mode, or the caption band would go on describing
// the slide left (slide 17's "NOT a rotation" over the integration race); PageDown comes back.
TEST(LectureMode, VLeavesLectureModeAndPageDownComesBack) {
  HeadlessImGui gui;
  AppState st = make_state();
  go_to_slide(st, 16);
  gui.frame(st);
  ASSERT_TRUE(host(st).lecture.on);
  const std::string at = host(st).current()->id();
  EXPECT_TRUE(handle_key(st, GLFW_KEY_V, false));
  EXPECT_STRNE(host(st).current()->id(), at.c_str());
  EXPECT_FALSE(host(st).lecture.on);
  EXPECT_FALSE(current_step(st).has_value());  // no caption band: no step
  gui.frame(st);
  handle_key(st, GLFW_KEY_PAGE_DOWN, false);
  EXPECT_TRUE(host(st).lecture.on);
  EXPECT_EQ(host(st).lecture.slide, 16);
}

TEST(LectureMode, TheCaptionBandIsReservedBelowTheTilesAndWrapsOnANarrowView) {
  HeadlessImGui gui;
  AppState st = make_state();
  gui.frame(st);
  EXPECT_EQ(caption_band_pixels(st), 0) << "no band outside lecture mode";
  go_to_slide(st, 4);  // the gimbal-lock step: the longest claim
  gui.frame(st);
  const int band = caption_band_pixels(st);
  EXPECT_GT(band, 40);
  EXPECT_LT(band, 720 / 3);
  for (int i = 0; i < static_cast<int>(slides().size()); ++i) {
    go_to_slide(st, i);
    int bottom = 0;
    for (const Tile& t : view_tiles(st)) bottom = std::max(bottom, t.y + t.frame.height);
    EXPECT_EQ(bottom, 720 - caption_band_pixels(st)) << "the tiles end where the band starts: " << slides()[i].title;
  }
  // Explore's arcball is centred on the frame drawn above the band, where the airplane is.
  go_to_slide(st, 2);
  update_layout(st, 1280, 720, 1280, 720);
  ASSERT_GT(caption_band_pixels(st), 0);
  EXPECT_DOUBLE_EQ(st.arcball.center().y, (720 - caption_band_pixels(st)) / 2.0);
  EXPECT_DOUBLE_EQ(st.arcball.center().x, st.layout.view_width / 2.0);
  // A narrow view wraps the caption onto more lines: the band grows, the tiles shrink.
  st.layout.view_width = 810;
  go_to_slide(st, 4);
  st.layout.view_width = 330;
  EXPECT_GT(caption_band_pixels(st), band);
  // Without the panel (Tab) the key help line goes: the band is smaller.
  st.layout.view_width = 810;
  st.show_ui = false;
  EXPECT_LT(caption_band_pixels(st), band);
  stop_lecture(st);
  EXPECT_EQ(caption_band_pixels(st), 0);
}

TEST(LectureMode, VToWMapsTheMouseIntoTheTileAboveTheCaption) {
  HeadlessImGui gui;
  AppState st = make_state();
  go_to_slide(st, 6);  // "the rotation taking v to w"
  ASSERT_STREQ(host(st).current()->id(), "v-to-w");
  gui.frame(st);
  const auto& v = static_cast<const RotationBetweenView&>(*host(st).current());
  const auto tiles = view_tiles(st);
  ASSERT_EQ(tiles.size(), 1u);
  ASSERT_GT(caption_band_pixels(st), 0);
  EXPECT_EQ(v.projection(st).height, tiles[0].frame.height) << "a drag maps into the tile that is drawn";
  EXPECT_EQ(v.projection(st).width, tiles[0].frame.width);
}

TEST(Views, OneRegistryExploreFirstIdsUnique) {
  AppState st = make_state();
  const ViewHost& h = host(st);
  ASSERT_GE(h.views.size(), 6u);
  EXPECT_STREQ(h.current()->id(), "explore") << "the app opens in the first view";
  const auto ids = view_ids();
  ASSERT_EQ(ids.size(), h.views.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    EXPECT_EQ(ids[i], h.views[i]->id());
    EXPECT_EQ(h.find(ids[i]), static_cast<int>(i));
    for (std::size_t k = i + 1; k < ids.size(); ++k) EXPECT_NE(ids[i], ids[k]);
  }
  // Explore's one tile is the app's own frame at the view's size: grid and world axes on.
  const auto tiles = h.current()->tiles(st, 810, 720);
  ASSERT_EQ(tiles.size(), 1u);
  EXPECT_EQ(tiles[0].frame.width, 810);
  EXPECT_EQ(tiles[0].frame.height, 720);
  EXPECT_EQ(tiles[0].frame.grid, st.scene.overlays.grid);
  // Every slide names a registered view.
  for (const Slide& s : slides()) EXPECT_GE(h.find(s.view), 0) << s.title;
}

// The mouse in the headless frame: moved there, pressed, released, a frame each (as ImGui sees a click).
void click(HeadlessImGui& gui, AppState& st, ImVec2 at) {
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = at;
  gui.frame(st);
  io.MouseDown[0] = true;
  gui.frame(st);
  io.MouseDown[0] = false;
  gui.frame(st);
}

void wheel(HeadlessImGui& gui, AppState& st, ImVec2 at, float notches) {
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = at;
  io.MouseWheel = notches;
  gui.frame(st);
  io.MouseWheel = 0;
}

// Where the panel's slide list sits: the right half of the panel's first row, beside the view list
// (host.cpp's draw_panel lays the two out as two halves of the row).
// (beside the view's selector; in lecture mode on a row of its own below it, the panel's width)
ImVec2 slide_list_button(const ImGuiWindow& panel, bool lecture_on) {
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  const float width = panel.ContentRegionRect.Max.x - panel.DC.CursorStartPos.x, half = (width - spacing) / 2.0f;
  if (lecture_on)
    return {panel.DC.CursorStartPos.x + width / 2.0f,
            panel.DC.CursorStartPos.y + ImGui::GetFrameHeight() * 1.5f + ImGui::GetStyle().ItemSpacing.y};
  return {panel.DC.CursorStartPos.x + half + spacing + half / 2.0f,
          panel.DC.CursorStartPos.y + ImGui::GetFrameHeight() / 2.0f};
}

// Two clicks reach any slide: the first opens the panel's slide list, the second picks the slide's
// row — the real list, driven with the mouse, from the last slide back to the first.
TEST(LectureMode, EverySlideIsReachableFromTheSlideList) {
  HeadlessImGui gui;
  AppState st = make_state();
  gui.frame(st);
  // The panel where the window puts it, right of the 3D view (clear of the tiles' labels and caption).
  ImGui::SetWindowPos("panel", ImVec2(810, 0));
  ImGui::SetWindowSize("panel", ImVec2(470, 720));
  const int n = static_cast<int>(slides().size());
  for (int i = n - 1; i >= 0; --i) {
    ImGuiWindow* panel = ImGui::FindWindowByName("panel");
    ASSERT_NE(panel, nullptr);
    wheel(gui, st, ImVec2(panel->Pos.x + 20, panel->Pos.y + 40), 1000.0f);  // the panel back at its top
    click(gui, st, slide_list_button(*panel, host(st).lecture.on));
    gui.frame(st);  // a popup takes its size from its contents in the frame after it opens
    ImGuiWindow* list = ImGui::FindWindowByName("##Combo_00");
    ASSERT_TRUE(list != nullptr && list->Active) << "the first click opens the slide list (before slide " << i + 1 << ")";
    const float pitch = ImGui::GetFontSize() + ImGui::GetStyle().ItemSpacing.y;
    auto row_y = [&] { return list->DC.CursorStartPos.y + i * pitch + ImGui::GetFontSize() / 2.0f; };
    const float x = list->Pos.x + list->Size.x / 2.0f;
    for (int k = 0; k < 100 && row_y() > list->InnerClipRect.Max.y - pitch; ++k)
      wheel(gui, st, ImVec2(x, list->Pos.y + list->Size.y / 2.0f), -1.0f);  // scroll the list down to the row
    ASSERT_LT(row_y(), list->InnerClipRect.Max.y) << "slide " << i + 1 << "'s row is in view";
    click(gui, st, ImVec2(x, row_y()));
    EXPECT_TRUE(host(st).lecture.on);
    EXPECT_EQ(host(st).lecture.slide, i) << "the second click opens the row's slide";
    EXPECT_STREQ(host(st).current()->id(), slides()[static_cast<std::size_t>(i)].view);
  }
}

TEST(Views, SelectorKeysAndStateDump) {
  HeadlessImGui gui;
  AppState st = make_state();
  EXPECT_TRUE(select_view(st, "interpolation"));
  EXPECT_FALSE(select_view(st, "no-such-view"));
  auto& iv = static_cast<InterpolationView&>(*host(st).current());
  iv.playing = true;
  const double t0 = iv.t;
  gui.frame(st);
  EXPECT_GT(iv.t, t0) << "playing advances t";
  EXPECT_TRUE(handle_key(st, GLFW_KEY_SPACE, false));
  EXPECT_FALSE(iv.playing);
  nlohmann::json j;
  state(st, j);
  EXPECT_EQ(j["view"], "interpolation");
  EXPECT_LT(j["view_state"]["speed"]["SLERP"]["max_deviation"].get<double>(), 0.01);
  EXPECT_TRUE(handle_key(st, GLFW_KEY_V, false));  // next view
  EXPECT_STREQ(host(st).current()->id(), "integration");
  auto& gv = static_cast<IntegrationView&>(*host(st).current());
  for (int f = 0; f < 30; ++f) gui.frame(st);
  EXPECT_GT(gv.race.steps(), 0);
  EXPECT_TRUE(handle_key(st, GLFW_KEY_M, false));
  EXPECT_TRUE(gv.race.reorthonormalize);
  for (std::size_t k = 0; k < view_ids().size(); ++k) handle_key(st, GLFW_KEY_V, false);  // a full cycle
  EXPECT_STREQ(host(st).current()->id(), "integration");
}

}  // namespace
}  // namespace app::lecture

namespace app::lecture {
namespace {

TEST(ComparisonView, ShowsCompareOwnFiguresMeasuredInTheBackground) {
  HeadlessImGui gui;
  AppState st = make_state();
  ASSERT_TRUE(select_view(st, "comparison"));
  auto& v = static_cast<ComparisonView&>(*host(st).current());
  gui.frame(st);  // draws "measuring…" without blocking
  v.wait();
  ASSERT_TRUE(v.ready());
  gui.frame(st);
  const measure::Comparison& c = *v.result();
  ASSERT_EQ(c.reps.size(), 4u);
  EXPECT_EQ(c.reps[3].numbers, 4);
  EXPECT_EQ(c.reps[3].compose.counted.mul, 16);  // the slide's 16 multiplications, 12 additions
  EXPECT_EQ(c.reps[3].compose.counted.add, 12);
  nlohmann::json j;
  state(st, j);
  EXPECT_EQ(j["view_state"]["reps"]["quat"]["compose_mul"], 16);
  EXPECT_TRUE(j["view_state"]["times_shown"]);
  EXPECT_EQ(v.tiles(st, 810, 720).size(), 4u);
}

// The golden frames (offscreen: --fixed-dt 1/60 and no window) leave the measured ns out, so a
// golden is the same pixels every run; the window shows them even under --fixed-dt (window test).
TEST(ComparisonView, ReproducibleOffscreenFramesLeaveTheMeasuredTimesOut) {
  HeadlessImGui gui;
  AppState st = make_state();
  st.options.fixed_dt = 1.0 / 60.0;
  ASSERT_TRUE(select_view(st, "comparison"));
  gui.frame(st);
  nlohmann::json j;
  state(st, j);
  EXPECT_TRUE(j["view_state"]["measured"]) << "the counted figures at once";
  EXPECT_FALSE(j["view_state"]["times_shown"]);
}

}  // namespace
}  // namespace app::lecture

namespace app::lecture {
namespace {

// The projection the view picks and drags with is the renderer's (lookAt the origin, +z up, perspective).
TEST(RotationBetweenView, ProjectionIsTheRenderersAndOnSphereInvertsIt) {
  ViewProjection vp;
  vp.camera.yaw_deg = -60;
  vp.camera.pitch_deg = 20;
  vp.camera.distance = 6.5;
  vp.camera.fov_deg = 35;
  vp.width = 810;
  vp.height = 720;
  const glm::dvec3 eye = vp.eye();
  const glm::dmat4 view = glm::lookAt(eye, glm::dvec3(0.0), glm::dvec3(0, 0, 1));
  const glm::dmat4 proj = glm::perspective(35 * kDeg, 810.0 / 720.0, 2.5, 18.5);
  for (const glm::dvec3 p : {glm::dvec3(1.35, 0, 0), glm::dvec3(0.2, -0.9, 1.0), glm::dvec3(-1, 1, -0.3)}) {
    const glm::dvec3 g = glm::project(p, view, proj, glm::dvec4(0, 0, 810, 720));
    const glm::dvec2 px = vp.project(p);
    EXPECT_NEAR(px.x, g.x, 1e-9);
    EXPECT_NEAR(px.y, 720 - g.y, 1e-9) << "y down";
  }
  for (const glm::dvec2 px : {glm::dvec2(405, 360), glm::dvec2(300, 250), glm::dvec2(500, 420)}) {
    const glm::dvec3 front = vp.on_sphere(px, 1.35), back = vp.on_sphere(px, 1.35, true);
    EXPECT_NEAR(glm::length(front), 1.35, 1e-12);
    EXPECT_NEAR(glm::length(back), 1.35, 1e-12);
    EXPECT_LT(glm::length(vp.project(front) - px), 1e-9);
    EXPECT_LT(glm::length(vp.project(back) - px), 1e-9);
    EXPECT_LT(glm::length(front - eye), glm::length(back - eye));
  }
  // Outside the sphere's image: the silhouette point nearest the ray (still on the sphere, in front of the eye).
  const glm::dvec3 rim = vp.on_sphere({20, 20}, 1.35);
  EXPECT_NEAR(glm::length(rim), 1.35, 1e-12);
  EXPECT_NEAR(glm::dot(rim, eye - rim), 0.0, 1e-9) << "on the silhouette: the eye ray is tangent there";
  const glm::dvec2 centre = vp.project(glm::dvec3(0.0)), rim_px = vp.project(rim);
  const glm::dvec2 a = glm::normalize(rim_px - centre), c = glm::normalize(glm::dvec2(20, 20) - centre);
  EXPECT_NEAR(a.x * c.x + a.y * c.y, 1.0, 1e-9) << "in the cursor's direction from the centre";
  EXPECT_LT(glm::length(rim_px - centre), glm::length(glm::dvec2(20, 20) - centre));
}

// Drag near v's tip: v follows the cursor, w stays; the figures (r, θ) and the app's orientation follow.
TEST(RotationBetweenView, TheSlidesDefaultsKeepVWRAndThetaInSight) {
  HeadlessImGui gui;
  AppState st = make_state();
  go_to_slide(st, 6);  // "Axis-angle: the rotation taking v to w"
  ASSERT_STREQ(host(st).current()->id(), "v-to-w");
  gui.frame(st);
  gui.frame(st);
  const auto& view = static_cast<const RotationBetweenView&>(*host(st).current());
  const glm::dvec3 v = view.m.v, w = view.m.w;
  const orient::AxisAngle<double> aa = view.m.rotation();
  const glm::dvec3 r(aa.axis);
  const ViewProjection vp = view.projection(st);
  const glm::dvec3 eye = vp.eye(), e = glm::normalize(eye);
  EXPECT_LT(orient::angle_between(st.rep.rotation(), orient::quat_from_axis_angle(aa)), 1e-9) << "the airplane is turned by (r, θ)";
  const double theta = aa.angle / kDeg;
  EXPECT_GT(theta, 60.0);
  EXPECT_LT(theta, 150.0);
  const glm::dmat3 body = glm::dmat3(orient::matrix_from_quat(st.rep.rotation()));
  for (const auto& [name, u] : {std::pair{"v", v}, std::pair{"w", w}}) {
    EXPECT_GT(glm::dot(u, e), 0.2) << name << " leans towards the viewer, not behind the airplane";
    // The part of the arrow outside the airplane's bounding sphere is seen: the eye's ray to each of
    // its points passes outside the unit sphere.
    for (double s = 1.0; s <= VToW::kTip; s += 0.05)
      for (double k = 0.0; k < 1.0; k += 0.01) {
        const glm::dvec3 p = eye + k * (s * u - eye);
        ASSERT_GT(glm::length(p), 1.0 - 1e-9) << name << " at " << s << " is hidden by the airplane";
      }
    // Nor does it lie along one of the airplane's axes, where the fuselage, wings or fin would cover
    // its shaft (the old default w ran along the nose).
    for (int c = 0; c < 3; ++c) EXPECT_LT(std::abs(glm::dot(u, body[c])), std::cos(25 * kDeg)) << name << " along body axis " << c;
  }
  const double width = vp.width, height = vp.height;
  EXPECT_GT(glm::length(vp.project(VToW::kTip * v) - vp.project(VToW::kTip * w)), 0.25 * width) << "the tips far apart";
  EXPECT_GT(glm::length(vp.project(VToW::kTip * r) - vp.project(-VToW::kTip * r)), 0.3 * height) << "r is long on screen";
  EXPECT_LT(std::abs(glm::dot(r, e)), 0.9) << "r not pointing at the viewer";
  EXPECT_GT(std::abs(glm::dot(r, e)), 0.3) << "so the arc from v to w is not seen edge-on";
  for (const glm::dvec3& u : {v, w})
    for (int i = 0; i < 2; ++i) {
      const glm::dvec2 px = vp.project(VToW::kTip * u);
      EXPECT_GT(px[i], 0.08 * (i == 0 ? width : height));
      EXPECT_LT(px[i], 0.92 * (i == 0 ? width : height)) << "inside the view";
    }
}

TEST(RotationBetweenView, DragNearATipMovesThatVectorAndTheNumbersFollow) {
  HeadlessImGui gui;
  AppState st = make_state();
  ASSERT_TRUE(select_view(st, "v-to-w"));
  auto& view = static_cast<RotationBetweenView&>(*host(st).current());
  gui.frame(st);
  const glm::dvec3 v0 = view.m.v, w0 = view.m.w;
  EXPECT_GT(std::acos(glm::dot(v0, w0)) / kDeg, 30.0) << "starts with v and w apart";
  const ViewProjection vp = view.projection(st);
  EXPECT_EQ(vp.width, 810);
  // Where the tile's picture is in the window (below its caption strip): the cursor's origin.
  const glm::dvec2 at(view_tiles(st).front().x, view_tiles(st).front().y);
  const auto project = [&](const glm::dvec3& p) { return vp.project(p) + at; };
  auto drag = [&](glm::dvec2 from, glm::dvec2 to) {
    st.last_cursor = from;
    st.arcball.begin(from);
    view.update(st);
    for (int i = 1; i <= 5; ++i) {
      st.last_cursor = from + (to - from) * (i / 5.0);
      st.arcball.drag(st.last_cursor);
      view.update(st);
    }
    st.arcball.end();
    view.update(st);
  };
  const glm::dvec2 v_tip = project(VToW::kTip * v0);
  const glm::dvec2 target = v_tip + glm::dvec2(60, 80);
  st.last_cursor = v_tip + glm::dvec2(4, -3);
  st.arcball.begin(st.last_cursor);
  view.update(st);
  EXPECT_EQ(view.dragging(), 0) << "pressed near v's tip";
  st.arcball.end();
  view.update(st);
  EXPECT_EQ(view.dragging(), -1);
  drag(v_tip + glm::dvec2(4, -3), target);
  EXPECT_LT(glm::length(project(VToW::kTip * view.m.v) - target), 1e-6) << "v's tip is under the cursor";
  EXPECT_LT(glm::length(view.m.w - w0), 1e-15) << "w stays";
  EXPECT_GT(glm::length(view.m.v - v0), 0.1);
  EXPECT_NEAR(glm::length(view.m.v), 1.0, 1e-12);
  // The slide's figures for the new pair, and the airplane turned by them, = the app's orientation.
  const orient::AxisAngle<double> aa = view.m.rotation();
  const glm::dvec3 v = view.m.v, w = view.m.w;
  EXPECT_NEAR(aa.angle, std::acos(glm::dot(v, w)), 1e-9);
  EXPECT_LT(glm::length(glm::dvec3(aa.axis) - glm::normalize(glm::cross(v, w))), 1e-12);
  EXPECT_LT(glm::length(glm::dmat3(orient::matrix_from_quat(st.rep.rotation())) * v - w), 1e-12);
  const auto tiles = view.tiles(st, 810, 720);
  ASSERT_EQ(tiles.size(), 1u);
  EXPECT_LT(glm::length(tiles[0].frame.body * v - w), 1e-12) << "the airplane's map takes v to w";
  EXPECT_LT(glm::length(tiles[0].frame.trails[0].points[1] - VToW::kTip * v), 1e-12);
  EXPECT_LT(glm::length(tiles[0].frame.trails[1].points[1] - VToW::kTip * w), 1e-12);
  EXPECT_NEAR(std::abs(glm::dot(glm::normalize(tiles[0].frame.trails[2].points[1]), glm::normalize(glm::cross(v, w)))), 1.0, 1e-12);
  nlohmann::json j;
  state(st, j);
  EXPECT_NEAR(j["view_state"]["theta_deg"].get<double>(), aa.angle / kDeg, 1e-9);
  EXPECT_NEAR(j["view_state"]["v"][0].get<double>(), v.x, 1e-15);
  gui.frame(st);  // the panel draws the new numbers

  // Now from w's tip: w follows, v stays.
  const glm::dvec2 w_tip = project(VToW::kTip * w0);
  drag(w_tip, w_tip + glm::dvec2(-90, 30));
  EXPECT_LT(glm::length(project(VToW::kTip * view.m.w) - (w_tip + glm::dvec2(-90, 30))), 1e-6);
  EXPECT_LT(glm::length(view.m.v - v), 1e-15);
  // The toggle: "drag moves v" moves v even from w's tip.
  view.drag_target = DragTarget::V;
  const glm::dvec3 w1 = view.m.w;
  const glm::dvec2 w1_tip = project(VToW::kTip * w1);
  drag(w1_tip, w1_tip + glm::dvec2(-40, 0));
  EXPECT_LT(glm::length(view.m.w - w1), 1e-15);
  EXPECT_LT(glm::length(project(VToW::kTip * view.m.v) - (w1_tip + glm::dvec2(-40, 0))), 1e-6);
  // Turning the app's orientation some other way (a slide, R reset) carries w with it: w = R v.
  const orient::Quat<double> q = orient::quat_from_axis_angle(orient::AxisAngle<double>{{0, 0, 1}, 0.7});
  st.rep.set_rotation(q);
  view.update(st);
  EXPECT_LT(glm::length(view.m.w - glm::dmat3(orient::matrix_from_quat(q)) * view.m.v), 1e-12);
}

}  // namespace
}  // namespace app::lecture

namespace app::lecture {
namespace {

// The integration race advances in fixed steps of simulated time: 4 s at 60 fps, at 15 fps or at an
// uneven frame rate give the same steps, the same plot samples and the same trails — the picture.
TEST(IntegrationView, ASlowFrameRateGivesTheSamePicture) {
  struct Run {
    long steps;
    std::vector<float> drift, euler_error;
    std::vector<std::vector<glm::dvec3>> trails;
  };
  auto run = [](const std::vector<double>& dts) {
    AppState st = make_state();
    IntegrationView v;
    v.enter(st);
    for (double dt : dts) {
      st.dt = dt;
      st.time += dt;
      v.update(st);
    }
    Run r{v.race.steps(), {}, {}, {}};
    for (const IntegrationSample& s : v.race.history()) {
      r.drift.push_back(s.matrix_drift);
      r.euler_error.push_back(s.euler_error);
    }
    for (const Tile& t : v.tiles(st, 810, 600))
      for (const render::Trail& tr : t.frame.trails) r.trails.push_back(tr.points);
    return r;
  };
  const Run fast = run(std::vector<double>(240, 1.0 / 60.0));
  const Run slow = run(std::vector<double>(60, 1.0 / 15.0));
  std::vector<double> uneven;
  for (int i = 0; i < 4; ++i) uneven.insert(uneven.end(), {0.5, 0.25, 0.125, 0.0625, 0.0625});
  const Run jerky = run(uneven);
  EXPECT_EQ(fast.steps, 200) << "4 s × 50 steps/s";
  for (const Run* r : {&slow, &jerky}) {
    EXPECT_EQ(r->steps, fast.steps);
    EXPECT_EQ(r->drift.size(), fast.drift.size()) << "one plot sample per step, not per frame";
    EXPECT_EQ(r->drift, fast.drift);
    EXPECT_EQ(r->euler_error, fast.euler_error);
    ASSERT_EQ(r->trails.size(), fast.trails.size());
    for (std::size_t i = 0; i < fast.trails.size(); ++i) EXPECT_EQ(r->trails[i], fast.trails[i]) << "trail " << i;
  }
  EXPECT_GT(fast.trails.front().size(), 100u);
}

// The step after SLERP shows SQUAD against piecewise SLERP through more keys (the interpolation
// view's chain mode), and the two-key steps around it turn chain mode off again.
TEST(LectureMode, TheStepAfterSlerpShowsSquadAgainstPiecewiseSlerp) {
  HeadlessImGui gui;
  AppState st = make_state();
  int slerp = -1;
  for (std::size_t i = 0; i < slides().size(); ++i)
    if (std::string(slides()[i].title) == "Quaternion Interpolations: SLERP") slerp = static_cast<int>(i);
  ASSERT_GE(slerp, 0);
  ASSERT_LT(slerp + 2, static_cast<int>(slides().size()));
  const Slide& squad = slides()[static_cast<std::size_t>(slerp + 1)];
  EXPECT_NE(std::string(squad.title).find("SQUAD"), std::string::npos);
  EXPECT_STREQ(squad.view, "interpolation");
  EXPECT_NE(std::string(squad.caption1).find("SQUAD"), std::string::npos);
  EXPECT_GT(std::string(squad.caption2).size(), 20u) << "a two-line caption";
  go_to_slide(st, slerp + 1);
  auto& v = static_cast<InterpolationView&>(*host(st).current());
  gui.frame(st);
  ASSERT_TRUE(v.chain_mode);
  ASSERT_GE(v.chain.size(), 4u);
  const auto tiles = v.tiles(st, 810, 600);
  ASSERT_EQ(tiles.size(), 2u);
  EXPECT_EQ(tiles[0].label, "piecewise SLERP");
  EXPECT_EQ(tiles[1].label, "SQUAD");
  nlohmann::json j;
  state(st, j);
  EXPECT_LT(j["view_state"]["chain"]["SQUAD"]["max_velocity_jump"].get<double>(), 1e-3);
  EXPECT_GT(j["view_state"]["chain"]["piecewise SLERP"]["max_velocity_jump"].get<double>(), 0.1);
  for (int next : {slerp, slerp + 2}) {  // PageUp / PageDown from it: two keys again
    go_to_slide(st, slerp + 1);
    go_to_slide(st, next);
    EXPECT_FALSE(static_cast<InterpolationView&>(*host(st).current()).chain_mode) << slides()[static_cast<std::size_t>(next)].title;
  }
}

// Slide "SLERP": the SLERP tile alone at the left, and beside it the plane of the keys and the speed
// plot drawn in the view, its texts recorded; slide "LERP" (NLERP enlarged) has neither, and the
// figure follows a new key B.
TEST(LectureMode, TheSlerpStepShowsThePlaneOfTheKeysAndTheSpeedPlotBesideSlerp) {
  HeadlessImGui gui(1024, 768);
  AppState st = projector_state(768);
  int slerp = -1;
  for (std::size_t i = 0; i < slides().size(); ++i)
    if (std::string(slides()[i].title) == "Quaternion Interpolations: SLERP") slerp = static_cast<int>(i);
  ASSERT_GE(slerp, 1);
  const auto count = [&](const std::string& prefix) {
    int n = 0;
    for (const ViewHost::ViewText& t : host(st).view_texts) n += t.what.rfind(prefix, 0) == 0;
    return n;
  };
  go_to_slide(st, slerp);
  for (int f = 0; f < 3; ++f) window_frame(st, 1024, 768);
  const auto tiles = view_tiles(st);
  ASSERT_EQ(tiles.size(), 1u);
  EXPECT_EQ(tiles[0].label, "SLERP");
  EXPECT_LT(tiles[0].frame.width, 1024 / 2) << "the figure takes the rest";
  EXPECT_GE(count("arc: "), 5) << "the legend, q_A, q_B and θ";
  EXPECT_GE(count("speed plot"), 3) << "the plot, SLERP's and NLERP's max/min";
  auto& v = static_cast<InterpolationView&>(*host(st).current());
  for (const ViewHost::ViewText& t : host(st).view_texts) {
    if (t.what.rfind("arc: ", 0) != 0 && t.what.rfind("speed plot", 0) != 0) continue;
    EXPECT_GE(t.box.x0, static_cast<float>(tiles[0].frame.width)) << t.what << ": right of the SLERP tile";
  }
  v.keys.b = orient::quat_from_axis_angle(orient::AxisAngle<double>{{0, 0, 1}, 20 * kDeg});  // B ← a nearer key
  window_frame(st, 1024, 768);
  EXPECT_NEAR(arc_plane(v.keys, v.t).theta, orient::angle_between(v.keys.a, v.keys.b) / 2.0, 1e-9);
  go_to_slide(st, slerp - 1);
  for (int f = 0; f < 3; ++f) window_frame(st, 1024, 768);
  EXPECT_EQ(count("arc: "), 0) << "the LERP step has no plane figure";
  EXPECT_EQ(view_tiles(st).size(), 1u) << "NLERP enlarged";
  EXPECT_EQ(view_tiles(st)[0].label, "NLERP");
}

// Slide "Quaternion Negation": q read as θ about r and −q as 2π − θ about −r, from the formula
// q = (cos θ/2, sin θ/2 r); the two tiles turn from the start by those two ways and end at the same
// airplane (one fit: the same size too), and a drag (the app's orientation) is what both show.
TEST(NegationView, QAndMinusQTurnOppositeWaysToTheSameAirplane) {
  const orient::Quat<double> q = orient::quat_from_axis_angle(orient::AxisAngle<double>{glm::normalize(glm::dvec3(1, 2, 3)), 110 * kDeg});
  const AngleAbout a = angle_about(q), b = angle_about(orient::negate(q));
  EXPECT_NEAR(a.theta / kDeg, 110.0, 1e-9);
  EXPECT_NEAR(b.theta / kDeg, 250.0, 1e-9) << "2π − θ";
  EXPECT_LT(glm::length(a.r + b.r), 1e-12) << "about −r";
  for (double s : {0.0, 0.5}) {
    const double apart = orient::angle_between(NegationView::turned(a, s), NegationView::turned(b, s)) / kDeg;
    EXPECT_NEAR(apart, s == 0.0 ? 0.0 : 180.0, 1e-6) << "halfway they are on opposite sides, s = " << s;
  }
  EXPECT_LT(orient::angle_between(NegationView::turned(a, 1.0), q), 1e-9);
  EXPECT_LT(orient::angle_between(NegationView::turned(b, 1.0), q), 1e-9);

  HeadlessImGui gui(1024, 768);
  AppState st = projector_state(768);
  int negation = -1;
  for (std::size_t i = 0; i < slides().size(); ++i)
    if (std::string(slides()[i].title) == "Quaternion Negation") negation = static_cast<int>(i);
  ASSERT_GE(negation, 0);
  go_to_slide(st, negation);
  EXPECT_STREQ(host(st).current()->id(), "negation");
  const int frames = static_cast<int>(std::ceil(slides()[static_cast<std::size_t>(negation)].figure_s * 60.0));
  for (int f = 0; f < frames; ++f) window_frame(st, 1024, 768);
  const auto tiles = view_tiles(st);
  ASSERT_EQ(tiles.size(), 2u);
  for (int c = 0; c < 3; ++c)
    EXPECT_LT(glm::length(tiles[0].frame.body[c] - tiles[1].frame.body[c]), 1e-12) << "the two airplanes identical, column " << c;
  EXPECT_EQ(tiles[0].frame.camera, tiles[1].frame.camera) << "seen alike";
  EXPECT_NE(tiles[0].frame.trails[0].points.back(), tiles[1].frame.trails[0].points.back()) << "r and −r";
  EXPECT_NE(tiles[0].note.find("110"), std::string::npos) << tiles[0].note;
  EXPECT_NE(tiles[1].note.find("250"), std::string::npos) << tiles[1].note;
  const orient::Quat<double> turned = orient::quat_from_axis_angle(orient::AxisAngle<double>{{1, 0, 0}, 40 * kDeg});
  st.rep.set_rotation(turned);
  window_frame(st, 1024, 768);
  nlohmann::json j;
  state(st, j);
  EXPECT_NEAR(j["view_state"]["theta_deg"].get<double>(), 40.0, 1e-6);
  EXPECT_NEAR(j["view_state"]["neg_theta_deg"].get<double>(), 320.0, 1e-6);
}

// Slide "Quaternion Composition" (90° about x, then 90° about z): the figures the panel shows,
// q₂q₁ = (½, ½, ½, ½) and q₁q₂ = (½, ½, −½, ½), 120° apart, agree with the matrix path R₂R₁ / R₁R₂;
// the tiles end with the nose along +y (first x, then z) and along +z (first z, then x).
// The v' tile shows v and v' apart (its camera turned towards the normal of their plane) and keeps
// that direction while v is edited: near v' on v's line on screen a fresh choice swung it by 90°
// between v.x = −0.18 and −0.20 (review). Another q chooses again.
TEST(QuaternionView, TheVectorTilesCameraHoldsStillWhileVIsEdited) {
  HeadlessImGui gui;
  AppState st = make_state();
  go_to_slide(st, 14);  // "Rotating Vectors with Quaternions"
  auto& view = static_cast<QuaternionView&>(*host(st).current());
  ASSERT_STREQ(view.id(), "quaternion");
  view.layout = QuaternionView::Layout::algebra;  // (the 2 × 2 layout's v' tile, bottom right)
  gui.frame(st);
  const auto camera = [&] { return view.tiles(st, 810, 604)[3].frame.camera; };
  const render::Camera usual = view.tiles(st, 810, 604)[0].frame.camera;
  view.v = {-0.18, 1.0, 0.5};
  const render::Camera a = camera();
  EXPECT_TRUE(a.yaw_deg != usual.yaw_deg || a.pitch_deg != usual.pitch_deg) << "turned from the usual camera";
  view.v = {-0.20, 1.0, 0.5};
  const render::Camera b = camera();
  EXPECT_EQ(a.yaw_deg, b.yaw_deg);
  EXPECT_EQ(a.pitch_deg, b.pitch_deg);
  view.axis1 = 1;  // another q₁: chosen again
  const render::Camera c = camera();
  EXPECT_TRUE(c.yaw_deg != b.yaw_deg || c.pitch_deg != b.pitch_deg);
  EXPECT_LT(c.distance, 50.0) << "a fitted distance";
}

TEST(QuaternionView, CompositionOrderFiguresForTheSlidesSetup) {
  HeadlessImGui gui;
  AppState st = make_state();
  int slide = -1;
  for (std::size_t i = 0; i < slides().size(); ++i)
    if (std::string(slides()[i].title) == "Quaternion Composition") slide = static_cast<int>(i);
  ASSERT_GE(slide, 0);
  go_to_slide(st, slide);
  auto& v = static_cast<QuaternionView&>(*host(st).current());
  ASSERT_STREQ(v.id(), "quaternion");
  gui.frame(st);
  const CompositionFigures f = v.composition();
  ASSERT_EQ(f.lines.size(), 7u);
  EXPECT_EQ(f.lines[0], "q₁    = (+0.707, +0.707, +0.000, +0.000)");
  EXPECT_EQ(f.lines[1], "q₂    = (+0.707, +0.000, +0.000, +0.707)");
  EXPECT_EQ(f.lines[2], "q₂q₁  = (+0.500, +0.500, +0.500, +0.500)");
  EXPECT_EQ(f.lines[3], "q₁q₂  = (+0.500, +0.500, -0.500, +0.500)");
  EXPECT_EQ(f.lines[4], "R₂R₁  = (+0.500, +0.500, +0.500, +0.500)");
  EXPECT_EQ(f.lines[5], "R₁R₂  = (+0.500, +0.500, -0.500, +0.500)");
  EXPECT_EQ(f.lines[6], "q₂q₁ and q₁q₂ differ by 120.0°");
  // Beyond the printed digits: the products agree with the matrix path to rounding.
  EXPECT_LT(orient::norm(f.q2q1 - f.q2q1_matrix), 1e-15);
  EXPECT_LT(orient::norm(f.q1q2 - f.q1q2_matrix), 1e-15);
  EXPECT_NEAR(f.difference_deg, 120.0, 1e-9);
  // The state dump agrees with the panel.
  nlohmann::json j;
  state(st, j);
  EXPECT_NEAR(j["view_state"]["q1q2"][2].get<double>(), -0.5, 1e-15);
  EXPECT_NEAR(j["view_state"]["order_difference_deg"].get<double>(), 120.0, 1e-9);
  // At the end of the animation the two tiles show the two orders.
  v.playing = false;
  v.s = 2.0;
  const auto tiles = v.tiles(st, 810, 720);
  ASSERT_EQ(tiles.size(), 4u);
  const glm::dvec3 nose_ba = tiles[0].frame.body * glm::dvec3(1, 0, 0), nose_ab = tiles[1].frame.body * glm::dvec3(1, 0, 0);
  EXPECT_LT(glm::length(nose_ba - glm::dvec3(0, 1, 0)), 1e-12) << "first x (nose stays), then z: nose → +y";
  EXPECT_LT(glm::length(nose_ab - glm::dvec3(0, 0, 1)), 1e-12) << "first z: nose → +y, then x: → +z";
  // The step's numbers in the tiles: q₁, q₂ and each tile's product (no-break spaces inside each).
  const std::string nb = "\u00a0", sep = "," + nb;
  EXPECT_NE(tiles[0].note.find("q₁" + nb + "=" + nb + "(+0.71" + sep + "+0.71" + sep + "+0.00" + sep + "+0.00)"), std::string::npos);
  EXPECT_NE(tiles[0].note.find("q₂q₁" + nb + "=" + nb + "(+0.50" + sep + "+0.50" + sep + "+0.50" + sep + "+0.50)"), std::string::npos);
  EXPECT_NE(tiles[1].note.find("q₁q₂" + nb + "=" + nb + "(+0.50" + sep + "+0.50" + sep + "-0.50" + sep + "+0.50)"), std::string::npos);
}

}  // namespace
}  // namespace app::lecture

namespace app::lecture {
namespace {

// K switches the interpolation view to more keys: two tiles (piecewise SLERP, SQUAD) with every
// key as a ghost, the state reporting SQUAD's continuous ω; a drag turns the key nearest t.
TEST(InterpolationView, MoreKeysModeShowsPiecewiseSlerpBesideSquad) {
  HeadlessImGui gui;
  AppState st = make_state();
  ASSERT_TRUE(select_view(st, "interpolation"));
  auto& v = static_cast<InterpolationView&>(*host(st).current());
  EXPECT_TRUE(handle_key(st, GLFW_KEY_K, false));
  ASSERT_TRUE(v.chain_mode);
  ASSERT_GE(v.chain.size(), 4u);
  for (int f = 0; f < 3; ++f) gui.frame(st);
  const auto tiles = v.tiles(st, 810, 720);
  ASSERT_EQ(tiles.size(), 2u);
  EXPECT_EQ(tiles[0].label, "piecewise SLERP");
  EXPECT_EQ(tiles[1].label, "SQUAD");
  EXPECT_EQ(tiles[1].frame.ghosts.size(), v.chain.size());
  const glm::dmat3 squad_body(orient::matrix_from_quat(spline_at(SplineMethod::Squad, v.chain, v.t)));
  for (int c = 0; c < 3; ++c) EXPECT_LT(glm::length(tiles[1].frame.body[c] - squad_body[c]), 1e-12);
  nlohmann::json j;
  state(st, j);
  EXPECT_TRUE(j["view_state"]["chain_mode"].get<bool>());
  EXPECT_LT(j["view_state"]["chain"]["SQUAD"]["max_velocity_jump"].get<double>(), 1e-3);
  EXPECT_GT(j["view_state"]["chain"]["piecewise SLERP"]["max_velocity_jump"].get<double>(), 0.1);
  // A drag turns the key nearest t (key 2 of 5 at t = 0.52), and the figures are recomputed.
  v.playing = false;
  v.t = 0.52;
  const orient::Quat<double> before = v.chain[2];
  st.arcball.begin({400, 360});
  v.update(st);
  st.rep.set_rotation(orient::hamilton(orient::quat_from_axis_angle(orient::AxisAngle<double>{{0, 0, 1}, 0.4}), before));
  v.update(st);
  st.arcball.end();
  v.update(st);
  EXPECT_NEAR(orient::angle_between(v.chain[2], before), 0.4, 1e-9);
  EXPECT_DOUBLE_EQ(v.t, 0.5);
  EXPECT_LT(orient::angle_between(spline_at(SplineMethod::Squad, v.chain, 0.5), v.chain[2]), 1e-12);
  EXPECT_TRUE(handle_key(st, GLFW_KEY_K, false));
  EXPECT_EQ(v.tiles(st, 810, 720).size(), 4u) << "K again: back to the four methods";
}

// Slide "matrix lerp" (17): the squash has to read on a projector. Matrix lerp beside SLERP only,
// each tile half the view (the camera as close as the whole race allows), no key ghost covering it,
// the squashed airplane drawn 1.2× larger than in the four-method race; other steps keep all four.
TEST(LectureMode, MatrixLerpStepShowsTheSquashedAirplaneLargeBesideSlerp) {
  HeadlessImGui gui;
  AppState st = make_state();
  int step = -1;
  for (std::size_t i = 0; i < slides().size(); ++i)
    if (std::string(slides()[i].title).find("matrix lerp") != std::string::npos) step = static_cast<int>(i);
  ASSERT_GE(step, 0);
  go_to_slide(st, step);
  gui.frame(st);
  auto& v = static_cast<InterpolationView&>(*host(st).current());
  EXPECT_NEAR(v.t, 0.5, 1e-12);
  EXPECT_FALSE(v.playing);
  const auto tiles = view_tiles(st);
  ASSERT_EQ(tiles.size(), 2u);
  EXPECT_EQ(tiles[0].label, "matrix lerp");
  EXPECT_EQ(tiles[1].label, "SLERP");
  // The on-screen length of the squashed fuselage (origin to its nose, 1.12 body units), in pixels.
  const auto nose_px = [](const Tile& t) {
    ViewProjection vp;
    vp.camera = t.frame.camera;
    vp.width = t.frame.width;
    vp.height = t.frame.height;
    return glm::length(vp.project(t.frame.body * glm::dvec3(1.12, 0, 0)) - vp.project(glm::dvec3(0.0)));
  };
  for (const Tile& t : tiles) {
    EXPECT_TRUE(t.frame.ghosts.empty()) << t.label << ": no full-size key covers the squashed airplane";
    EXPECT_GE(t.frame.width, 810 / 2 - 1);
    EXPECT_GE(t.y + t.frame.height, tiles_height(st) - 1) << "the picture reaches the caption band";
    EXPECT_GE(t.frame.height, tiles_height(st) * 2 / 3) << "below a caption strip of at most a third";
  }
  v.pair = false;  // the four-method race, same keys and t
  const auto four = view_tiles(st);
  ASSERT_EQ(four.size(), 4u);
  EXPECT_GT(nose_px(tiles[0]), 1.2 * nose_px(four[0])) << "the squashed airplane drawn larger";
  for (int other : {step - 1, step + 1}) {
    go_to_slide(st, step);
    go_to_slide(st, other);
    if (std::string(host(st).current()->id()) != "interpolation") continue;
    // (the LERP step after it opens with NLERP enlarged: one tile, not the pair)
    EXPECT_EQ(view_tiles(st).size(), host(st).enlarged >= 0 ? 1u : 4u) << slides()[static_cast<std::size_t>(other)].title;
  }
}

// A step opened while the panel is hidden (Tab) and then the panel shown: the very first frame the
// panel appears in is already scrolled to the step's section (it showed the top, then jumped).
TEST(LectureMode, AStepOpenedWithThePanelHiddenIsScrolledInTheFirstFrameThePanelShows) {
  HeadlessImGui gui;
  AppState st = make_state();
  const auto frame = [&](bool shown) {
    st.drawer_open = shown;  // (lecture mode: the panel is the drawer)
    update_layout(st, 1280, 300, 1280, 300);  // short: ImGui's small default font needs a scroll here
    ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
    ImGui::NewFrame();
    lecture::update(st);
    app::draw_panel(st);
    ImGui::Render();
  };
  int slerp = -1;
  for (std::size_t i = 0; i < slides().size(); ++i)
    if (slides()[i].focus != nullptr && std::string(slides()[i].focus) == kFocusSpeedPlot) slerp = static_cast<int>(i);
  ASSERT_GE(slerp, 0);
  go_to_slide(st, 0);
  for (int f = 0; f < 3; ++f) frame(true);
  for (int f = 0; f < 2; ++f) frame(false);
  go_to_slide(st, slerp);  // PageDown while hidden
  for (int f = 0; f < 3; ++f) frame(false);
  frame(true);  // Tab: the panel appears
  const auto& p = host(st).panel_view;
  EXPECT_GT(p.scroll, 0.0f) << "scrolled in the frame it appears in";
  EXPECT_GE(p.focus_y, 0.0f);
  EXPECT_LE(p.focus_y, p.height * 0.55f) << "the section in the panel's upper half";
  const float first = p.scroll;
  frame(true);
  EXPECT_EQ(host(st).panel_view.scroll, first) << "and it stays (no jump a frame later)";
}

// Every lecture step with tiles, frame by frame for its first two seconds: no tile's label or note
// box covers one of the tile's axis letters (the composition figure's top-right "z" sat under its
// title): the boxes sit in the tile's caption strip, above its picture and inside the tile.
TEST(LectureMode, NoTileCaptionHidesAnAxisLetterInAnyStep) {
  HeadlessImGui gui;
  AppState st = make_state();
  for (int i = 0; i < static_cast<int>(slides().size()); ++i) {
    go_to_slide(st, i);
    for (int f = 0; f < 120; ++f) {
      gui.frame(st);
      const ViewHost& h = host(st);
      const auto tiles = view_tiles(st);
      ASSERT_EQ(h.tile_captions.size(), tiles.size());
      for (std::size_t k = 0; k < tiles.size(); ++k) {
        const ViewHost::TileCaption& c = h.tile_captions[k];
        if (tiles[k].label.empty()) continue;
        ASSERT_FALSE(c.boxes.empty());
        for (const PxRect& b : c.boxes) {
          EXPECT_GE(b.x0, tiles[k].x - 0.5f);
          EXPECT_LE(b.y1, tiles[k].y + 0.5f) << slides()[static_cast<std::size_t>(i)].title << ", tile " << tiles[k].label
                                             << ": above the tile's picture";
          for (const PxRect& l : c.labels)
            ASSERT_FALSE(b.overlaps(l)) << slides()[static_cast<std::size_t>(i)].title << ", frame " << f << ", tile "
                                        << tiles[k].label << ": a box at (" << b.x0 << ", " << b.y0 << ")–(" << b.x1
                                        << ", " << b.y1 << ") covers an axis letter at (" << l.x0 << ", " << l.y0 << ")";
        }
        for (const PxRect& b : c.tags) {  // (an arrow's name, over the picture: clear of the airplane and the letters)
          EXPECT_FALSE(b.overlaps(c.body)) << slides()[static_cast<std::size_t>(i)].title << ": a tag covers the airplane";
          for (const PxRect& l : c.labels) EXPECT_FALSE(b.overlaps(l)) << slides()[static_cast<std::size_t>(i)].title;
        }
      }
    }
  }
}

// The letters the captions avoid are where the renderer draws them: one moved in from the frame's
// top (slide 22's growing matrix) is inside the frame, not above it where no caption could cover it.
TEST(LectureMode, ALetterMovedInFromTheTopIsWhereTheCaptionsAvoidIt) {
  render::FrameDesc f;
  f.width = 405;
  f.height = 302;
  f.world_axes = false;
  f.body = glm::dmat3(0.3, 0.0, 2.4, 0.0, 1.0, 0.0, -2.4, 0.0, 0.3);  // x axis grown out of the top
  const std::vector<PxRect> boxes = axis_label_rects(f);
  ASSERT_EQ(boxes.size(), 3u);
  for (const PxRect& b : boxes) {
    EXPECT_GE(b.y0, 0.0f) << "inside the frame's top (y down)";
    EXPECT_LE(b.x1, static_cast<float>(f.width));
  }
  EXPECT_LT(boxes[0].y0, 12.0f) << "the x letter, moved in, sits at the top edge";
}

// Ctrl 0 goes back to the scale a window starts at: one function for both, default_ui_scale of the
// height in logical pixels. On a 1440 px screen at content scale 2.5 (576 logical px) that is 100 %;
// Ctrl 0 computed default_ui_scale(1440) / 2.5 = 80 %, smaller than the start-up's.
TEST(UiScale, CtrlZeroReturnsToTheStartUpScaleOnHighDpi) {
  AppState st = make_state();
  st.content_scale = 2.5f;
  st.layout.fb_width = 6000;  // wide: the panel fits at any of these scales
  st.layout.fb_height = 1440;
  EXPECT_FLOAT_EQ(default_window_ui_scale(st, 1440), 1.0f);
  st.ui_scale = 1.6f;
  change_ui_scale(st, 0.0f);
  EXPECT_FLOAT_EQ(st.ui_scale, default_window_ui_scale(st, 1440));
  st.content_scale = 1.0f;
  EXPECT_FLOAT_EQ(default_window_ui_scale(st, 1440), 2.0f);
  change_ui_scale(st, 0.0f);
  EXPECT_FLOAT_EQ(st.ui_scale, 2.0f);
}

}  // namespace
}  // namespace app::lecture

// The integration race's plot axes grow in steps (plot.hpp): for one sample more the x axis stays
// as it was except when it doubles, and the y top is a round number above the values.
TEST(Plot, AxesGrowInStepsNotWithEverySample) {
  using app::lecture::growing_span;
  using app::lecture::nice_top;
  EXPECT_EQ(growing_span(0, 600), 32);
  EXPECT_EQ(growing_span(32, 600), 32);
  EXPECT_EQ(growing_span(33, 600), 64);
  EXPECT_EQ(growing_span(100, 600), 128);
  EXPECT_EQ(growing_span(599, 600), 600);  // (at most the history's length)
  EXPECT_EQ(growing_span(600, 600), 600);
  int changes = 0;
  for (int n = 2; n <= 600; ++n) changes += growing_span(n, 600) != growing_span(n - 1, 600);
  EXPECT_EQ(changes, 5);  // 64, 128, 256, 512, 600
  EXPECT_FLOAT_EQ(nice_top(29.3f), 50.0f);
  EXPECT_FLOAT_EQ(nice_top(11.6f), 20.0f);
  EXPECT_FLOAT_EQ(nice_top(1.0f), 1.0f);
  EXPECT_FLOAT_EQ(nice_top(0.0031f), 0.005f);
  EXPECT_FLOAT_EQ(nice_top(0.0f), 1.0f);
  for (float v = 0.01f; v < 500.0f; v *= 1.37f) {
    EXPECT_GE(nice_top(v), v);
    EXPECT_LE(nice_top(v), 5.0f * v);
  }
}

namespace app::lecture {

// Each integration slide is the same whichever way it is reached: back from the next slide with
// PageUp, the toggles that slide set are undone (slide 22 says "unnormalized").
TEST(LectureMode, AnIntegrationSlideReachedBackwardsIsAsReachedForwards) {
  HeadlessImGui gui;
  AppState st = make_state();
  const int n = static_cast<int>(slides().size());
  for (int i = 0; i + 1 < n; ++i) {
    if (std::string(slides()[static_cast<std::size_t>(i)].view) != "integration") continue;
    go_to_slide(st, i);
    gui.frame(st);
    nlohmann::json forwards, backwards;
    state(st, forwards);
    go_to_slide(st, i + 1);
    gui.frame(st);
    handle_key(st, GLFW_KEY_PAGE_UP, false);
    gui.frame(st);
    state(st, backwards);
    ASSERT_EQ(host(st).lecture.slide, i);
    for (const char* key : {"normalize", "reorthonormalize", "steps_per_second", "h"}) {
      ASSERT_TRUE(forwards["view_state"].contains(key)) << key;
      EXPECT_EQ(forwards["view_state"][key], backwards["view_state"][key]) << slides()[static_cast<std::size_t>(i)].title << " " << key;
    }
  }
}

}  // namespace app::lecture

namespace app::lecture {

// Slide "Quaternion to Rotational Matrix": each entry's term, evaluated as the slide writes it with
// q's numbers, is orient's matrix_from_quat entry, for the step's q and a few others.
TEST(QuaternionView, EachEntryTermOfRIsTheMatrixOfQ) {
  const orient::Quat<double> qs[] = {{0.77, 0.28, 0.54, -0.20}, {0.5, 0.5, 0.5, 0.5}, {0.1, -0.7, 0.3, 0.63}};
  for (orient::Quat<double> q : qs) {
    q = orient::normalized(q);
    const orient::Mat3<double> R = orient::matrix_from_quat(q);
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 3; ++col) {
        const EntryTerm e = r_entry_term(q, row, col);
        EXPECT_NEAR(e.value, R[col][row], 1e-12) << e.symbol << " = " << e.formula;
      }
  }
  const EntryTerm d = r_entry_term({0.77, 0.28, 0.54, -0.20}, 0, 0), o = r_entry_term({0.77, 0.28, 0.54, -0.20}, 1, 0);
  EXPECT_EQ(d.symbol, "R₁₁");
  EXPECT_EQ(d.formula, "1 − 2y² − 2z²");
  EXPECT_EQ(d.substituted, "1 − 2·0.54² − 2·(−0.20)²");
  EXPECT_EQ(o.formula, "2xy + 2wz");
  EXPECT_EQ(o.substituted, "2·0.28·0.54 + 2·0.77·(−0.20)");
}

// Slides 15 and 16 have layouts of their own (the two-step rotation of v; q → R), and each is the
// same picture whichever way it is reached: PageDown from the slide before, PageUp from the one after.
TEST(QuaternionView, TheVectorSlidesHaveTheirOwnLayoutsFromEitherSide) {
  HeadlessImGui gui;
  AppState st = make_state();
  const auto slide_of = [](const char* title) {
    for (std::size_t i = 0; i < slides().size(); ++i)
      if (std::string(slides()[i].title) == title) return static_cast<int>(i);
    return -1;
  };
  const int rotating = slide_of("Rotating Vectors with Quaternions"), to_matrix = slide_of("Quaternion to Rotational Matrix");
  ASSERT_GE(rotating, 1);
  ASSERT_EQ(to_matrix, rotating + 1);
  const auto picture = [&] {
    gui.frame(st);
    std::string out;
    for (const Tile& t : view_tiles(st)) {
      out += t.label + "|" + t.note + "|" + std::to_string(t.frame.camera.yaw_deg) + "|" + std::to_string(t.frame.camera.distance);
      for (const TileTag& g : t.tags) out += "|" + g.text;
      out += "\n";
    }
    return out;
  };
  go_to_slide(st, rotating - 1);
  gui.frame(st);
  handle_key(st, GLFW_KEY_PAGE_DOWN, false);
  const std::string forwards = picture();
  go_to_slide(st, rotating + 1);
  gui.frame(st);
  handle_key(st, GLFW_KEY_PAGE_UP, false);
  const std::string backwards = picture();
  EXPECT_EQ(forwards, backwards);
  EXPECT_NE(forwards.find("v''"), std::string::npos) << forwards;  // v'' = p v' p⁻¹, and at once
  EXPECT_NE(forwards.find("(p q) v (p q)⁻¹"), std::string::npos) << forwards;
  go_to_slide(st, to_matrix);
  const std::string matrix = picture();
  EXPECT_NE(matrix, forwards);
  EXPECT_NE(matrix.find("R₁₂\u00a0=\u00a02xy\u00a0−\u00a02wz"), std::string::npos) << matrix;  // column 2's terms
  EXPECT_NE(matrix.find("R v"), std::string::npos) << matrix;
  EXPECT_NE(matrix.find("q v q⁻¹"), std::string::npos) << matrix;
  EXPECT_TRUE(handle_key(st, GLFW_KEY_C, false));  // the next column
  EXPECT_NE(picture().find("R₁₃\u00a0=\u00a02xz\u00a0+\u00a02wy"), std::string::npos);
}

// The integration race with a time-varying ω (the wobbling rate, the precessing axis): the tiles'
// fit points are sampled once from ω(t) over the whole run, so the camera holds still while it
// plays, and they carry a generation (the host reuses its fitted camera without reading them).
TEST(IntegrationView, ATimeVaryingOmegaKeepsTheTilesCameraStill) {
  HeadlessImGui gui;
  AppState st = make_state();
  ASSERT_TRUE(select_view(st, "integration"));
  auto& view = static_cast<IntegrationView&>(*host(st).current());
  for (const int preset : {4, 5}) {
    view.apply_preset(st, preset);
    ASSERT_TRUE(view.race.time_varying()) << preset;
    gui.frame(st);
    const std::vector<Tile> first = view_tiles(st);
    ASSERT_EQ(first.size(), 4u);
    EXPECT_NE(first[0].fit_generation, 0u) << "cached fit points";
    for (int f = 0; f < 90; ++f) gui.frame(st);
    ASSERT_GT(view.race.time(), 0.5) << "it played";
    const std::vector<Tile> later = view_tiles(st);
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_EQ(later[k].fit_generation, first[k].fit_generation);
      EXPECT_TRUE(later[k].frame.camera == first[k].frame.camera) << "preset " << preset << ", tile " << k;
    }
  }
  view.race.omega = {0.0, 1.0, 0.0};  // an edited ω: sampled afresh
  gui.frame(st);
  EXPECT_NE(view_tiles(st)[0].fit_generation, 0u);
}

}  // namespace app::lecture

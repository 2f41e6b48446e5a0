// The demo's model without a display, GL or ImGui: each command does what the demo needs of it —
// the representation switch keeps the rotation, a drag turns it and is recorded, a release stops
// unless fling is on, the lag catches up, the gimbal demo reaches the lock, reset returns to the
// start, and the cond E plot is a record of time, not of frames.
#include "app/demo_model.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "orient/axis_angle.hpp"
#include "orient/quaternion.hpp"

namespace app {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

orient::Quat<double> about_z(double deg) {
  return orient::quat_from_axis_angle(orient::AxisAngle<double>{{0, 0, 1}, deg * kDeg});
}

// The rotation angle between two unit quaternions, accurate for tiny angles (acos of the dot
// product is not): the chord ‖a ∓ b‖ on the unit 4-sphere is 2 sin(angle/4).
double angle(const orient::Quat<double>& a, const orient::Quat<double>& b) {
  const double chord = std::min(orient::norm(a - b), orient::norm(a + b));
  return 4.0 * std::asin(std::min(1.0, chord / 2.0));
}

// A view of 800 × 600 window pixels with the ball on it, the scene's camera.
BallTile whole_view(const DemoModel& m) {
  BallTile t;
  t.x1 = 800;
  t.y1 = 600;
  t.camera.yaw_deg = m.scene().camera.yaw;
  t.camera.pitch_deg = m.scene().camera.pitch;
  return t;
}

// Runs the model's clock at `hz` for `seconds`, from `now`; returns the time at the end.
double run(DemoModel& m, double hz, double seconds, double now = 0.0) {
  const long frames = static_cast<long>(seconds * hz + 0.5);
  for (long k = 0; k < frames; ++k) {
    now += 1.0 / hz;
    m.step(1.0 / hz, now);
  }
  return now;
}

TEST(DemoModel, SelectingARepresentationKeepsTheRotationAndRecordsIt) {
  DemoModel m;
  m.place(about_z(40));
  EXPECT_EQ(m.select_rep(Rep::Quaternion), "") << "already stored so: nothing to say";
  for (Rep r : {Rep::Matrix, Rep::Euler, Rep::AxisAngle, Rep::Quaternion}) {
    const std::string said = m.select_rep(r);
    EXPECT_EQ(said, "stored as " + std::string(rep_name(r)));
    EXPECT_EQ(m.rep().rep(), r);
    EXPECT_LT(angle(m.rep().rotation(), about_z(40)), 1e-12) << rep_name(r);
  }
  ASSERT_EQ(m.rep_switches().size(), 4u);
  for (const RepSwitch& s : m.rep_switches()) EXPECT_LT(angle(s.before, s.after), 1e-12);
}

TEST(DemoModel, ANonUnitQuaternionSwitchSaysWhatItKept) {
  DemoModel m;
  m.edit_quat(1.3 * about_z(30));
  const std::string said = m.select_rep(Rep::Matrix);
  EXPECT_NE(said.find("‖q‖ ≠ 1"), std::string::npos) << said;
  EXPECT_LT(angle(m.rep().rotation(), about_z(30)), 1e-12);
}

TEST(DemoModel, ADragTurnsTheStoredRotationAndIsRecorded) {
  DemoModel m;
  m.set_ball(whole_view(m));
  m.press({400, 300}, whole_view(m), false, 0.0);
  EXPECT_TRUE(m.arcball().dragging());
  for (int i = 1; i <= 10; ++i) m.move({400.0 + 10 * i, 300}, 0.01 * i);
  EXPECT_GT(angle(m.rep().rotation(), orient::identity_quat<double>()), 10 * kDeg) << "a drag right turns it";
  m.release(1.0);
  EXPECT_FALSE(m.arcball().dragging());
  ASSERT_EQ(m.drags().size(), 1u);
  EXPECT_LT(angle(m.drags()[0].before, orient::identity_quat<double>()), 1e-12);
  EXPECT_LT(angle(m.drags()[0].after, m.rep().rotation()), 1e-12);
  EXPECT_FALSE(m.spinning()) << "no fling unless asked";
  // A press and release with no motion turns nothing and records no drag.
  m.press({100, 100}, whole_view(m), false, 2.0);
  m.move({100, 100}, 2.1);
  m.release(2.2);
  EXPECT_EQ(m.drags().size(), 1u);
}

TEST(DemoModel, FlingKeepsTurningAfterAQuickRelease) {
  DemoModel m;
  ArcballPrefs p;
  p.fling = true;
  m.set_arc_prefs(p);
  m.press({400, 300}, whole_view(m), false, 0.0);
  m.move({430, 300}, 0.02);
  m.release(0.03);
  ASSERT_TRUE(m.spinning());
  const orient::Quat<double> at_release = m.rep().rotation();
  run(m, 60.0, 0.5, 0.03);
  EXPECT_GT(angle(m.rep().rotation(), at_release), 1 * kDeg) << "still turning";
  m.stop_spin();
  EXPECT_FALSE(m.spinning());
}

TEST(DemoModel, AConstrainedDragTurnsAboutOneAxis) {
  DemoModel m;
  ArcballPrefs p;
  p.constraint_set = ConstraintSet::World;
  m.set_arc_prefs(p);
  m.set_ball(whole_view(m));
  m.press({400, 200}, whole_view(m), true, 0.0);
  ASSERT_TRUE(m.arcball().constraint_axis().has_value());
  for (int i = 1; i <= 5; ++i) m.move({400.0 + 15 * i, 200.0 + 7 * i}, 0.02 * i);
  m.release(1.0);
  // The turn is about a world axis: its rotation axis is one of x, y, z.
  const orient::AxisAngle<double> aa = orient::axis_angle_from_quat(m.rep().rotation());
  const glm::dvec3 a = glm::abs(aa.axis);
  EXPECT_NEAR(std::max({a.x, a.y, a.z}), 1.0, 1e-9);
}

TEST(DemoModel, TheLagCatchesUpTheSameAtAnyFrameRate) {
  DemoModel at60, at144;
  ArcballPrefs p;
  p.lag = 0.8f;
  for (DemoModel* m : {&at60, &at144}) {
    m->set_arc_prefs(p);
    m->set_rotation(about_z(90));
    m->step(0.0, 0.0);
    EXPECT_TRUE(m->lagging()) << "the drawn rotation follows, it does not jump";
  }
  run(at60, 60.0, 0.25);
  run(at144, 144.0, 0.25);
  EXPECT_GT(angle(at60.shown(), about_z(90)), 1 * kDeg) << "still behind after 0.25 s";
  EXPECT_NEAR(angle(at60.shown(), about_z(90)), angle(at144.shown(), about_z(90)), 0.5 * kDeg);
  run(at60, 60.0, 3.0, 0.25);
  EXPECT_LT(angle(at60.shown(), about_z(90)), 1e-6);
  at144.jump_to(about_z(10));
  EXPECT_FALSE(at144.lagging()) << "jump_to draws it at once";
}

TEST(DemoModel, TheGimbalDemoReachesTheLockAndStopsWhereItIs) {
  DemoModel m;
  m.place(about_z(30));
  m.show_gimbal_rings(false);
  EXPECT_EQ(m.start_gimbal_demo(), "stored as Euler angles");
  EXPECT_EQ(m.rep().rep(), Rep::Euler);
  EXPECT_TRUE(m.gimbal_rings()) << "the demo shows the rings";
  EXPECT_TRUE(m.gimbal_demo().running());
  double now = run(m, 60.0, 2.6);
  EXPECT_EQ(m.gimbal_demo().phase, GimbalDemo::Phase::TurnFirst);
  EXPECT_TRUE(m.gimbal_status().locked);
  now = run(m, 60.0, 0.5, now);
  const orient::Vec3<double> angles = m.rep().euler().angles;
  m.stop_gimbal_demo();
  run(m, 60.0, 1.0, now);
  EXPECT_EQ(m.gimbal_demo().phase, GimbalDemo::Phase::Idle);
  EXPECT_EQ(m.rep().euler().angles, angles) << "stopped: no jump, no further motion";
}

TEST(DemoModel, ResetReturnsToTheStartSceneAndItsCamera) {
  scene::Scene s;
  s.body = scene::Orientation{"axis-angle", {0, 0, 1, 50}, true};
  DemoModel m;
  std::string note;
  m.load(s, &note);
  EXPECT_EQ(m.rep().rep(), Rep::AxisAngle) << "opened in the representation it is written in";
  EXPECT_LT(angle(m.rep().rotation(), about_z(50)), 1e-12);
  m.select_rep(Rep::Matrix);
  m.place(about_z(-70));
  m.orbit(30, 200);
  m.zoom(3);
  EXPECT_DOUBLE_EQ(m.scene().camera.pitch, 89.0) << "pitch kept within ±89°";
  EXPECT_LT(m.scene().camera.distance, s.camera.distance);
  m.reset();
  EXPECT_EQ(m.rep().rep(), Rep::Matrix) << "in the representation selected now";
  EXPECT_LT(angle(m.rep().rotation(), about_z(50)), 1e-12);
  EXPECT_EQ(m.scene().camera, s.camera);
}

TEST(DemoModel, ABodyItCannotReadChangesNothing) {
  DemoModel m;
  m.place(about_z(20));
  scene::Scene bad;
  bad.body = scene::Orientation{"euler-QXZ", {0, 0, 0}, true};  // no such sequence
  EXPECT_ANY_THROW(m.load(bad));
  EXPECT_LT(angle(m.rep().rotation(), about_z(20)), 1e-12);
}

TEST(DemoModel, EditsAreTakenAsTheyAre) {
  DemoModel m;
  m.select_rep(Rep::AxisAngle);
  m.edit_axis_angle(orient::AxisAngle<double>{{0, 0, 2}, 1.0});
  EXPECT_DOUBLE_EQ(glm::length(m.rep().axis_angle().axis), 1.0) << "r stays a unit vector";
  m.select_rep(Rep::Matrix);
  orient::Mat3<double> r = m.rep().matrix();
  r[0] *= 1.1;
  m.edit_matrix(r);
  EXPECT_GT(m.rep().orthonormality_error(), 0.1) << "no silent fix-up: the lecture's point";
  m.orthonormalize_now();
  EXPECT_LT(m.rep().orthonormality_error(), 1e-12);
  m.select_rep(Rep::Quaternion);
  m.edit_quat(orient::Quat<double>{0, 0, 0, 0});
  m.normalize_now();
  EXPECT_EQ(m.rep().quat_norm(), 0.0) << "a zero q stays";
}

TEST(DemoModel, SyncSceneWritesTheLiveOrientationAndRings) {
  DemoModel m;
  m.place(about_z(30));
  m.select_rep(Rep::Euler);
  m.sync_scene(640, 480, 1.5);
  EXPECT_EQ(m.scene().width, 640);
  EXPECT_EQ(m.scene().height, 480);
  const std::string rep = std::get<scene::Orientation>(m.scene().body).rep;
  EXPECT_EQ(rep.rfind("euler-", 0), 0u) << rep;
  EXPECT_TRUE(m.scene().overlays.gimbal_rings.show);
  m.show_gimbal_rings(false);
  m.sync_scene(640, 480, 1.5);
  EXPECT_FALSE(m.scene().overlays.gimbal_rings.show);
}

TEST(DemoModel, TheLecturePosition) {
  DemoModel m;
  EXPECT_FALSE(m.lecture().on);
  m.open_slide(5, 12.5);
  EXPECT_TRUE(m.lecture().on);
  EXPECT_EQ(m.lecture().slide, 5);
  EXPECT_DOUBLE_EQ(m.lecture().opened_at, 12.5);
  m.leave_lecture();
  EXPECT_FALSE(m.lecture().on);
  EXPECT_EQ(m.lecture().slide, 5) << "PgDn comes back to it";
}

TEST(DemoModel, TheCondPlotSpansTimeNotFrames) {
  DemoModel at60, at144;
  double now = run(at60, 60.0, 2.0);
  run(at144, 144.0, 2.0);
  // 2 s at 1/30 s a sample: ~60 either way (per frame it was 120 and 288).
  EXPECT_NEAR(static_cast<double>(at60.condition_history().size()), 2.0 / kConditionSampleS, 2.0);
  EXPECT_NEAR(static_cast<double>(at144.condition_history().size()), 2.0 / kConditionSampleS, 2.0);
  // Resting: one frame 0.5 s later adds the 0.5 s it held the value for.
  const std::size_t before = at60.condition_history().size();
  now += 0.5;
  at60.step(0.5, now);
  EXPECT_NEAR(static_cast<double>(at60.condition_history().size() - before), 0.5 / kConditionSampleS, 1.0);
  // A long rest: the plot is full, its last 8 s, not more.
  now += 100.0;
  at60.step(100.0, now);
  EXPECT_EQ(at60.condition_history().size(), kConditionSamples);
}

}  // namespace
}  // namespace app

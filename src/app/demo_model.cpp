// The demo's model (demo_model.hpp): its commands, and what moves by itself — the optional slerp
// lag, the optional fling, the gimbal-lock demonstration and the histories behind the panel's plots.
#include "app/demo_model.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "app/scene_bridge.hpp"
#include "orient/euler_sequence.hpp"
#include "orient/gimbal.hpp"
#include "orient/interpolate.hpp"
#include "orient/rotation_matrix.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"

namespace app {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
// Gimbal demo timing (seconds): into the lock, then the first angle's turn, then the third's.
constexpr double kIntoLock = 2.5, kTurn = 3.0;
constexpr double kTurnAmplitude = 50.0 * kDeg;
constexpr std::size_t kRateGainSamples = 240;
constexpr double kFlingStopsBelow = 1e-3;  // rad/s
constexpr double kReleaseStillS = 0.08;    // a release this long after the last move does not fling

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

void push(std::deque<float>& h, float v, std::size_t n) {
  h.push_back(v);
  if (h.size() > n) h.pop_front();
}

}  // namespace

glm::dmat3 camera_to_world(const scene::Camera& c) {
  // render/frame.hpp: an orbit camera at distance·(cos p cos y, cos p sin y, sin p), looking at the
  // origin, world up +z. Camera coordinates: x right, y up, z toward the viewer.
  const double yaw = glm::radians(c.yaw), pitch = glm::radians(c.pitch);
  const glm::dvec3 back{std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch)};
  const glm::dvec3 right = glm::normalize(glm::cross(-back, glm::dvec3(0.0, 0.0, 1.0)));
  const glm::dvec3 up = glm::cross(right, -back);
  return glm::dmat3(right, up, back);
}

glm::dmat3 camera_to_world(const render::Camera& c) {
  scene::Camera s;
  s.yaw = c.yaw_deg;
  s.pitch = c.pitch_deg;
  return camera_to_world(s);
}

bool DemoModel::lagging() const { return orient::dot(shown_, shown_target_) < 1.0 - 1e-12; }
bool DemoModel::spinning() const { return glm::length(spin_) > kFlingStopsBelow; }

GimbalStatus DemoModel::gimbal_status() const {
  GimbalStatus g;
  g.euler = rep_.rep() == Rep::Euler;
  const orient::GimbalAnalysis a = orient::analyze_gimbal(rep_.euler());
  g.distance_deg = a.distance / kDeg;
  g.condition = a.condition;
  g.locked = g.distance_deg <= kGimbalLockDisplayDeg;
  g.near = g.distance_deg <= kGimbalNearDeg;
  return g;
}

void DemoModel::load(const scene::Scene& s, std::string* note) {
  RepState rep = rep_;
  load_body(rep, s, note);  // (throws before anything changed)
  scene_ = start_scene_ = s;
  rep_ = rep;
  shown_ = shown_target_ = rep_.rotation();
}

std::string DemoModel::select_rep(Rep r) {
  if (rep_.rep() == r) return {};
  stop_gimbal_demo();
  const orient::Quat<double> before = rep_.rotation();
  // A matrix that is no rotation (an edited entry, drift) or a non-unit quaternion has no exact
  // counterpart in the other formats: the switch keeps its nearest rotation, and says so.
  const bool off = (rep_.rep() == Rep::Matrix && rep_.orthonormality_error() > 1e-6) ||
                   (rep_.rep() == Rep::Quaternion && std::abs(rep_.quat_norm() - 1.0) > 1e-6);
  const bool from_quat = rep_.rep() == Rep::Quaternion;
  rep_.select(r);
  rep_switches_.push_back({r, before, rep_.rotation()});
  rate_gain_history_.clear();
  std::string msg = std::string("stored as ") + std::string(rep_name(r));
  if (off) msg += from_quat ? " — ‖q‖ ≠ 1: the rotation of q/‖q‖ is kept"
                            : " — the matrix was not a rotation: its nearest rotation is kept";
  return msg;
}

void DemoModel::set_sequence(const orient::EulerSequence& seq) {
  stop_gimbal_demo();
  rep_.set_sequence(seq);
}

void DemoModel::apply_world_increment(const glm::dvec3& axis, double angle) {
  rep_.apply_world_increment(axis, angle);
  if (rep_.rep() == Rep::Euler) push(rate_gain_history_, static_cast<float>(rep_.last_euler_step().rate_gain), kRateGainSamples);
}

void DemoModel::jump_to(const orient::Quat<double>& q) {
  rep_.set_rotation(q);
  catch_up();
}

void DemoModel::catch_up() { shown_ = shown_target_ = rep_.rotation(); }

void DemoModel::place(const orient::Quat<double>& q) {
  stop_gimbal_demo();
  spin_ = glm::dvec3(0.0);
  jump_to(q);
}

void DemoModel::set_rotation(const orient::Quat<double>& q) { rep_.set_rotation(q); }

void DemoModel::edit_matrix(const orient::Mat3<double>& m) { rep_.matrix() = m; }
void DemoModel::edit_quat(const orient::Quat<double>& q) { rep_.quat() = q; }

void DemoModel::edit_axis_angle(const orient::AxisAngle<double>& a) {
  rep_.axis_angle() = a;
  const double len = glm::length(a.axis);  // r stays a unit vector
  rep_.axis_angle().axis = len > 1e-9 ? a.axis / len : glm::dvec3(1.0, 0.0, 0.0);
}

void DemoModel::edit_euler_angles(const orient::Vec3<double>& angles) {
  stop_gimbal_demo();
  rep_.euler().angles = angles;
}

void DemoModel::orthonormalize_now() { rep_.matrix() = orient::nearest_rotation(rep_.matrix()); }

void DemoModel::normalize_now() {
  orient::Quat<double>& q = rep_.quat();
  if (orient::norm(q) > 0.0) q = orient::normalized(q);  // q̂ = q / ‖q‖
}

void DemoModel::reset() {
  stop_gimbal_demo();
  spin_ = glm::dvec3(0.0);
  // Back to where the session started (the scene file's orientation, else the identity) and the
  // scene's camera, in the representation selected now.
  RepState start;
  load_body(start, start_scene_);
  rep_.set_rotation(start.rotation());
  scene_.camera = start_scene_.camera;
  shown_ = shown_target_ = rep_.rotation();
  rate_gain_history_.clear();
}

std::string DemoModel::start_gimbal_demo() {
  std::string msg = select_rep(Rep::Euler);
  spin_ = glm::dvec3(0.0);
  gimbal_rings_ = true;
  demo_.start = rep_.euler().angles;
  demo_.locked = demo_.start;
  // The middle angle goes to its nearest singular value: ±90° (Tait–Bryan), 0° or 180° (proper).
  demo_.locked[1] = orient::nearest_singular_middle_angle(rep_.sequence(), demo_.start[1]);
  demo_.phase = GimbalDemo::Phase::IntoLock;
  demo_.phase_time = 0.0;
  return msg;
}

void DemoModel::stop_gimbal_demo() { demo_.phase = GimbalDemo::Phase::Idle; }
void DemoModel::stop_spin() { spin_ = glm::dvec3(0.0); }

void DemoModel::set_arc_prefs(const ArcballPrefs& p) {
  arc_prefs_ = p;
  arcball_.set_arc_angle(p.arc_angle);
}

void DemoModel::set_ball(const BallTile& area) {
  if (arcball_.dragging()) return;  // (during a drag the ball stays the one of the tile it started in)
  const double w = area.x1 - area.x0, h = area.y1 - area.y0;
  arcball_.set_circle({area.x0 + w / 2.0, area.y0 + h / 2.0}, kBallShare * std::min(w, h));
}

// Shoemake's constraint sets, as axes in the camera coordinates of the tile pressed in.
std::array<glm::dvec3, 3> DemoModel::constraint_axes() const {
  const glm::dmat3 world_to_cam = glm::transpose(camera_to_world(ball_tile_.camera));
  const orient::Mat3<double> R = orient::matrix_from_quat(rep_.rotation());
  std::array<glm::dvec3, 3> axes{};
  for (std::size_t i = 0; i < 3; ++i) {
    glm::dvec3 a(0.0);
    a[static_cast<int>(i)] = 1.0;
    switch (arc_prefs_.constraint_set) {
      case ConstraintSet::Camera: axes[i] = a; break;
      case ConstraintSet::World: axes[i] = world_to_cam * a; break;
      case ConstraintSet::Body: axes[i] = world_to_cam * R[static_cast<int>(i)]; break;
    }
  }
  return axes;
}

void DemoModel::press(glm::dvec2 cursor, const BallTile& tile, bool constrained, double now) {
  stop_gimbal_demo();
  spin_ = glm::dvec3(0.0);
  set_ball(tile);
  ball_tile_ = tile;
  drag_now_ = {tile, {}, {}, false};
  if (constrained) {
    const auto axes = constraint_axes();
    arcball_.begin(cursor, &axes);
  } else {
    arcball_.begin(cursor);
  }
  cursor_ = cursor;
  last_drag_time_ = now;
}

void DemoModel::move(glm::dvec2 cursor, double now) {
  if (!arcball_.dragging() || cursor == cursor_) return;
  const BallRotation inc = arcball_.drag(cursor);
  const glm::dvec3 axis_world = camera_to_world(ball_tile_.camera) * inc.axis;
  if (!drag_now_.turned) {  // (at the first increment: a view sets what the drag turns in the frame of the press)
    drag_now_.before = rep_.rotation();
    drag_now_.turned = true;
  }
  apply_world_increment(axis_world, inc.angle);
  // The release velocity for fling: this increment over the time it took.
  const double elapsed = std::max(now - last_drag_time_, 1e-3);
  spin_ = axis_world * (inc.angle / elapsed);
  last_drag_time_ = now;
  cursor_ = cursor;
}

void DemoModel::release(double now) {
  if (!arcball_.dragging()) return;
  arcball_.end();
  if (drag_now_.turned) {
    drag_now_.after = rep_.rotation();
    drags_.push_back(drag_now_);
  }
  // No fling unless asked; and only if the cursor was still moving at the release.
  if (!arc_prefs_.fling || now - last_drag_time_ > kReleaseStillS) spin_ = glm::dvec3(0.0);
}

void DemoModel::orbit(double yaw_deg, double pitch_deg) {
  scene_.camera.yaw += yaw_deg;
  scene_.camera.pitch = std::clamp(scene_.camera.pitch + pitch_deg, -89.0, 89.0);
}

void DemoModel::zoom(double wheel) {
  scene_.camera.distance = std::clamp(scene_.camera.distance * std::pow(0.9, wheel), 1.5, 40.0);
}

void DemoModel::sync_scene(int width, int height, double line_scale) {
  scene_.body = orientation_of(rep_);
  scene_.width = width;
  scene_.height = height;
  scene_.line_scale = line_scale;
  const bool rings = rep_.rep() == Rep::Euler && gimbal_rings_;
  scene_.overlays.gimbal_rings.show = rings;
  scene_.overlays.gimbal_rings.sequence = rings ? orient::to_string(rep_.sequence()) : std::string();
}

void DemoModel::open_slide(int i, double now) {
  lecture_.on = true;
  lecture_.slide = i;
  lecture_.opened_at = now;
}

void DemoModel::step_gimbal_demo(double dt) {
  GimbalDemo& d = demo_;
  if (!d.running()) return;
  d.phase_time += dt;
  orient::Euler<double>& e = rep_.euler();
  switch (d.phase) {
    case GimbalDemo::Phase::IntoLock: {
      e.angles = d.start + smoothstep(d.phase_time / kIntoLock) * (d.locked - d.start);
      if (d.phase_time >= kIntoLock) {
        e.angles = d.locked;  // exactly at the singular value
        d.phase = GimbalDemo::Phase::TurnFirst;
        d.phase_time = 0.0;
      }
      break;
    }
    case GimbalDemo::Phase::TurnFirst: {
      e.angles = d.locked;
      e.angles[0] += kTurnAmplitude * std::sin(2.0 * kPi * d.phase_time / kTurn);
      if (d.phase_time >= kTurn) {
        d.phase = GimbalDemo::Phase::TurnThird;
        d.phase_time = 0.0;
      }
      break;
    }
    case GimbalDemo::Phase::TurnThird: {
      e.angles = d.locked;
      e.angles[2] += kTurnAmplitude * std::sin(2.0 * kPi * d.phase_time / kTurn);
      if (d.phase_time >= kTurn) {
        e.angles = d.locked;
        d.phase = GimbalDemo::Phase::Locked;
        d.phase_time = 0.0;
      }
      break;
    }
    default: break;
  }
}

// The Euler-rate condition number (log10, ∞ drawn at the top of the plot), sampled in time, not per
// frame: the plot spans the same seconds at 60 Hz, 144 Hz or resting (a frame every 0.5 s while
// nothing moves: the value held meanwhile).
void DemoModel::sample_condition(double now) {
  const GimbalStatus g = gimbal_status();
  const float v = static_cast<float>(std::isfinite(g.condition) ? std::log10(g.condition) : 17.0);
  const double span = kConditionSamples * kConditionSampleS;
  if (now - condition_sampled_until_ > span) condition_sampled_until_ = now - span;
  for (; condition_sampled_until_ <= now; condition_sampled_until_ += kConditionSampleS)
    push(condition_history_, v, kConditionSamples);
}

void DemoModel::step(double dt, double now) {
  step_gimbal_demo(dt);
  // Fling (only if asked): keep turning at the release velocity, slowing down over ~1.5 s.
  if (!arcball_.dragging() && spinning()) {
    const double rate = glm::length(spin_);
    apply_world_increment(spin_ / rate, rate * dt);
    spin_ *= std::exp(-dt / 1.5);
  }
  // Lag (Magnum's arcball example): the drawn rotation slerps toward the stored one, the same
  // fraction per 1/60 s whatever the frame rate.
  shown_target_ = rep_.rotation();
  if (arc_prefs_.lag <= 0.0f) {
    shown_ = shown_target_;
  } else {
    const double keep = std::pow(static_cast<double>(arc_prefs_.lag), dt * 60.0);
    shown_ = orient::slerp(shown_, shown_target_, 1.0 - keep);
  }
  sample_condition(now);
}

}  // namespace app

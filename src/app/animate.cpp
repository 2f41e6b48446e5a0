// What moves by itself: the optional slerp lag, the optional fling, the gimbal-lock demo, and the
// histories behind the panel's plots.
#include "app/animate.hpp"

#include <algorithm>
#include <cmath>

#include "app/app.hpp"
#include "orient/gimbal.hpp"
#include "orient/interpolate.hpp"
#include "orient/quaternion.hpp"

namespace app {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
// Demo timing (seconds): into the lock, then the first slider, then the third.
constexpr double kIntoLock = 2.5, kTurn = 3.0;
constexpr double kTurnAmplitude = 50.0 * kDeg;

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

void step_demo(AppState& st) {
  GimbalDemo& d = st.demo;
  if (d.phase == GimbalDemo::Phase::Idle || d.phase == GimbalDemo::Phase::Locked) return;
  d.phase_time += st.dt;
  orient::Euler<double>& e = st.rep.euler();
  switch (d.phase) {
    case GimbalDemo::Phase::IntoLock: {
      const double s = smoothstep(d.phase_time / kIntoLock);
      e.angles = d.start + s * (d.locked - d.start);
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

void push(std::deque<float>& h, float v) {
  h.push_back(v);
  if (h.size() > kConditionSamples) h.pop_front();
}

}  // namespace

void start_gimbal_demo(AppState& st) {
  if (st.rep.rep() != Rep::Euler) select_rep(st, Rep::Euler);
  st.spin = glm::dvec3(0.0);
  st.gimbal_rings = true;
  GimbalDemo& d = st.demo;
  d.start = st.rep.euler().angles;
  d.locked = d.start;
  // The middle angle goes to its nearest singular value: ±90° (Tait–Bryan), 0° or 180° (proper).
  d.locked[1] = orient::nearest_singular_middle_angle(st.rep.sequence(), d.start[1]);
  d.phase = GimbalDemo::Phase::IntoLock;
  d.phase_time = 0.0;
}

// Stops where it is: a click during the demo must not make the airplane jump.
void stop_gimbal_demo(AppState& st) { st.demo.phase = GimbalDemo::Phase::Idle; }

GimbalStatus gimbal_status(const AppState& st) {
  GimbalStatus g;
  g.euler = st.rep.rep() == Rep::Euler;
  const orient::GimbalAnalysis a = orient::analyze_gimbal(st.rep.euler());
  g.distance_deg = a.distance / kDeg;
  g.condition = a.condition;
  g.locked = g.distance_deg <= kGimbalLockDisplayDeg;
  g.near = g.distance_deg <= kGimbalNearDeg;
  return g;
}

void update_animation(AppState& st) {
  step_demo(st);

  // Fling (only if asked): keep turning at the release velocity, slowing down over ~1.5 s.
  if (!st.arcball.dragging() && glm::length(st.spin) > 1e-3) {
    const double rate = glm::length(st.spin);
    apply_world_increment(st, st.spin / rate, rate * st.dt);
    st.spin *= std::exp(-st.dt / 1.5);
  }

  // Lag (Magnum's arcball example): the drawn rotation slerps toward the stored one, the same
  // fraction per 1/60 s whatever the frame rate.
  st.shown_target = st.rep.rotation();
  if (st.arc_prefs.lag <= 0.0f) {
    st.shown = st.shown_target;
  } else {
    const double keep = std::pow(static_cast<double>(st.arc_prefs.lag), st.dt * 60.0);
    st.shown = orient::slerp(st.shown, st.shown_target, 1.0 - keep);
  }

  // Plot history: the Euler-rate condition number (log10, ∞ drawn at the top of the plot), sampled in
  // time, not per frame: the plot spans the same seconds at 60 Hz, 144 Hz or resting (a frame every
  // 0.5 s while nothing moves: the value held meanwhile).
  const GimbalStatus g = gimbal_status(st);
  const float v = static_cast<float>(std::isfinite(g.condition) ? std::log10(g.condition) : 17.0);
  const double span = kConditionSamples * kConditionSampleS;
  if (st.time - st.condition_sampled_until > span) st.condition_sampled_until = st.time - span;
  for (; st.condition_sampled_until <= st.time; st.condition_sampled_until += kConditionSampleS)
    push(st.condition_history, v);
}

}  // namespace app

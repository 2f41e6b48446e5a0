#include "app/lecture/integration_model.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "orient/euler.hpp"
#include "orient/gimbal.hpp"
#include "orient/integrate.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"
#include "orient/rotation_matrix.hpp"

namespace app::lecture {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

double angle_deg(const orient::Quat<double>& a, const orient::Quat<double>& b) {
  return orient::angle_between(orient::normalized(a), orient::normalized(b)) / kDeg;
}

bool finite(const orient::Vec3<double>& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

const std::vector<OmegaPreset>& omega_presets() {
  static const std::vector<OmegaPreset> presets{
      {"steady tumble  ω = (0.3, 1, 0.2), h = 0.02", {0.3, 1.0, 0.2}, 0.02},
      {"big steps  ω = (0.3, 1, 0.2), h = 0.1", {0.3, 1.0, 0.2}, 0.1},
      {"past the singularity  ω = (0.05, 1, 0), h = 0.05", {0.05, 1.0, 0.0}, 0.05},
      {"fast spin about z  ω = (0, 0, 3), h = 0.02", {0.0, 0.0, 3.0}, 0.02},
      {"wobbling rate  |ω| = 1.06 ± 0.8, T = 4 s", {0.3, 1.0, 0.2}, 0.02, 0.8, 4.0, {0.0, 0.0, 0.0}},
      {"precessing axis  Ω = 0.7 z, h = 0.05", {1.5, 0.0, 0.3}, 0.05, 0.0, 4.0, {0.0, 0.0, 0.7}},
  };
  return presets;
}

void IntegrationRace::reset(const orient::Quat<double>& start) {
  start_ = orient::normalized(start);
  time_ = 0;
  steps_ = 0;
  matrix_ = orient::matrix_from_quat(start_);
  quat_ = start_;
  euler_ = orient::euler_from_quat(start_, seq).euler;
  exact_ = start_;
  anchor_profile_ = profile();
  anchor_t_ = 0;
  anchor_q_ = start_;
  euler_blown_ = false;
  euler_blown_time_ = 0;
  closest_lock_deg_ = orient::gimbal_distance(euler_) / kDeg;
  max_euler_error_deg_ = 0;
  history_.clear();
  record();
}

orient::PrecessingSpin<double> IntegrationRace::profile() const {
  return {orient::Vec3<double>(omega), wobble, std::max(period, 1e-3), orient::Vec3<double>(precession)};
}

bool IntegrationRace::time_varying() const {
  return (wobble != 0.0 && glm::length(omega) > 0.0) || glm::length(precession) > 0.0;
}

glm::dvec3 IntegrationRace::omega_now() const { return glm::dvec3(profile()(time_)); }

orient::Mat3<double> IntegrationRace::quat_body() const { return orient::matrix_from_quat(quat_); }
orient::Mat3<double> IntegrationRace::euler_body() const { return orient::matrix_from_euler(euler_); }

void IntegrationRace::step(int n) {
  const orient::PrecessingSpin<double> p = profile();
  const auto same = [](const orient::PrecessingSpin<double>& a, const orient::PrecessingSpin<double>& b) {
    return a.spin == b.spin && a.wobble == b.wobble && a.period == b.period && a.precession == b.precession;
  };
  if (!same(p, anchor_profile_)) {  // edited while running: the new ω(t)'s solution through here
    anchor_profile_ = p;
    anchor_t_ = time_;
    anchor_q_ = exact_;
  }
  for (int i = 0; i < n; ++i) {
    const orient::Vec3<double> w = p(time_);  // ω(t_n), the same for every integrator
    matrix_ = orient::matrix_step(matrix_, w, h, orient::Frame::World);
    if (reorthonormalize) matrix_ = orient::reorthonormalize(matrix_);
    quat_ = orient::quat_step(quat_, w, h, orient::Frame::World);
    if (normalize) quat_ = orient::normalized(quat_);
    if (euler_.seq != seq) euler_ = orient::euler_from_quat(orient::quat_from_euler(euler_), seq).euler;
    if (!euler_blown_) {
      const orient::Vec3<double> next = orient::euler_step(euler_, w, h, orient::Frame::World);
      if (finite(next)) {
        euler_.angles = next;
      } else {  // E(a) exactly singular: the step is 0/0 — the integrator stops here
        euler_blown_ = true;
        euler_blown_time_ = time_;
      }
    }
    time_ += h;
    exact_ = p.exact(time_, anchor_t_, anchor_q_);  // closed form: no step error, no drift
    ++steps_;
    closest_lock_deg_ = std::min(closest_lock_deg_, orient::gimbal_distance(euler_) / kDeg);
  }
  record();
}

void IntegrationRace::record() {
  IntegrationSample s{};
  s.t = static_cast<float>(time_);
  s.matrix_drift = static_cast<float>(orient::matrix_drift(matrix_));
  s.quat_drift = static_cast<float>(orient::quat_drift(quat_));
  const double det = orient::determinant(matrix_);
  s.matrix_error = det > 1e-12 ? static_cast<float>(angle_deg(orient::quat_from_matrix(orient::nearest_rotation(matrix_)), exact_))
                               : 180.0f;
  s.quat_error = static_cast<float>(angle_deg(quat_, exact_));
  s.euler_error = static_cast<float>(angle_deg(orient::quat_from_euler(euler_), exact_));
  s.euler_lock_distance = static_cast<float>(orient::gimbal_distance(euler_) / kDeg);
  const orient::Vec3<double> w = profile()(time_);
  for (int i = 0; i < 3; ++i) s.omega[i] = static_cast<float>(w[i]);
  max_euler_error_deg_ = std::max(max_euler_error_deg_, static_cast<double>(s.euler_error));
  history_.push_back(s);
  // Full: the oldest quarter goes at once, so the plots' x axis moves in steps too (plot.hpp:
  // a plot scrolling by one sample a step is redrawn whole every step).
  if (history_.size() > kHistory) history_.erase(history_.begin(), history_.begin() + kHistory / 4);
}

}  // namespace app::lecture

#pragma once
// The integration race (slide "Criteria for Orientation Formats": "How suitable for
// numeric integration?"). One angular velocity ω(t) (world frame; constant, or time-varying: a
// wobbling rate and/or a precessing axis, orient::PrecessingSpin), one step h, three first-order
// integrators from orient/integrate.hpp fed the same ω(t_n) side by side, and the exact answer —
// exp(ω t) for constant ω, the PrecessingSpin closed form exp(tΩ)·exp(φ(t)ŝ) when ω varies:
//   matrix      R ← R + h [ω]× R       (re-orthonormalize toggle)  → drifts off SO(3): shears, grows
//   quaternion  q ← q + ½ h ω q        (normalize toggle)          → ‖q‖ drifts from 1
//   Euler       a ← a + h E(a)⁻¹ ω                                  → races and blows up near the lock
// Pure logic (no GL, no ImGui): unit-tested in tests/app/lecture_views_test.cpp.
#include <deque>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "orient/integrate.hpp"
#include "orient/types.hpp"

namespace app::lecture {

struct IntegrationSample {
  float t;
  float matrix_drift, quat_drift;                   // ‖RᵀR − I‖_F, |‖q‖ − 1|
  float matrix_error, quat_error, euler_error;      // degrees from the exact rotation
  float euler_lock_distance;                        // degrees of the middle angle from its singular value
  float omega[3];                                   // ω(t), world frame, rad/s
};

struct OmegaPreset {
  const char* name;
  glm::dvec3 omega;  // rad/s, world frame: the spin ω₀ (all of ω when constant)
  double h;          // step, s
  double wobble = 0.0, period = 4.0;  // ω₀'s rate oscillates by ± wobble rad/s with this period
  glm::dvec3 precession{0.0};         // Ω: ω₀'s axis precesses about it (rad/s, world)
};
const std::vector<OmegaPreset>& omega_presets();

class IntegrationRace {
 public:
  // Settings (change them, then reset() — or keep running with the new ones: the exact answer
  // then continues from where it is, as the solution of the new ω(t) through that point).
  // ω(t) = Ω + exp(tΩ)·(|ω₀| + wobble·sin(2πt/period))·ω̂₀ (orient::PrecessingSpin).
  glm::dvec3 omega{0.3, 1.0, 0.2};  // ω₀
  double wobble = 0.0;              // rad/s
  double period = 4.0;              // s
  glm::dvec3 precession{0.0};       // Ω, rad/s
  double h = 0.02;
  bool reorthonormalize = false;
  bool normalize = false;
  orient::EulerSequence seq{};

  explicit IntegrationRace(const orient::Quat<double>& start = {1, 0, 0, 0}) { reset(start); }
  void reset(const orient::Quat<double>& start);
  void reset() { reset(start_); }
  void step(int n = 1);  // n steps of h

  orient::PrecessingSpin<double> profile() const;  // ω(t) from the settings
  bool time_varying() const;                       // wobble or precession on
  glm::dvec3 omega_now() const;                    // ω(t) at time()
  double time() const { return time_; }
  long steps() const { return steps_; }
  const orient::Mat3<double>& matrix() const { return matrix_; }      // raw, drawn as is
  const orient::Quat<double>& quat() const { return quat_; }          // raw
  const orient::Euler<double>& euler() const { return euler_; }
  const orient::Quat<double>& exact() const { return exact_; }
  const orient::Quat<double>& start() const { return start_; }  // the orientation at t = 0
  orient::Mat3<double> quat_body() const;   // the slide's q → R formula on the raw q (‖q‖ ≠ 1 distorts)
  orient::Mat3<double> euler_body() const;  // identity-free: the last finite angles

  bool euler_blew_up() const { return euler_blown_; }      // non-finite angles: stopped there
  double euler_blow_up_time() const { return euler_blown_time_; }
  double closest_lock_deg() const { return closest_lock_deg_; }  // the Euler path's nearest approach
  double max_euler_error_deg() const { return max_euler_error_deg_; }
  const IntegrationSample& last() const { return history_.back(); }
  const std::deque<IntegrationSample>& history() const { return history_; }
  static constexpr std::size_t kHistory = 600;

 private:
  void record();

  orient::Quat<double> start_{1, 0, 0, 0};
  double time_ = 0;
  long steps_ = 0;
  orient::Mat3<double> matrix_{1.0};
  orient::Quat<double> quat_{1, 0, 0, 0};
  orient::Euler<double> euler_{};
  orient::Quat<double> exact_{1, 0, 0, 0};
  // The exact answer's anchor: the profile in use since anchor_t_, when exact was anchor_q_.
  orient::PrecessingSpin<double> anchor_profile_{};
  double anchor_t_ = 0;
  orient::Quat<double> anchor_q_{1, 0, 0, 0};
  bool euler_blown_ = false;
  double euler_blown_time_ = 0;
  double closest_lock_deg_ = 90;
  double max_euler_error_deg_ = 0;
  std::deque<IntegrationSample> history_;
};

}  // namespace app::lecture

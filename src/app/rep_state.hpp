#pragma once
// The orientation, stored IN the representation the user selected (slides "Criteria
// for Orientation Formats", "Rotation Matrices", "Euler Angles", "Axis-Angle Representation",
// "Quaternion Composition"). Every arcball increment is composed with that representation's own
// arithmetic, so what the lecture says about each one shows up live:
//   matrix      R ← ΔR·R                  9 numbers; drift away from RᵀR = I unless re-orthonormalized
//   quaternion  q ← Δq·q (Hamilton)       4 numbers; ‖q‖ drifts from 1 unless normalized
//   axis-angle  (r, θ) → q, Δq·q, → (r, θ)  3+1 numbers; "composition is not trivial": by conversion
//   Euler       a ← a + E(a)⁻¹ ω          3 numbers; increments through the Euler-rate relation
//               ω = E(a)·ȧ, so near the singularity (E singular) the angles race and jump.
// Pure logic: no GL, no window; unit-tested in tests/app.
#include <string_view>

#include <glm/vec3.hpp>

#include "orient/types.hpp"

namespace app {

enum class Rep { Matrix = 0, Euler = 1, AxisAngle = 2, Quaternion = 3 };
inline constexpr Rep kAllReps[] = {Rep::Matrix, Rep::Euler, Rep::AxisAngle, Rep::Quaternion};

std::string_view rep_name(Rep r);        // "rotation matrix", "Euler angles", ...
std::string_view rep_short_name(Rep r);  // "matrix", "euler", "axis-angle", "quat" (state JSON)
int rep_storage(Rep r);                  // 9, 3, 4 (3+1), 4

// What the last Euler increment did, for the panel ("the angles raced 40× faster than the plane").
struct EulerStepInfo {
  double rate_gain = 0.0;      // |Δangles| / |ω|: 1-ish far from lock, huge near it
  bool jumped = false;         // E was (numerically) singular: the angles were re-extracted instead
  int substeps = 0;
};

class RepState {
 public:
  RepState();

  Rep rep() const { return rep_; }
  // Converts the current orientation into r's storage (no visible jump: the same rotation).
  void select(Rep r);
  const orient::EulerSequence& sequence() const { return euler_.seq; }
  // Changes the Euler sequence, keeping the orientation (angles re-extracted).
  void set_sequence(const orient::EulerSequence& seq);

  // Applies a rotation increment given in WORLD coordinates (unit axis, angle in radians) with the
  // selected representation's own arithmetic (see the top of this file).
  void apply_world_increment(const glm::dvec3& axis, double angle);

  // Replaces the orientation with a rotation (e.g. R reset, a scene file, the slerp lag target).
  void set_rotation(const orient::Quat<double>& q);

  // Toggles: re-orthonormalize R after every step (polar / nearest rotation);
  // normalize q after every step.
  bool reorthonormalize = false;
  bool normalize_quat = false;

  // The stored numbers, editable by the panel. After editing call edited() so dependent state
  // (e.g. the axis' unit length) is kept sane.
  orient::Mat3<double>& matrix() { return matrix_; }
  orient::Quat<double>& quat() { return quat_; }
  orient::AxisAngle<double>& axis_angle() { return axis_angle_; }
  orient::Euler<double>& euler() { return euler_; }
  const orient::Mat3<double>& matrix() const { return matrix_; }
  const orient::Quat<double>& quat() const { return quat_; }
  const orient::AxisAngle<double>& axis_angle() const { return axis_angle_; }
  const orient::Euler<double>& euler() const { return euler_; }

  // The 3×3 the renderer draws: the stored numbers taken at face value — a drifted matrix is drawn
  // sheared, an unnormalized quaternion through the slide's formula (which assumes ‖q‖ = 1) —
  // so the drift is visible, not hidden by a silent fix-up.
  orient::Mat3<double> body_matrix() const;
  // The rotation nearest to the stored numbers (unit quaternion, w ≥ 0), for the other panels.
  orient::Quat<double> rotation() const;

  double orthonormality_error() const;  // ‖RᵀR − I‖ of the stored matrix
  double quat_norm() const;             // ‖q‖ of the stored quaternion
  const EulerStepInfo& last_euler_step() const { return euler_step_; }

 private:
  void apply_euler(const glm::dvec3& rotvec_world);

  Rep rep_ = Rep::Quaternion;
  orient::Mat3<double> matrix_;
  orient::Quat<double> quat_;
  orient::AxisAngle<double> axis_angle_;
  orient::Euler<double> euler_;
  EulerStepInfo euler_step_;
};

}  // namespace app

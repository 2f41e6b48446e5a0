#include "app/rep_state.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "orient/axis_angle.hpp"
#include "orient/compose.hpp"
#include "orient/convert.hpp"
#include "orient/euler.hpp"
#include "orient/gimbal.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"
#include "orient/rotation_matrix.hpp"

namespace app {
namespace {

using orient::Mat3;
using orient::Quat;
using orient::Vec3;

constexpr double kPi = 3.14159265358979323846;
// Euler increments are integrated in sub-steps of at most this rotation (rad), with the midpoint
// rule, so away from the singularity the angles follow the other representations to ~1e-7.
constexpr double kEulerSubstep = 0.25 * kPi / 180.0;
// A sub-step whose angles would move more than this (rad), or an E this close to singular, is
// where the rate relation breaks down: the angles are re-extracted from the rotation — they jump.
constexpr double kEulerMaxAngleStep = 30.0 * kPi / 180.0;
constexpr double kEulerSingularDet = 1e-9;

double wrap(double a) { return std::remainder(a, 2.0 * kPi); }  // (−π, π]

Quat<double> quat_of(const glm::dvec3& axis, double angle) {
  return orient::quat_from_axis_angle(orient::AxisAngle<double>{axis, angle});
}

// ΔR applied to the Euler angles by the rate relation, midpoint rule: ȧ = E(a)⁻¹ ω.
// Returns false where E is (numerically) singular or the step would race past kEulerMaxAngleStep.
bool euler_rate_step(orient::Euler<double>& e, const glm::dvec3& w, double& moved) {
  auto solve = [&](const orient::Euler<double>& at, glm::dvec3& d) {
    const Mat3<double> E = orient::euler_rate_matrix(at, orient::Frame::World);
    if (std::abs(orient::determinant(E)) < kEulerSingularDet) return false;
    d = glm::inverse(E) * w;
    return std::isfinite(d.x) && std::isfinite(d.y) && std::isfinite(d.z);
  };
  glm::dvec3 d1, d2;
  if (!solve(e, d1)) return false;
  orient::Euler<double> mid = e;
  mid.angles += 0.5 * d1;
  if (!solve(mid, d2)) return false;
  const double step = std::max({std::abs(d2.x), std::abs(d2.y), std::abs(d2.z)});
  if (step > kEulerMaxAngleStep) return false;
  e.angles += d2;
  moved += glm::length(d2);
  return true;
}

}  // namespace

std::string_view rep_name(Rep r) {
  switch (r) {
    case Rep::Matrix: return "rotation matrix";
    case Rep::Euler: return "Euler angles";
    case Rep::AxisAngle: return "axis-angle";
    case Rep::Quaternion: return "quaternion";
  }
  return "?";
}

std::string_view rep_short_name(Rep r) {
  switch (r) {
    case Rep::Matrix: return "matrix";
    case Rep::Euler: return "euler";
    case Rep::AxisAngle: return "axis-angle";
    case Rep::Quaternion: return "quat";
  }
  return "?";
}

int rep_storage(Rep r) {
  switch (r) {
    case Rep::Matrix: return 9;
    case Rep::Euler: return 3;
    case Rep::AxisAngle: return 4;
    case Rep::Quaternion: return 4;
  }
  return 0;
}

RepState::RepState()
    : matrix_(orient::identity_matrix<double>()),
      quat_(orient::identity_quat<double>()),
      axis_angle_{{1.0, 0.0, 0.0}, 0.0},
      euler_{orient::EulerSequence{}, {0.0, 0.0, 0.0}} {}

void RepState::select(Rep r) {
  const Quat<double> q = rotation();
  rep_ = r;
  set_rotation(q);
}

void RepState::set_sequence(const orient::EulerSequence& seq) {
  const Quat<double> q = rotation();
  euler_.seq = seq;
  set_rotation(q);
}

void RepState::set_rotation(const Quat<double>& q_in) {
  const Quat<double> q = orient::normalized(q_in);
  matrix_ = orient::matrix_from_quat(q);
  quat_ = q;
  axis_angle_ = orient::axis_angle_from_quat(q);
  euler_ = orient::euler_from_quat(q, euler_.seq).euler;
}

void RepState::apply_world_increment(const glm::dvec3& axis, double angle) {
  if (!(angle != 0.0) || !std::isfinite(angle)) return;
  switch (rep_) {
    case Rep::Matrix: {
      // Slide "Rotation Matrices": new rotations by matrix-matrix multiplication, R ← ΔR·R.
      const Mat3<double> dR = orient::matrix_from_axis_angle(orient::AxisAngle<double>{axis, angle});
      matrix_ = orient::compose(dR, matrix_);
      if (reorthonormalize) matrix_ = orient::reorthonormalize(matrix_);
      break;
    }
    case Rep::Quaternion: {
      // Slide "Quaternion Composition": first q, then Δq is the Hamilton product Δq·q.
      quat_ = orient::hamilton(quat_of(axis, angle), quat_);
      if (normalize_quat) quat_ = orient::normalized(quat_);
      break;
    }
    case Rep::AxisAngle: {
      // Slide "Axis-Angle Representation": "composition of rotations ... not trivial" — there is
      // no axis-angle product, so convert to quaternions, multiply, convert back.
      axis_angle_ = orient::compose(orient::AxisAngle<double>{axis, angle}, axis_angle_);
      break;
    }
    case Rep::Euler: apply_euler(axis * angle); break;
  }

}

void RepState::apply_euler(const glm::dvec3& rotvec_world) {
  const double magnitude = glm::length(rotvec_world);
  const int n = std::clamp(static_cast<int>(std::ceil(magnitude / kEulerSubstep)), 1, 4096);
  const glm::dvec3 w = rotvec_world / static_cast<double>(n);
  euler_step_ = {};
  euler_step_.substeps = n;
  double moved = 0.0;
  for (int i = 0; i < n; ++i) {
    if (euler_rate_step(euler_, w, moved)) continue;
    // At the singularity the rate relation has no answer: the only way to follow the rotation is
    // to re-extract the angles from it, and they jump.
    const orient::Euler<double> before = euler_;
    const Quat<double> target = orient::hamilton(quat_of(glm::normalize(w), glm::length(w)),
                                                 orient::quat_from_euler(euler_));
    euler_ = orient::euler_from_quat(target, euler_.seq).euler;
    moved += glm::length(euler_.angles - before.angles);
    euler_step_.jumped = true;
  }
  for (int i = 0; i < 3; ++i) euler_.angles[i] = wrap(euler_.angles[i]);
  euler_step_.rate_gain = magnitude > 0.0 ? moved / magnitude : 0.0;
}

Mat3<double> RepState::body_matrix() const {
  switch (rep_) {
    case Rep::Matrix: return matrix_;
    case Rep::Quaternion: return orient::matrix_from_quat(quat_);
    case Rep::AxisAngle: {
      const double len = glm::length(axis_angle_.axis);
      if (!(len > 0.0)) return orient::identity_matrix<double>();
      return orient::matrix_from_axis_angle(orient::AxisAngle<double>{axis_angle_.axis / len, axis_angle_.angle});
    }
    case Rep::Euler: return orient::matrix_from_euler(euler_);
  }
  return orient::identity_matrix<double>();
}

Quat<double> RepState::rotation() const {
  try {
    switch (rep_) {
      case Rep::Matrix: return orient::quat_from_matrix(orient::nearest_rotation(matrix_));
      case Rep::Quaternion: return orient::canonical(orient::normalized(quat_));
      case Rep::AxisAngle: return orient::quat_from_axis_angle(axis_angle_);
      case Rep::Euler: return orient::quat_from_euler(euler_);
    }
  } catch (const orient::InvalidRotation&) {
    // Numbers typed into the panel that are no rotation at all (a singular matrix, q = 0):
    // the other views fall back to the identity until they are fixed.
  }
  return orient::identity_quat<double>();
}

double RepState::orthonormality_error() const { return orient::orthonormality_error(matrix_); }
double RepState::quat_norm() const { return orient::norm(quat_); }

}  // namespace app

#pragma once
// Gimbal analysis of an Euler state (slide "Euler Angles"; the lecture's gimbal-lock demo).
// With angles (a1, a2, a3) and their rates, the angular velocity is ω = E(angles) · (ȧ1, ȧ2, ȧ3):
// the columns of E are the three rotation axes *as they currently point*. At gimbal lock the
// first and third axes line up, E loses rank, and no angle rates produce a rotation about the
// missing direction — integration through E⁻¹ blows up there (integrate.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "orient/euler.hpp"
#include "orient/euler_sequence.hpp"
#include "orient/rotation_matrix.hpp"
#include "orient/scalar.hpp"
#include "orient/svd3.hpp"
#include "orient/types.hpp"

namespace orient {

// The singular value of the middle angle nearest a2: ±π/2 (Tait–Bryan) or 0, π (proper, any
// multiple of π for angles outside the canonical range).
template <class T>
inline T nearest_singular_middle_angle(const EulerSequence& seq, T a2) {
  using std::round;
  if (is_proper_euler(seq)) return kPi<T> * round(a2 / kPi<T>);
  return kPi<T> * (round((a2 - kPi<T> * T(0.5)) / kPi<T>) + T(0.5));
}

// Distance (rad, ≥ 0) of the middle angle to its nearest singular value; 0 = locked.
template <class T>
inline T gimbal_distance(const Euler<T>& e) {
  using std::abs;
  return abs(e.angles[1] - nearest_singular_middle_angle(e.seq, e.angles[1]));
}

// The Euler-rate matrix E with ω = E · angle_rates, for any of the 24 conventions, ω in the
// world or the body frame. Derivation: with R = F_0 F_1 F_2 the convention's product of elementary
// rotations (euler_factor_order, euler.hpp) and F_m turning by angle n_m about axis u_m,
//   [ω]× = Ṙ Rᵀ = Σ_m ȧ_{n_m} (F_0⋯F_{m−1}) [u_m]× (F_0⋯F_{m−1})ᵀ,
// so the column of angle n_m is u_m as the factors left of it have turned it: (F_0⋯F_{m−1}) u_m,
// a column of the partial product (intrinsic ABC: e_A, R_A(a1) e_B, R_A(a1) R_B(a2) e_C;
// extrinsic abc: R_c(a3) R_b(a2) e_a, R_c(a3) e_b, e_c). In the body frame ω_body = Rᵀ ω_world.
template <class T>
inline Mat3<T> euler_rate_matrix(const Euler<T>& e, Frame frame = Frame::World) {
  const auto& ax = e.seq.axes;
  const std::array<int, 3> f = euler_factor_order(e.seq);
  Mat3<T> E(T(0));
  // left = F_0⋯F_{m−1}, built as matrix_from_euler builds R (so after the loop left == R exactly).
  Mat3<T> left(T(1));
  for (int m = 0; m < 3; ++m) {
    const Axis u = ax[f[m]];
    const SinCos<T> a = SinCosRadians{}(e.angles[f[m]]);
    E[f[m]] = left[static_cast<int>(u)];
    left = m == 0 ? elementary_matrix(u, a) : detail::times_elementary(left, u, a);
  }
  if (frame == Frame::Body) E = transpose(left) * E;
  return E;
}

// 2-norm condition number σ_max/σ_min of E (one-sided Jacobi SVD, accurate for tiny σ_min):
// exactly 1 at a2 = 0 (Tait–Bryan) or a2 = π/2 (proper), growing like 1/|cos a2| or 1/|sin a2|
// towards lock; +∞ when E is numerically singular (σ_min ≤ 4ε σ_max), i.e. at lock.
inline double euler_rate_condition(const Mat3<double>& E) {
  const Svd3<double> s = svd3(E);
  const double smax = std::max({s.sigma[0], s.sigma[1], s.sigma[2]});
  const double smin = std::min({s.sigma[0], s.sigma[1], s.sigma[2]});
  if (!(smin > 4 * std::numeric_limits<double>::epsilon() * smax)) return std::numeric_limits<double>::infinity();
  return smax / smin;
}

struct GimbalAnalysis {
  double distance = 0;        // |a2 − nearest singular value| (rad)
  double singular_value = 0;  // that singular value: ±π/2, 0 or π
  bool locked = false;        // distance ≤ kGimbalLockThreshold
  Mat3<double> rate_matrix{1.0};  // E (world frame unless asked otherwise)
  double condition = 1;       // σ_max/σ_min of E, +∞ at lock
  // At lock the first and third rotation axes coincide (the outer and inner gimbal rings line up):
  Axis first_axis = Axis::Z, third_axis = Axis::X;  // their names in the sequence
  double alignment = 0;       // cosine between those two axes as they currently point: ±1 at lock
};

inline GimbalAnalysis analyze_gimbal(const Euler<double>& e, Frame frame = Frame::World) {
  GimbalAnalysis g;
  g.singular_value = nearest_singular_middle_angle(e.seq, e.angles[1]);
  g.distance = std::abs(e.angles[1] - g.singular_value);
  g.locked = g.distance <= kGimbalLockThreshold;
  g.rate_matrix = euler_rate_matrix(e, frame);
  g.condition = euler_rate_condition(g.rate_matrix);
  g.first_axis = e.seq.axes[0];
  g.third_axis = e.seq.axes[2];
  g.alignment = detail::dot3(g.rate_matrix[0], g.rate_matrix[2]);  // columns are unit vectors
  return g;
}

}  // namespace orient

#pragma once
// A 3×3 singular value decomposition by one-sided Jacobi (Hestenes) rotations: orthogonalize the
// columns of A·V by plane rotations; then σ_i = ‖column i‖. One-sided Jacobi computes even tiny
// singular values to high *relative* accuracy (unlike eigenvalues of AᵀA, which square the
// condition number) — that matters for the Euler-rate matrix near gimbal lock (gimbal.hpp).
// Used for the polar factor (nearest_rotation) and for condition numbers. Double/float only.
#include <algorithm>
#include <cmath>
#include <limits>

#include "orient/types.hpp"

namespace orient {

template <class T>
struct Svd3 {
  Mat3<T> u;       // left singular vectors (columns); a column is 0 where σ = 0
  Vec3<T> sigma;   // singular values, not sorted
  Mat3<T> v;       // right singular vectors (columns), A = U diag(σ) Vᵀ
};

template <class T>
inline Svd3<T> svd3(const Mat3<T>& a) {
  Mat3<T> b = a;          // becomes U diag(σ)
  Mat3<T> v(T(1));        // accumulated rotations
  const T eps = std::numeric_limits<T>::epsilon();
  constexpr int kPairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (int sweep = 0; sweep < 60; ++sweep) {
    bool rotated = false;
    for (const auto& pq : kPairs) {
      const int p = pq[0], q = pq[1];
      const T alpha = glm::dot(b[p], b[p]), beta = glm::dot(b[q], b[q]), gamma = glm::dot(b[p], b[q]);
      if (gamma == T(0) || std::abs(gamma) <= eps * std::sqrt(alpha * beta)) continue;
      rotated = true;
      // The rotation that zeroes the off-diagonal entry of the 2×2 Gram matrix [[α γ][γ β]].
      const T zeta = (beta - alpha) / (T(2) * gamma);
      const T t = std::copysign(T(1), zeta) / (std::abs(zeta) + std::sqrt(T(1) + zeta * zeta));
      const T c = T(1) / std::sqrt(T(1) + t * t), s = c * t;
      const Vec3<T> bp = b[p], bq = b[q], vp = v[p], vq = v[q];
      b[p] = c * bp - s * bq;
      b[q] = s * bp + c * bq;
      v[p] = c * vp - s * vq;
      v[q] = s * vp + c * vq;
    }
    if (!rotated) break;
  }
  Svd3<T> out{Mat3<T>(T(0)), Vec3<T>(T(0)), v};
  for (int i = 0; i < 3; ++i) {
    out.sigma[i] = std::sqrt(glm::dot(b[i], b[i]));
    if (out.sigma[i] > T(0)) out.u[i] = b[i] / out.sigma[i];
  }
  return out;
}

}  // namespace orient

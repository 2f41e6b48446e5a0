#pragma once
// Wahba's problem: the rotation R minimizing Σ wᵢ ‖bᵢ − R aᵢ‖² (R takes the a's onto the b's;
// scipy's align_vectors(b, a)). With B = Σ wᵢ bᵢ aᵢᵀ = U S Vᵀ (svd3.hpp) the answer is
//   R = U diag(1, 1, d) Vᵀ,  d = det U · det V  (singular values in decreasing order),
// the determinant correction d flipping the direction of the smallest singular value so that R
// is a rotation, not a reflection (Markley 1988, "Attitude determination using vector
// observations and the singular value decomposition"). R is unique unless B has rank < 2 (fewer
// than two non-parallel pairs) or d = −1 with the two smallest singular values equal.
#include <algorithm>
#include <cmath>
#include <limits>

#include "orient/rotation_between.hpp"
#include "orient/rotation_matrix.hpp"
#include "orient/svd3.hpp"
#include "orient/types.hpp"

namespace orient {

template <class T>
struct Alignment {
  Mat3<T> rotation;
  bool unique = true;
};

// Accumulates B = Σ wᵢ bᵢ aᵢᵀ (column-major: B[c][r] += w b_r a_c).
template <class T>
class WahbaSolver {
 public:
  void add(const Vec3<T>& a, const Vec3<T>& b, T w = T(1)) {
    using std::isfinite;
    if (!(w >= T(0)) || !isfinite(w)) throw InvalidRotation("a weight must be finite and >= 0");
    for (int c = 0; c < 3; ++c) b_[c] += (w * a[c]) * b;
    total_ += w;
  }
  T total_weight() const { return total_; }
  Alignment<T> solve() const;

 private:
  Mat3<T> b_ = Mat3<T>(T(0));
  T total_ = T(0);
};

template <class T>
inline Alignment<T> WahbaSolver<T>::solve() const {
  using std::abs;
  if (!(total_ > T(0))) throw InvalidRotation("align needs at least one pair of non-zero weight");
  const Svd3<T> s = svd3(b_);
  int o[3] = {0, 1, 2};
  std::sort(o, o + 3, [&](int i, int j) { return s.sigma[i] > s.sigma[j]; });
  const T s0 = s.sigma[o[0]], s1 = s.sigma[o[1]], s2 = s.sigma[o[2]];
  const T tol = T(4) * std::numeric_limits<T>::epsilon() * s0;
  // U's columns in σ order. svd3 leaves a column zero where σ = 0, and where σ is rounding noise
  // its direction is noise too: u1 is then any unit vector ⊥ u0 (those columns multiply σ ≈ 0, so
  // any completion is an SVD). The last column is always u0 × u1: then det U = +1 and the
  // determinant correction d = det U · det V is det V alone — the same R, never a noisy u2.
  const Vec3<T> u0 = s0 > T(0) ? s.u[o[0]] : Vec3<T>(T(1), T(0), T(0));
  Vec3<T> u1 = s1 > tol ? s.u[o[1]] : detail::any_perpendicular(u0);
  u1 = u1 - detail::dot3(u0, u1) * u0;
  u1 = u1 / detail::length3(u1);
  const Vec3<T> u2 = detail::cross3(u0, u1);
  const Vec3<T> v0 = s.v[o[0]], v1 = s.v[o[1]], v2 = s.v[o[2]];
  const T d = detail::dot3(detail::cross3(v0, v1), v2) < T(0) ? T(-1) : T(1);
  Mat3<T> r(T(0));
  for (int c = 0; c < 3; ++c) r[c] = u0 * v0[c] + u1 * v1[c] + (d * v2[c]) * u2;  // R = U diag(1,1,d) Vᵀ
  Alignment<T> out{r, true};
  // Not unique: rank < 2, or a reflection to undo with two equal smallest singular values.
  const T loose = T(1e-10) * s0;
  out.unique = s1 > loose && !(d < T(0) && abs(s1 - s2) <= loose);
  return out;
}

}  // namespace orient

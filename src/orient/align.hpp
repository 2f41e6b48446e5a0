#pragma once
// Wahba's problem: the rotation R minimizing Σ wᵢ ‖bᵢ − R aᵢ‖² (R takes the a's onto the b's;
// scipy's align_vectors(b, a)). With B = Σ wᵢ bᵢ aᵢᵀ = U S Vᵀ (svd3.hpp) the answer is
//   R = U diag(1, 1, d) Vᵀ,  d = det U · det V,
// the determinant correction d flipping the direction of the smallest singular value so that R
// is a rotation, not a reflection (Markley 1988, "Attitude determination using vector
// observations and the singular value decomposition"). R is unique unless B has rank < 2 (fewer
// than two non-parallel pairs) or d = −1 with the two smallest singular values equal.
#include <algorithm>
#include <cmath>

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

namespace detail {
// svd3 leaves U's column zero where σ = 0: complete U to an orthonormal basis (any completion is
// an SVD, since those columns multiply σ = 0).
template <class T>
inline void complete_basis(Svd3<T>& s) {
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int i, int j) { return s.sigma[i] > s.sigma[j]; });
  const int i0 = order[0], i1 = order[1], i2 = order[2];
  if (!(s.sigma[i0] > T(0))) s.u = Mat3<T>(T(1));  // B = 0: nothing is known, U = I
  if (!(s.sigma[i1] > T(0))) s.u[i1] = any_perpendicular(s.u[i0]);
  if (!(s.sigma[i2] > T(0))) {
    const Vec3<T> c = cross3(s.u[i0], s.u[i1]);
    s.u[i2] = c / length3(c);
  }
}
}  // namespace detail

template <class T>
inline Alignment<T> WahbaSolver<T>::solve() const {
  using std::abs;
  if (!(total_ > T(0))) throw InvalidRotation("align needs at least one pair of non-zero weight");
  Svd3<T> s = svd3(b_);
  detail::complete_basis(s);
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int i, int j) { return s.sigma[i] > s.sigma[j]; });
  const T d = determinant(s.u) * determinant(s.v) < T(0) ? T(-1) : T(1);
  Mat3<T> ud = s.u;
  ud[order[2]] = d * ud[order[2]];
  Alignment<T> out{ud * transpose(s.v), true};
  // Not unique: rank < 2, or a reflection to undo with two equal smallest singular values.
  const T tol = T(1e-10) * s.sigma[order[0]];
  out.unique = s.sigma[order[1]] > tol && !(d < T(0) && abs(s.sigma[order[1]] - s.sigma[order[2]]) <= tol);
  return out;
}

}  // namespace orient

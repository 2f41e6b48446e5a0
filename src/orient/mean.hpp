#pragma once
// The mean of several rotations: the chordal L2 mean of Markley, Cheng, Crassidis & Oshman (2007),
// "Averaging Quaternions" — the unit q maximizing qᵀ M q with M = Σ wᵢ qᵢ qᵢᵀ, i.e. the
// eigenvector of M's largest eigenvalue (scipy's Rotation.mean). qᵢ and −qᵢ give the same qᵢ qᵢᵀ,
// so the sign of each input does not matter (slide "Quaternion Negation"); the result minimizes
// Σ wᵢ ‖R − Rᵢ‖²_F over rotations R. The 4×4 eigenproblem is solved by Jacobi (sym_eigen4.hpp).
#include <cmath>
#include <cstddef>

#include "orient/quaternion.hpp"
#include "orient/sym_eigen4.hpp"
#include "orient/types.hpp"

namespace orient {

// Accumulates M = Σ wᵢ qᵢ qᵢᵀ one rotation at a time (inputs need not be stored).
template <class T>
class ChordalMean {
 public:
  // q unit (normalize first), w ≥ 0 and finite; throws InvalidRotation otherwise.
  void add(const Quat<T>& q, T w = T(1)) {
    using std::isfinite;
    if (!(w >= T(0)) || !isfinite(w)) throw InvalidRotation("a weight must be finite and >= 0");
    const T c[4] = {q.w, q.x, q.y, q.z};
    for (int r = 0; r < 4; ++r)
      for (int k = r; k < 4; ++k) m_[r][k] += w * c[r] * c[k];
    total_ += w;
    ++count_;
  }
  std::size_t count() const { return count_; }
  T total_weight() const { return total_; }

  struct Result {
    Quat<T> mean;   // canonical (w ≥ 0)
    T gap;          // (λ₁ − λ₂) / λ₁ of M: 0 when the mean is not unique
  };

  // Throws InvalidRotation when nothing (or only zero weight) was added.
  Result result() const {
    using std::abs;
    if (!(total_ > T(0))) throw InvalidRotation("the mean needs at least one rotation of non-zero weight");
    Sym4<T> m = m_;
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < r; ++k) m[r][k] = m[k][r];
    const Eigen4<T> e = eigen_symmetric4(m);
    int top = 0;
    for (int k = 1; k < 4; ++k)
      if (e.values[k] > e.values[top]) top = k;
    T second = T(-1) / T(0);
    for (int k = 0; k < 4; ++k)
      if (k != top && e.values[k] > second) second = e.values[k];
    const Quat<T> q{e.vectors[0][top], e.vectors[1][top], e.vectors[2][top], e.vectors[3][top]};
    return {canonical(normalized(q)), (e.values[top] - second) / e.values[top]};
  }

 private:
  Sym4<T> m_{};  // upper triangle only
  T total_ = T(0);
  std::size_t count_ = 0;
};

}  // namespace orient

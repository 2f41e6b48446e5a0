#pragma once
// Eigen-decomposition of a symmetric 4×4 matrix by the cyclic Jacobi method: plane rotations
// J_pq chosen to zero one off-diagonal entry at a time, A ← Jᵀ A J, V ← V J, until A is
// diagonal. Quadratically convergent and backward stable: every eigenvector is orthonormal to
// rounding and the eigenvalues are exact to a few ulps of ‖A‖ — what the chordal mean (mean.hpp)
// needs from the 4×4 matrix Σ wᵢ qᵢ qᵢᵀ. Double/float only.
#include <array>
#include <cmath>
#include <limits>

namespace orient {

template <class T>
using Sym4 = std::array<std::array<T, 4>, 4>;  // a[r][c], symmetric

template <class T>
struct Eigen4 {
  std::array<T, 4> values;  // not sorted
  Sym4<T> vectors;          // vectors[r][k]: column k is the eigenvector of values[k]
};

namespace detail {
// One Jacobi rotation in the plane (p, q): t = tan φ is the smaller root of t² + 2θt − 1 = 0,
// θ = (a_qq − a_pp) / (2 a_pq), which zeroes a_pq (Golub & Van Loan, "Matrix Computations", §8.5).
template <class T>
inline void jacobi_rotate(Sym4<T>& a, Sym4<T>& v, int p, int q) {
  using std::abs;
  using std::sqrt;
  const T apq = a[p][q];
  const T theta = (a[q][q] - a[p][p]) / (T(2) * apq);
  const T t = abs(theta) > T(1e150) ? T(0.5) / theta
                                    : std::copysign(T(1), theta) / (abs(theta) + sqrt(theta * theta + T(1)));
  const T c = T(1) / sqrt(t * t + T(1)), s = t * c;
  for (int k = 0; k < 4; ++k) {
    if (k == p || k == q) continue;
    const T akp = a[k][p], akq = a[k][q];
    a[k][p] = a[p][k] = c * akp - s * akq;
    a[k][q] = a[q][k] = s * akp + c * akq;
  }
  a[p][p] -= t * apq;
  a[q][q] += t * apq;
  a[p][q] = a[q][p] = T(0);
  for (int k = 0; k < 4; ++k) {
    const T vkp = v[k][p], vkq = v[k][q];
    v[k][p] = c * vkp - s * vkq;
    v[k][q] = s * vkp + c * vkq;
  }
}
}  // namespace detail

template <class T>
inline Eigen4<T> eigen_symmetric4(Sym4<T> a) {
  using std::abs;
  Sym4<T> v{};
  for (int i = 0; i < 4; ++i) v[i][i] = T(1);
  const T eps = std::numeric_limits<T>::epsilon();
  for (int sweep = 0; sweep < 64; ++sweep) {
    bool rotated = false;
    for (int p = 0; p < 3; ++p)
      for (int q = p + 1; q < 4; ++q) {
        // Negligible against both diagonal entries: dropping it changes the eigenvalues by less
        // than their rounding (and an exact zero needs no rotation at all).
        const T apq = abs(a[p][q]);
        if (apq == T(0) || apq <= eps * eps * (abs(a[p][p]) + abs(a[q][q]))) {
          a[p][q] = a[q][p] = T(0);
          continue;
        }
        detail::jacobi_rotate(a, v, p, q);
        rotated = true;
      }
    if (!rotated) break;
  }
  return {{a[0][0], a[1][1], a[2][2], a[3][3]}, v};
}

}  // namespace orient

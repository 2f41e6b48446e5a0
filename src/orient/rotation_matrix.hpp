#pragma once
// Rotation matrices (slide "Rotation Matrices"): nine numbers, columns = the orthonormal rotated
// basis u, v, w. "New rotations are obtained by matrix-matrix multiplication; vectors are rotated
// by matrix-vector multiplication."
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <type_traits>

#include "orient/scalar.hpp"
#include "orient/svd3.hpp"
#include "orient/types.hpp"

namespace orient {

template <class T>
inline Mat3<T> identity_matrix() {
  return Mat3<T>(T(1));
}

namespace detail {
#if defined(__GNUC__) && defined(__SSE2__)
// R2·R1 for double, the same 27 multiplications and 18 additions in the same order as the generic
// product (each entry Σ_k R2[k][r]·R1[c][k] summed k = 0, 1, 2 — bit-identical results, checked in
// matrix_test), laid out column by column: rows 0 and 1 of a result column are one 2-lane vector,
//   (out[c][0], out[c][1]) = (R2[0][0..1])·R1[c][0] + (R2[1][0..1])·R1[c][1] + (R2[2][0..1])·R1[c][2],
// row 2 is scalar. So 9 SIMD + 9 scalar multiplies instead of GCC's auto-vectorized form of
// glm's operator*, which shuffles lanes and spills. Every input is read before the first store,
// so a result written over an input (NRVO into an aliasing destination) changes nothing.
typedef double M2d __attribute__((vector_size(16)));
inline Mat3<double> product_simd(const Mat3<double>& r2, const Mat3<double>& r1) {
  const double* a = &r2[0][0];
  const double* b = &r1[0][0];
  M2d a0, a1, a2;  // rows 0–1 of R2's columns
  std::memcpy(&a0, a + 0, 16);
  std::memcpy(&a1, a + 3, 16);
  std::memcpy(&a2, a + 6, 16);
  const double a02 = a[2], a12 = a[5], a22 = a[8];  // row 2
  M2d top[3];
  double bottom[3];
  for (int c = 0; c < 3; ++c) {
    const double x = b[3 * c], y = b[3 * c + 1], z = b[3 * c + 2];
    const M2d bx = {x, x}, by = {y, y}, bz = {z, z};
    top[c] = a0 * bx + a1 * by + a2 * bz;
    bottom[c] = a02 * x + a12 * y + a22 * z;
  }
  Mat3<double> out;
  double* o = &out[0][0];
  for (int c = 0; c < 3; ++c) {
    std::memcpy(o + 3 * c, &top[c], 16);
    o[3 * c + 2] = bottom[c];
  }
  return out;
}
#endif
}  // namespace detail

// Matrix·matrix (27 multiplications, 18 additions): the generic product for any scalar (what
// op_count_test counts on orient::Counted), the SIMD arrangement of the same arithmetic for double.
template <class T>
inline Mat3<T> product(const Mat3<T>& a, const Mat3<T>& b) {
#if defined(__GNUC__) && defined(__SSE2__)
  if constexpr (std::is_same_v<T, double>) {
    return detail::product_simd(a, b);
  } else
#endif
  {
    return a * b;
  }
}

// First R1, then R2: R2·R1 (27 multiplications, 18 additions — counted in op_count_test).
template <class T>
inline Mat3<T> compose(const Mat3<T>& r2, const Mat3<T>& r1) {
  return product(r2, r1);
}

// Matrix·vector: 9 multiplications, 6 additions.
template <class T>
inline Vec3<T> rotate(const Mat3<T>& r, const Vec3<T>& v) {
  return r * v;
}

template <class T>
inline Mat3<T> transpose(const Mat3<T>& m) {
  Mat3<T> t(T(0));
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) t[c][r] = m[r][c];
  return t;
}

// The inverse of a rotation is its transpose (orthonormal columns).
template <class T>
inline Mat3<T> inverse(const Mat3<T>& r) {
  return transpose(r);
}

template <class T>
inline T determinant(const Mat3<T>& m) {
  return detail::dot3(m[0], detail::cross3(m[1], m[2]));
}

// [ω]×, the cross-product matrix: [ω]× x = ω × x (used by integrate.hpp).
template <class T>
inline Mat3<T> skew(const Vec3<T>& w) {
  Mat3<T> m(T(0));
  m[1][0] = -w.z; m[2][0] = w.y;   // row 0: ( 0  -z   y)
  m[0][1] = w.z;  m[2][1] = -w.x;  // row 1: ( z   0  -x)
  m[0][2] = -w.y; m[1][2] = w.x;   // row 2: (-y   x   0)
  return m;
}

// ‖RᵀR − I‖_F: how far the columns are from orthonormal (0 for an exact rotation).
template <class T>
inline T orthonormality_error(const Mat3<T>& m) {
  using std::sqrt;
  T sum = T(0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const T d = detail::dot3(m[i], m[j]) - (i == j ? T(1) : T(0));
      sum = sum + d * d;
    }
  return sqrt(sum);
}

// Throws InvalidRotation unless m is finite, ‖RᵀR − I‖_F ≤ tol and det(m) > 0, with a message
// that gives the measured figure, e.g. "matrix is not a rotation: ‖RᵀR−I‖ = 3.2e-02 (> 1e-06)".
inline void validate_rotation_matrix(const Mat3<double>& m, double tol = 1e-6) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(m[c][r])) throw InvalidRotation("matrix has a non-finite entry");
  char buf[160];
  const double err = orthonormality_error(m);
  if (!(err <= tol)) {
    std::snprintf(buf, sizeof buf, "matrix is not a rotation: \u2016R\u1d40R\u2212I\u2016 = %.2g (> %.0e)", err, tol);
    throw InvalidRotation(buf);
  }
  const double det = determinant(m);
  if (!(det > 0)) {
    std::snprintf(buf, sizeof buf, "matrix is a reflection, not a rotation: det = %.17g", det);
    throw InvalidRotation(buf);
  }
}

// The nearest rotation in the Frobenius norm = the orthogonal polar factor U Vᵀ of m = U Σ Vᵀ
// (not Gram–Schmidt, which favours the first column). Throws InvalidRotation if m is singular,
// non-finite, or has det < 0 (the nearest orthogonal matrix would then be a reflection).
inline Mat3<double> nearest_rotation(const Mat3<double>& m) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(m[c][r])) throw InvalidRotation("matrix has a non-finite entry");
  const double det = determinant(m);
  if (det < 0) {
    char buf[120];
    std::snprintf(buf, sizeof buf, "matrix has det = %.6g < 0: the nearest orthogonal matrix is a reflection", det);
    throw InvalidRotation(buf);
  }
  const Svd3<double> s = svd3(m);
  const double smax = std::max({s.sigma[0], s.sigma[1], s.sigma[2]});
  const double smin = std::min({s.sigma[0], s.sigma[1], s.sigma[2]});
  if (!(smin > 1e-14 * smax)) throw InvalidRotation("matrix is singular: no nearest rotation");
  return s.u * transpose(s.v);
}

// Cheap re-orthonormalization for an almost-rotation (e.g. after an integration step): the
// Björck–Bowie iteration X ← X (3I − XᵀX)/2 converges quadratically to the same polar factor as
// nearest_rotation; falls back to the SVD when X is far from orthonormal.
inline Mat3<double> reorthonormalize(const Mat3<double>& m) {
  if (!(orthonormality_error(m) < 0.5)) return nearest_rotation(m);
  Mat3<double> x = m;
  for (int it = 0; it < 8 && orthonormality_error(x) > 1e-15; ++it)
    x = 0.5 * x * (3.0 * Mat3<double>(1.0) - transpose(x) * x);
  return x;
}

}  // namespace orient

#pragma once
// Quaternion arithmetic exactly as on the lecture's slides. Rotations are unit quaternions;
// functions that need a unit input say so, and normalized() throws InvalidRotation for zero.
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

#include "orient/scalar.hpp"
#include "orient/types.hpp"

namespace orient {

template <class T>
inline Quat<T> identity_quat() {
  return {T(1), T(0), T(0), T(0)};
}

template <class T>
inline Vec3<T> vector_part(const Quat<T>& q) {
  return Vec3<T>(q.x, q.y, q.z);
}

template <class T>
inline Quat<T> make_quat(T w, const Vec3<T>& v) {
  return {w, v.x, v.y, v.z};
}

// Slide "Quaternion Operations": a quaternion adds and scales like a 4-vector.
template <class T>
inline Quat<T> operator+(const Quat<T>& a, const Quat<T>& b) {
  return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
inline Quat<T> operator-(const Quat<T>& a, const Quat<T>& b) {
  return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
inline Quat<T> operator*(T s, const Quat<T>& q) {
  return {s * q.w, s * q.x, s * q.y, s * q.z};
}

// Slide "Quaternion Negation": -q is the same rotation (angle 2π − θ about −r).
template <class T>
inline Quat<T> negate(const Quat<T>& q) {
  return {-q.w, -q.x, -q.y, -q.z};
}
template <class T>
inline Quat<T> operator-(const Quat<T>& q) {
  return negate(q);
}

template <class T>
inline T dot(const Quat<T>& a, const Quat<T>& b) {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

// Slide "Quaternion Normalization": ‖q‖ = sqrt(w² + x² + y² + z²).
template <class T>
inline T norm(const Quat<T>& q) {
  using std::sqrt;
  return sqrt(dot(q, q));
}

// q / ‖q‖. Throws InvalidRotation("zero-length quaternion") for q = 0 and for non-finite input.
template <class T>
inline Quat<T> normalized(const Quat<T>& q) {
  using std::isfinite;
  const T n = norm(q);
  if (!(n > T(0)) || !isfinite(n)) throw InvalidRotation(n > T(0) ? "non-finite quaternion" : "zero-length quaternion");
  const T inv = T(1) / n;
  return inv * q;
}

namespace detail {
// q / ‖q‖, skipping the square root and division when q is already unit to rounding (the usual
// case): inputs of any norm are accepted, unit ones cost one dot product.
template <class T>
inline Quat<T> as_unit(const Quat<T>& q) {
  using std::abs;
  const T n2 = dot(q, q);
  if (abs(n2 - T(1)) <= T(4) * T(std::numeric_limits<double>::epsilon())) return q;
  return normalized(q);
}
}  // namespace detail

// Slide "Quaternion Composition": first q1, then q2 is
//   q2 q1 = (w1 w2 − v1·v2,  w1 v2 + w2 v1 + v2 × v1)
// with the dot and cross products written out per component (p = q2, q = q1):
//   w = pw qw − px qx − py qy − pz qz          (w1 w2 − v1·v2)
//   x = pw qx + px qw + py qz − pz qy          (w2 v1 + w1 v2 + (v2 × v1)_x), etc.
// exactly the slide's 16 multiplications and 12 additions (tests/orient/op_count_test.cpp counts
// them). Each component is summed as two pairs, (a ± b) ± (c ± d): the grouping that the SIMD
// form below computes, so that compose() of doubles is this very arithmetic, bit for bit.
template <class T>
inline Quat<T> hamilton(const Quat<T>& q2, const Quat<T>& q1) {
  const Quat<T>& p = q2;
  const Quat<T>& q = q1;
  return {(p.w * q.w - p.x * q.x) - (p.y * q.y + p.z * q.z),
          (p.w * q.x - p.z * q.y) + (p.y * q.z + p.x * q.w),
          (p.w * q.y + p.z * q.x) - (p.x * q.z - p.y * q.w),
          (p.w * q.z + p.x * q.y) + (p.z * q.w - p.y * q.x)};
}

namespace detail {
#if defined(__GNUC__) && defined(__SSE2__)
// hamilton(p, q) for double in two 2-lane vectors (w, x) and (y, z): 8 SIMD multiplies, 6 SIMD
// additions, 2 sign flips (exclusive-ors) and 5 shuffles — on plain SSE2 (x86-64 baseline) one
// shuffle fewer than the usual "broadcast every p component, swap q's halves" arrangement (6) and
// two fewer than Eigen's (7), since q's (qx, qy) pair comes from an unaligned load:
//   (w, x) = (pw·(qw, qx) − (px, pz)·(qx, qy)) + (−, +)·(py·(qy, qz) + (pz, px)·(qz, qw))
//   (y, z) = (pw·(qy, qz) + (pz, px)·(qx, qy)) + (−, +)·((px, pz)·(qz, qw) − py·(qw, qx))
// Lane by lane these are hamilton()'s operations in hamilton()'s order (a + (−b) is a − b
// exactly), so the result is bit-identical (op_count_test checks it on general inputs).
// Only worth it for operands that sit in memory (compose() of stored rotations): an operand just
// built from scalars (rotate_naive's (0, v), a conjugate) would stall the 16-byte loads on
// store-to-load forwarding, so hamilton() itself stays scalar and compose() uses this.
typedef double V2d __attribute__((vector_size(16)));
typedef long long V2i __attribute__((vector_size(16)));
inline V2d negate_lane0(V2d v) {
  const V2i sign = {static_cast<long long>(0x8000000000000000ull), 0};
  return reinterpret_cast<V2d>(reinterpret_cast<V2i>(v) ^ sign);
}
// Lanes i and j of (a, b): __builtin_shufflevector compiles in Clang and in GCC ≥ 12 (one shuffle
// instruction either way); older GCC has only __builtin_shuffle with a mask vector.
#if defined(__has_builtin)
#if __has_builtin(__builtin_shufflevector)
#define ORIENT_HAS_SHUFFLEVECTOR 1
#endif
#endif
#ifdef ORIENT_HAS_SHUFFLEVECTOR
#define ORIENT_SHUFFLE(a, b, i, j) __builtin_shufflevector(a, b, i, j)
#else
#define ORIENT_SHUFFLE(a, b, i, j) __builtin_shuffle(a, b, V2i{i, j})
#endif
inline V2d load_pair(const Quat<double>& q, int offset_bytes) {
  V2d v;
  std::memcpy(&v, reinterpret_cast<const char*>(&q) + offset_bytes, 16);
  return v;
}
inline Quat<double> hamilton_simd(const Quat<double>& p, const Quat<double>& q) {
  const V2d p_wx = load_pair(p, 0), p_yz = load_pair(p, 16);
  const V2d q_wx = load_pair(q, 0), q_xy = load_pair(q, 8), q_yz = load_pair(q, 16);
  // Lanes numbered across both operands: (a0, a1, b0, b1).
  const V2d pw = ORIENT_SHUFFLE(p_wx, p_wx, 0, 0), py = ORIENT_SHUFFLE(p_yz, p_yz, 0, 0);
  const V2d p_xz = ORIENT_SHUFFLE(p_wx, p_yz, 1, 3), p_zx = ORIENT_SHUFFLE(p_yz, p_wx, 1, 3);
  const V2d q_zw = ORIENT_SHUFFLE(q_yz, q_wx, 1, 2);
  const V2d wx = (pw * q_wx - p_xz * q_xy) + negate_lane0(py * q_yz + p_zx * q_zw);
  const V2d yz = (pw * q_yz + p_zx * q_xy) + negate_lane0(p_xz * q_zw - py * q_wx);
  Quat<double> r;
  std::memcpy(reinterpret_cast<char*>(&r), &wx, 16);
  std::memcpy(reinterpret_cast<char*>(&r) + 16, &yz, 16);
  return r;
}
#undef ORIENT_SHUFFLE
#undef ORIENT_HAS_SHUFFLEVECTOR
#endif
}  // namespace detail

// q2 * q1 == hamilton(q2, q1): "first q1, then q2" — order matters (slide "Quaternion Composition").
template <class T>
inline Quat<T> operator*(const Quat<T>& q2, const Quat<T>& q1) {
  return hamilton(q2, q1);
}

// Slide "Quaternion Inverse": for a unit quaternion q⁻¹ = (w, −v) ("inverting a quaternion is fast").
template <class T>
inline Quat<T> conjugate(const Quat<T>& q) {
  return {q.w, -q.x, -q.y, -q.z};
}

// General inverse conj(q)/‖q‖² (equal to conjugate for unit q). Throws for q = 0.
template <class T>
inline Quat<T> inverse(const Quat<T>& q) {
  const T n2 = dot(q, q);
  if (!(n2 > T(0))) throw InvalidRotation("zero-length quaternion has no inverse");
  return (T(1) / n2) * conjugate(q);
}

// Slide "Rotating Vectors with Quaternions": v' = q (0, v) q⁻¹, literally two Hamilton products
// (q unit, so q⁻¹ = conjugate). Kept to show what the optimized form saves.
template <class T>
inline Vec3<T> rotate_naive(const Quat<T>& q, const Vec3<T>& v) {
  const Quat<T> p = hamilton(hamilton(q, make_quat(T(0), v)), conjugate(q));
  return vector_part(p);
}

// The same product simplified (q unit, r = vector part):
//   v' = v + 2w (r × v) + 2 r × (r × v) = v + w t + r × t  with  t = 2 (r × v).
// Fewer operations than two Hamilton products, and it never forms the scalar part.
template <class T>
inline Vec3<T> rotate(const Quat<T>& q, const Vec3<T>& v) {
  const Vec3<T> r = vector_part(q);
  const Vec3<T> c = detail::cross3(r, v);
  const Vec3<T> t(c.x + c.x, c.y + c.y, c.z + c.z);  // 2(r × v) as additions
  const Vec3<T> rt = detail::cross3(r, t);
  return Vec3<T>(v.x + q.w * t.x + rt.x, v.y + q.w * t.y + rt.y, v.z + q.w * t.z + rt.z);
}

// The angle in [0, π] of the rotation taking qa to qb (unit inputs): the angle of qa⁻¹ qb, as
// 2·atan2(‖vector part‖, |scalar part|) — accurate for tiny and for near-π differences alike,
// and the same for q and −q.
template <class T>
inline T angle_between(const Quat<T>& qa, const Quat<T>& qb) {
  using std::abs;
  using std::atan2;
  const Quat<T> d = hamilton(conjugate(qa), qb);
  return T(2) * atan2(detail::length3(vector_part(d)), abs(d.w));
}

// One representative of {q, −q}: w > 0, or if w == 0 the first non-zero of x, y, z positive.
// This is what every conversion to a quaternion returns and what the calculator prints.
template <class T>
inline Quat<T> canonical(const Quat<T>& q) {
  bool flip;
  if (q.w != T(0)) flip = q.w < T(0);
  else if (q.x != T(0)) flip = q.x < T(0);
  else if (q.y != T(0)) flip = q.y < T(0);
  else flip = q.z < T(0);
  return flip ? negate(q) : q;
}

}  // namespace orient

#pragma once
// Quaternion arithmetic exactly as on the lecture's slides. Rotations are unit quaternions;
// functions that need a unit input say so, and normalized() throws InvalidRotation for zero.
#include <cmath>
#include <cstring>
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
#if defined(__GNUC__) && defined(__SSE2__)
// The same 16 multiplications and 12 additions for double, arranged in two 2-lane vectors
// (w, x) and (y, z) so they run as 8 SIMD multiplies (the arrangement Eigen uses):
//   (w, x) = pw·(qw, qx) − pz·(qz, qy) + (−1, +1)·(px·(qx, qw) + py·(qy, qz))
//   (y, z) = pw·(qy, qz) + pz·(qx, qw) + (+1, −1)·(py·(qw, qx) − px·(qz, qy))
// Sign flips are exclusive-ors of the sign bit. Agrees with the scalar form to rounding.
// Only worth it for operands that sit in memory (compose() of stored rotations): an operand just
// built from scalars (rotate_naive's (0, v), a conjugate) would stall the 16-byte loads on
// store-to-load forwarding, so hamilton() itself stays scalar and compose() uses this.
typedef double V2d __attribute__((vector_size(16)));
typedef long long V2i __attribute__((vector_size(16)));
inline Quat<double> hamilton_simd(const Quat<double>& p, const Quat<double>& q) {
  const V2i sign0 = {static_cast<long long>(0x8000000000000000ull), 0};
  const V2i sign1 = {0, static_cast<long long>(0x8000000000000000ull)};
  const V2i swap = {1, 0};
  V2d a, b;  // (qw, qx), (qy, qz), loaded as 16-byte pairs
  std::memcpy(&a, reinterpret_cast<const char*>(&q), 16);
  std::memcpy(&b, reinterpret_cast<const char*>(&q) + 16, 16);
  const V2d as = __builtin_shuffle(a, swap), bs = __builtin_shuffle(b, swap);
  const V2d pw = {p.w, p.w}, px = {p.x, p.x}, py = {p.y, p.y}, pz = {p.z, p.z};
  const V2d wx = (pw * a - pz * bs) + reinterpret_cast<V2d>(reinterpret_cast<V2i>(px * as + py * b) ^ sign0);
  const V2d yz = (pw * b + pz * as) + reinterpret_cast<V2d>(reinterpret_cast<V2i>(py * a - px * bs) ^ sign1);
  Quat<double> r;
  std::memcpy(reinterpret_cast<char*>(&r), &wx, 16);
  std::memcpy(reinterpret_cast<char*>(&r) + 16, &yz, 16);
  return r;
}
#endif
}  // namespace detail

// Slide "Quaternion Composition": first q1, then q2 is
//   q2 q1 = (w1 w2 − v1·v2,  w1 v2 + w2 v1 + v2 × v1)
// with the dot and cross products written out per component (p = q2, q = q1):
//   w = pw qw − px qx − py qy − pz qz          (w1 w2 − v1·v2)
//   x = pw qx + px qw + py qz − pz qy          (w2 v1 + w1 v2 + (v2 × v1)_x), etc.
// exactly the slide's 16 multiplications and 12 additions (tests/orient/op_count_test.cpp counts
// them); spelled out like this the compiler pairs the lanes into SIMD as well as GLM's does.
template <class T>
inline Quat<T> hamilton(const Quat<T>& q2, const Quat<T>& q1) {
  const Quat<T>& p = q2;
  const Quat<T>& q = q1;
  return {p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z,
          p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
          p.w * q.y + p.y * q.w + p.z * q.x - p.x * q.z,
          p.w * q.z + p.z * q.w + p.x * q.y - p.y * q.x};
}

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

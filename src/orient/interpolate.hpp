#pragma once
// Interpolating rotations (slides "Interpolating Rotations" and "Quaternion Interpolations").
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "orient/axis_angle.hpp"
#include "orient/euler.hpp"
#include "orient/quaternion.hpp"
#include "orient/scalar.hpp"
#include "orient/types.hpp"

namespace orient {

// Slide "Interpolating Rotations": (1 − t) M1 + t M2 — the slide's "NO!". Returned raw, so the
// demo and `orientlab interpolate --method matrix-lerp` can show it is not a rotation.
template <class T>
inline Mat3<T> matrix_lerp(const Mat3<T>& a, const Mat3<T>& b, T t) {
  return (T(1) - t) * a + t * b;
}

// Lerp of the three angles (same convention for both ends; the result has a's convention).
template <class T>
inline Euler<T> euler_lerp(const Euler<T>& a, const Euler<T>& b, T t) {
  return {a.seq, (T(1) - t) * a.angles + t * b.angles};
}

// Lerp of the *canonical* angles of seq extracted from qa and qb (what `--method euler-lerp` does):
// it takes the long way round whenever an angle wraps at ±π — that is the lesson.
template <class T>
inline Euler<T> euler_lerp(const Quat<T>& qa, const Quat<T>& qb, T t, const EulerSequence& seq) {
  return euler_lerp(euler_from_quat(qa, seq).euler, euler_from_quat(qb, seq).euler, t);
}

// Raw 4-vector lerp (1 − t) qA + t qB, not normalized (slide "Quaternion Operations").
template <class T>
inline Quat<T> lerp(const Quat<T>& qa, const Quat<T>& qb, T t) {
  return (T(1) - t) * qa + t * qb;
}

namespace detail {
// sin(x)/x, with its Taylor series where the quotient would be 0/0 or lose digits.
template <class T>
inline T sinc(T x) {
  using std::abs;
  using std::sin;
  if (abs(x) < T(1e-4)) {
    const T x2 = x * x;
    return T(1) - x2 / T(6) + x2 * x2 / T(120);
  }
  return sin(x) / x;
}

// A unit quaternion orthogonal (as a 4-vector) to unit q.
template <class T>
inline Quat<T> perpendicular(const Quat<T>& q) {
  return {-q.x, q.w, -q.z, q.y};
}
}  // namespace detail

// Slide "Quaternion Interpolations" (LERP, normalized: NLERP). Inputs of any non-zero norm are
// normalized first. With shortest, qB is negated when qA·qB < 0 so the path is the shorter arc.
// Throws InvalidRotation when the blend is zero (antipodal inputs, t = ½, not shortest).
template <class T>
inline Quat<T> nlerp(const Quat<T>& qa_in, const Quat<T>& qb_in, T t, bool shortest = true) {
  const Quat<T> qa = detail::as_unit(qa_in);
  Quat<T> qb = detail::as_unit(qb_in);
  if (shortest && dot(qa, qb) < T(0)) qb = negate(qb);
  const Quat<T> m = lerp(qa, qb, t);
  // Antipodal ends at t = ½ blend to (numerically) zero: no direction is defined there.
  if (!(norm(m) > T(64) * T(std::numeric_limits<double>::epsilon())))
    throw InvalidRotation("nlerp of antipodal quaternions at t = 1/2 is undefined");
  return normalized(m);
}

namespace detail {
// The angle θ between unit quaternions qA, qB as 4-vectors with c = qA·qB ≥ 0 (θ ≤ π/2), with its
// sine and cosine, each from the formula that keeps every digit there:
//   * c < 0.7 (θ > 0.79): θ = acos(c), sin θ = √((1 − c)(1 + c)) — acos is well conditioned
//     there (|acos′(c)| = 1/sin θ < 1.5), and 1 − c has no cancellation;
//   * c ≥ 0.7: acos(c) would lose ~1e-8 rad near θ = 0 (1 − c cancels), so θ comes from the chord:
//     ‖qA − qB‖ = 2 sin(θ/2) = 2s with s < 0.39, θ = 2 asin(s), sin θ = 2s√(1 − s²),
//     cos θ = 1 − 2s².
// The first is the usual case for random pairs, and costs no square root before the acos.
template <class T>
struct ArcAngle {
  T theta, sin, cos;
};

template <class T>
inline ArcAngle<T> arc_angle(const Quat<T>& qa, const Quat<T>& qb, T c) {
  using std::acos;
  using std::asin;
  using std::sqrt;
  if (c < T(0.7)) return {acos(c), sqrt((T(1) - c) * (T(1) + c)), c};
  const Quat<T> chord = qa - qb;
  const T s = T(0.5) * sqrt(dot(chord, chord));  // sin(θ/2)
  return {T(2) * asin(s), T(2) * s * sqrt((T(1) - s) * (T(1) + s)), T(1) - T(2) * s * s};
}

// SLERP's weights on the shorter arc (qA·qB ≥ 0): w_B = sin(tθ)/sin θ and, by
// sin((1−t)θ) = sin θ cos(tθ) − cos θ sin(tθ), w_A = cos(tθ) − cos θ · w_B — one sine and cosine
// of one angle (sincos) for both. Below θ = 1e-4 the weights are (1−t)·sinc((1−t)θ)/sinc θ and
// t·sinc(tθ)/sinc θ with sinc's Taylor series, which tend to (1−t, t) as θ → 0 instead of 0/0;
// equal keys give the key itself.
template <class T>
inline Quat<T> slerp_acute(const Quat<T>& qa, const Quat<T>& qb, T c, T t) {
  const ArcAngle<T> a = arc_angle(qa, qb, c);
  if (a.theta < T(1e-4)) {  // sinc series: no 0/0, and exact to rounding
    if (a.theta == T(0)) return qa;
    const T inv_s = T(1) / sinc(a.theta);
    const T wa = (T(1) - t) * sinc((T(1) - t) * a.theta) * inv_s;
    const T wb = t * sinc(t * a.theta) * inv_s;
    return wa * qa + wb * qb;
  }
  const SinCos<T> at = SinCosRadians{}(t * a.theta);
  const T wb = at.sin / a.sin;           // sin(tθ) / sin θ
  const T wa = at.cos - a.cos * wb;      // cos(tθ) − cos θ · w_B
  return wa * qa + wb * qb;
}

// Keys more than 90° apart (only when not taking the shorter arc): the equivalent tangent form
// cos(tθ) qA + sin(tθ) û, û the unit component of qB orthogonal to qA, which stays accurate near
// θ = π, where θ = π − (the angle between qA and −qB) keeps its digits. For exactly antipodal keys
// û is any perpendicular (the arc is not unique) — the rotation still turns by 2π·t about a fixed
// axis.
template <class T>
inline Quat<T> slerp_obtuse(const Quat<T>& qa, const Quat<T>& qb, T c, T t) {
  const T theta = kPi<T> - arc_angle(qa, negate(qb), -c).theta;
  // Gram–Schmidt twice: near θ = π the first pass leaves u only roughly orthogonal to qA.
  Quat<T> u = qb - c * qa;
  const T un = norm(u);
  if (un > T(64) * std::numeric_limits<T>::epsilon()) {
    u = (T(1) / un) * u;
    u = normalized(u - dot(qa, u) * qa);
  } else {
    u = perpendicular(qa);
  }
  const SinCos<T> at = SinCosRadians{}(t * theta);
  return at.cos * qa + at.sin * u;
}
}  // namespace detail

// Slide "Quaternion Interpolations" (SLERP): w_A qA + w_B qB, w_A = sin((1−t)θ)/sin θ,
// w_B = sin(tθ)/sin θ, θ the angle between qA and qB as 4-vectors — along the great arc, at
// constant angular speed. Inputs of any non-zero norm are normalized first; shortest negates qB
// when qA·qB < 0 (a sign: ×−1 is exact; +0 for a dot product of −0 keeps qB). Which formula
// (detail::slerp_acute or slerp_obtuse) follows the sign of that dot product, never a rounded
// angle, and t = 0 and t = 1 give the keys exactly: a key with w = 0 keeps its canonical sign.
template <class T>
inline Quat<T> slerp(const Quat<T>& qa_in, const Quat<T>& qb_in, T t, bool shortest = true) {
  const Quat<T> qa = detail::as_unit(qa_in), qb_unit = detail::as_unit(qb_in);
  const T c_unit = dot(qa, qb_unit);
  const T sb = shortest ? detail::sign_of(c_unit, T(1)) : T(1);
  const Quat<T> qb = sb * qb_unit;
  if (t == T(0)) return qa;
  if (t == T(1)) return qb;
  const T c = sb * c_unit;  // qA·qB of the signed qB
  if (c >= T(0)) return detail::slerp_acute(qa, qb, c, t);
  return detail::slerp_obtuse(qa, qb, c, t);
}

// More than two keys: piecewise SLERP is continuous but its angular
// velocity jumps at every interior key; Shoemake's SQUAD (SIGGRAPH '85; C¹ as shown by Dam, Koch
// and Lillholm, "Quaternions, Interpolation and Animation", 1998) bends through the keys with a
// continuous angular velocity. One unit of the parameter u per segment, keys q_0 … q_{n−1}:
//   squad(q_i, q_{i+1}, s_i, s_{i+1}, h) = slerp(slerp(q_i, q_{i+1}, h), slerp(s_i, s_{i+1}, h), 2h(1 − h))
//   s_i = q_i exp(−(log(q_i⁻¹ q_{i+1}) + log(q_i⁻¹ q_{i−1})) / 4),  s_0 = q_0, s_{n−1} = q_{n−1}
// with log(q) = (0, rotvec(q)/2) and exp of a pure quaternion (0, v) = quat_from_rotvec(2v).
// The keys must form one hemisphere chain (q_i · q_{i+1} ≥ 0): align_keys flips signs to make it.
template <class T>
inline std::vector<Quat<T>> align_keys(std::vector<Quat<T>> keys) {
  for (std::size_t i = 0; i < keys.size(); ++i) {
    keys[i] = normalized(keys[i]);
    if (i > 0 && dot(keys[i - 1], keys[i]) < T(0)) keys[i] = negate(keys[i]);
  }
  return keys;
}

template <class T>
inline Quat<T> squad_control(const Quat<T>& prev, const Quat<T>& q, const Quat<T>& next) {
  const Quat<T> qi = conjugate(q);
  const Vec3<T> sum = rotvec_from_quat(hamilton(qi, next)) + rotvec_from_quat(hamilton(qi, prev));
  return hamilton(q, quat_from_rotvec(sum * T(-0.25)));
}

template <class T>
inline Quat<T> squad(const Quat<T>& q0, const Quat<T>& q1, const Quat<T>& s0, const Quat<T>& s1, T h) {
  return slerp(slerp(q0, q1, h, false), slerp(s0, s1, h, false), T(2) * h * (T(1) - h), false);
}

// The whole sequence at u ∈ [0, n − 1] (clamped); `aligned` from align_keys, at least two keys.
template <class T>
inline Quat<T> slerp_keys(const std::vector<Quat<T>>& aligned, T u) {
  const std::size_t n = aligned.size();
  const T uc = std::clamp(u, T(0), T(n - 1));
  const std::size_t i = std::min(static_cast<std::size_t>(uc), n - 2);
  return slerp(aligned[i], aligned[i + 1], uc - T(i), false);
}

template <class T>
inline Quat<T> squad_keys(const std::vector<Quat<T>>& aligned, T u) {
  const std::size_t n = aligned.size();
  const T uc = std::clamp(u, T(0), T(n - 1));
  const std::size_t i = std::min(static_cast<std::size_t>(uc), n - 2);
  auto control = [&](std::size_t k) {
    return k == 0 || k == n - 1 ? aligned[k] : squad_control(aligned[k - 1], aligned[k], aligned[k + 1]);
  };
  return squad(aligned[i], aligned[i + 1], control(i), control(i + 1), uc - T(i));
}

// Angular speed (rad per unit t) of a rotation path t ↦ q(t) at t, by a central difference of
// angle_between (one-sided at the ends of [0, 1]). Used to show that NLERP is faster in the middle
// and slower near the ends while SLERP is constant (slides "Quaternion Interpolations").
template <class Path>
inline double angular_speed(const Path& path, double t, double h = 1e-5) {
  const double t0 = std::max(0.0, t - 0.5 * h), t1 = std::min(1.0, t + 0.5 * h);
  return angle_between(path(t0), path(t1)) / (t1 - t0);
}

struct SpeedProfile {
  double min = 0, max = 0, mean = 0;
  double max_relative_deviation = 0;  // max |speed/mean − 1| over the samples
};

// Angular speed sampled at `samples` evenly spaced t in [0, 1] (samples ≥ 2).
template <class Path>
inline SpeedProfile angular_speed_profile(const Path& path, int samples = 101) {
  SpeedProfile p;
  p.min = std::numeric_limits<double>::infinity();
  p.max = 0;
  double sum = 0;
  for (int i = 0; i < samples; ++i) {
    const double v = angular_speed(path, double(i) / double(samples - 1));
    p.min = std::min(p.min, v);
    p.max = std::max(p.max, v);
    sum += v;
  }
  p.mean = sum / samples;
  if (p.mean > 0) p.max_relative_deviation = std::max(p.max / p.mean - 1.0, 1.0 - p.min / p.mean);
  return p;
}

}  // namespace orient

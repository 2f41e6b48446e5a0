#pragma once
// Slide "Quaternion Normalization": q / ‖q‖ for a quaternion of any non-zero, finite norm — the one rule for
// every input quaternion (the calculator's, a scene's). ‖q‖ itself under/overflows for norms near 1e-160 or
// 1e160 (its square leaves a double's range), so such a q is first scaled by its largest component: the scaled
// quaternion's norm lies in [1, 2], and q / ‖q‖ is unchanged by the scale.
#include <algorithm>
#include <cmath>

#include "orient/quaternion.hpp"

namespace orient {

// Throws InvalidRotation for the zero quaternion and for non-finite components.
template <class T>
inline Quat<T> unit_quaternion(const Quat<T>& q) {
  using std::abs;
  const T n2 = dot(q, q);
  if (n2 > T(1e-200) && n2 < T(1e200)) return normalized(q);  // the usual case, unscaled
  const T m = std::max(std::max(abs(q.w), abs(q.x)), std::max(abs(q.y), abs(q.z)));
  if (!(m > T(0)) || !std::isfinite(m)) return normalized(q);  // normalized() names what is wrong with it
  // Divided, not multiplied by 1/m: for a subnormal m (1e-310) that reciprocal overflows.
  return normalized(Quat<T>{q.w / m, q.x / m, q.y / m, q.z / m});
}

}  // namespace orient

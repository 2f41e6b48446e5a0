#pragma once
// Bridges to GLM's own quaternion type (glm::dquat stores x, y, z, w but constructs as (w, x, y, z)).
#include <glm/gtc/quaternion.hpp>

#include "orient/types.hpp"

namespace orient {

inline glm::dquat to_glm(const Quat<double>& q) { return glm::dquat(q.w, q.x, q.y, q.z); }
inline Quat<double> from_glm(const glm::dquat& q) { return {q.w, q.x, q.y, q.z}; }
inline glm::quat to_glm(const Quat<float>& q) { return glm::quat(q.w, q.x, q.y, q.z); }
inline Quat<float> from_glm(const glm::quat& q) { return {q.w, q.x, q.y, q.z}; }

}  // namespace orient

// Quaternion arithmetic against the lecture's worked example and GLM's dquat.
#include <cmath>
#include <random>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "orient/axis_angle.hpp"
#include "orient/glm_interop.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"

using namespace orient;

// Slide "Example": rotation about z by 90° → (√2/2, 0, 0, √2/2).
TEST(Quaternion, LectureWorkedExample) {
  const Quat<double> q = quat_from_axis_angle(AxisAngle<double>{{0, 0, 1}, M_PI / 2});
  EXPECT_NEAR(q.w, std::sqrt(2.0) / 2, 4e-16);
  EXPECT_EQ(q.x, 0.0);
  EXPECT_EQ(q.y, 0.0);
  EXPECT_NEAR(q.z, std::sqrt(2.0) / 2, 4e-16);
  const Vec3<double> r = rotate(q, Vec3<double>(1, 0, 0));
  EXPECT_NEAR(r.x, 0, 4e-16);
  EXPECT_NEAR(r.y, 1, 4e-16);
}

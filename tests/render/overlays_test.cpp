// The overlays' geometry: gimbal ring order and frames, gimbal lock, the normal matrix.
#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include "orient/euler.hpp"
#include "orient/euler_sequence.hpp"
#include "render/gimbal_from_orient.hpp"
#include "render/overlays.hpp"

using render::overlay::axis_rotation;
using render::overlay::gimbal_ring_poses;
using render::overlay::normal_matrix;
using render::overlay::rings_coplanar;

namespace {

void expect_near(const glm::dmat3& a, const glm::dmat3& b, double tol = 1e-12) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(a[c][r], b[c][r], tol) << "entry (" << r << "," << c << ")";
}

}  // namespace

TEST(Overlay, AxisRotationsFollowTheRightHandRule) {
  const double q = glm::half_pi<double>();
  EXPECT_NEAR(glm::distance(axis_rotation(2, q) * glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)), 0.0, 1e-15);
  EXPECT_NEAR(glm::distance(axis_rotation(0, q) * glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)), 0.0, 1e-15);
  EXPECT_NEAR(glm::distance(axis_rotation(1, q) * glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0)), 0.0, 1e-15);
}

TEST(Overlay, IntrinsicRingsOuterIsFirstRotation) {
  const render::GimbalRings g{{2, 1, 0}, true, {0.3, -0.5, 1.1}, false};
  const auto p = gimbal_ring_poses(g);
  EXPECT_EQ(p[0].axis, 2);
  EXPECT_EQ(p[1].axis, 1);
  EXPECT_EQ(p[2].axis, 0);
  expect_near(p[0].frame, axis_rotation(2, 0.3));
  expect_near(p[2].frame, axis_rotation(2, 0.3) * axis_rotation(1, -0.5) * axis_rotation(0, 1.1));
}

TEST(Overlay, ExtrinsicRingsOuterIsLastRotation) {
  // Extrinsic XYZ with angles (a, b, c): R = Rz(c) Ry(b) Rx(a). The world-fixed z is the outer ring.
  const render::GimbalRings g{{0, 1, 2}, false, {0.4, 0.2, -0.7}, false};
  const auto p = gimbal_ring_poses(g);
  EXPECT_EQ(p[0].axis, 2);
  EXPECT_DOUBLE_EQ(p[0].angle, -0.7);
  EXPECT_EQ(p[2].axis, 0);
  expect_near(p[2].frame, axis_rotation(2, -0.7) * axis_rotation(1, 0.2) * axis_rotation(0, 0.4));
}

TEST(Overlay, GimbalLockWhenTheMiddleAngleIsSingular) {
  const double q = glm::half_pi<double>();
  EXPECT_TRUE(rings_coplanar(gimbal_ring_poses({{2, 1, 0}, true, {0.3, q, 0.2}, false})));
  EXPECT_FALSE(rings_coplanar(gimbal_ring_poses({{2, 1, 0}, true, {0.3, q - 0.1, 0.2}, false})));
  // Proper Euler ZXZ: singular at middle angle 0 (and π).
  EXPECT_TRUE(rings_coplanar(gimbal_ring_poses({{2, 0, 2}, true, {0.3, 0.0, 0.2}, false})));
  EXPECT_FALSE(rings_coplanar(gimbal_ring_poses({{2, 0, 2}, true, {0.3, 0.5, 0.2}, false})));
  EXPECT_THROW(gimbal_ring_poses({{2, 2, 0}, true, {}, false}), std::invalid_argument);
  EXPECT_THROW(gimbal_ring_poses({{3, 1, 0}, true, {}, false}), std::invalid_argument);
}

TEST(Overlay, NormalMatrixIsTheInverseTransposeUpToScale) {
  const glm::dmat3 r = axis_rotation(0, 0.7) * axis_rotation(2, -1.2);
  expect_near(glm::dmat3(normal_matrix(r)) / glm::length(glm::dvec3(normal_matrix(r)[0])), r, 1e-6);
  // Squash along x: normals of faces facing x keep their direction, tilted ones lean towards x.
  const glm::dmat3 squash(0.25, 0, 0, 0, 1, 0, 0, 0, 1);
  const glm::dvec3 n = glm::dmat3(normal_matrix(squash)) * glm::dvec3(1, 1, 0);
  const glm::dvec3 expected = glm::transpose(glm::inverse(squash)) * glm::dvec3(1, 1, 0);
  EXPECT_NEAR(glm::length(glm::cross(glm::normalize(n), glm::normalize(expected))), 0.0, 1e-6);
  EXPECT_GT(glm::dot(n, expected), 0.0);
  // A mirror keeps outward normals outward.
  const glm::dmat3 mirror(-1, 0, 0, 0, 1, 0, 0, 0, 1);
  EXPECT_GT(glm::dot(glm::dmat3(normal_matrix(mirror)) * glm::dvec3(1, 0, 0), mirror * glm::dvec3(1, 0, 0)), 0.0);
  // Singular maps: finite, no NaN.
  const glm::mat3 flat = normal_matrix(glm::dmat3(1, 0, 0, 0, 1, 0, 0, 0, 0));
  EXPECT_FLOAT_EQ(flat[2][2], 1.0f);
  const glm::mat3 zero = normal_matrix(glm::dmat3(0.0));
  EXPECT_EQ(zero, glm::mat3(0.0f));
}

TEST(Overlay, RingsAgreeWithTheMathLayerForAll24Conventions) {
  for (const orient::EulerSequence& seq : orient::all_euler_sequences()) {
    const orient::Euler<double> e{seq, {0.7, -0.4, 1.9}};
    const render::GimbalRings g = render::gimbal_rings(e);
    const auto poses = gimbal_ring_poses(g);
    expect_near(poses[2].frame, orient::matrix_from_euler(e), 1e-12);
    // The outer ring turns about a fixed world axis: the first axis if intrinsic, the last if not.
    EXPECT_EQ(poses[0].axis, static_cast<int>(seq.intrinsic ? seq.axes[0] : seq.axes[2]));
    EXPECT_FALSE(g.locked);
    orient::Euler<double> at_lock = e;
    at_lock.angles[1] = orient::nearest_singular_middle_angle(seq, 0.1);
    const render::GimbalRings locked = render::gimbal_rings(at_lock);
    EXPECT_TRUE(locked.locked);
    EXPECT_TRUE(rings_coplanar(gimbal_ring_poses(locked)));
  }
}

#pragma once
// orient — the lecture's four orientation formats as value types (slide "Objectives").
//
// Conventions used everywhere in orientlab (README "Conventions"):
//   * active rotations of vectors, right-handed frames, angles in radians;
//   * a rotation matrix is column-major with columns = the rotated basis vectors u, v, w
//     (slide "Rotation Matrices"), so R * x rotates x;
//   * quaternions are scalar-first (w, x, y, z) (slide "Quaternions");
//   * Euler sequences follow scipy's Rotation.from_euler / as_euler: upper case = intrinsic,
//     lower case = extrinsic (see euler_sequence.hpp).
//
// Everything is templated on the scalar T: double for the calculator and the app, and
// orient::Counted (op_count.hpp) to *count* the multiplications and additions each operation costs.
#include <array>
#include <stdexcept>
#include <string>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace orient {

template <class T>
using Vec3 = glm::vec<3, T>;
// Column-major: m[c][r]; m[0] = u, m[1] = v, m[2] = w (slide "Rotation Matrices").
template <class T>
using Mat3 = glm::mat<3, 3, T>;

// q = w + xi + yj + zk = (w, v) (slides "Quaternions"). Scalar first, always.
// A rotation is a *unit* quaternion (slide "Unit Quaternions as Rotations"); q and -q are the
// same rotation (slide "Quaternion Negation"); canonical() picks one of them.
// 16-byte aligned so the (w, x) and (y, z) halves load as SIMD pairs (quaternion.hpp).
template <class T>
struct alignas(16) Quat {
  T w, x, y, z;
};

// Slide "Axis-Angle Representation": a unit axis r and an angle theta about it.
// Canonical form (what conversions return): angle in [0, pi], identity as axis (1,0,0), angle 0.
template <class T>
struct AxisAngle {
  Vec3<T> axis;
  T angle;
};

enum class Axis { X = 0, Y = 1, Z = 2 };

// One of the 12 sequences (6 Tait–Bryan such as XYZ, 6 proper Euler such as ZXZ), intrinsic
// (rotating axes, upper case) or extrinsic (fixed axes, lower case): 24 conventions.
//   intrinsic ABC:  R = R_A(a1) R_B(a2) R_C(a3)
//   extrinsic abc:  R = R_c(a3) R_b(a2) R_a(a1)   (a1 about a first, then a2 about the fixed b, ...)
// This is exactly scipy's from_euler. Construct it with parse_euler_sequence (euler_sequence.hpp).
struct EulerSequence {
  std::array<Axis, 3> axes{Axis::Z, Axis::Y, Axis::X};
  bool intrinsic = true;
  friend bool operator==(const EulerSequence&, const EulerSequence&) = default;
};

// Slide "Euler Angles": three angles a1, a2, a3 applied about seq.axes[0], [1], [2].
template <class T>
struct Euler {
  EulerSequence seq;
  Vec3<T> angles;
};

// The frame an angular velocity ω is expressed in: World (fixed axes; Ṙ = [ω]× R, q̇ = ½ ω q) or
// Body (the rotating axes; Ṙ = R [ω]×, q̇ = ½ q ω). Used by integrate.hpp and gimbal.hpp.
enum class Frame { World, Body };

// Thrown for inputs that are not a rotation: zero-length quaternion or axis, a matrix that is not
// orthonormal or has det < 0, zero-length vectors for rotation_between, non-finite numbers.
// The message says what was wrong and by how much; the CLI prints it with the line number.
class InvalidRotation : public std::invalid_argument {
 public:
  explicit InvalidRotation(const std::string& what) : std::invalid_argument(what) {}
};

}  // namespace orient

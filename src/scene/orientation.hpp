#pragma once
// A scene Orientation (REP name + numbers, as typed) turned into the math library's types.
#include <cstddef>
#include <string>
#include <string_view>

#include "orient/types.hpp"
#include "scene/scene.hpp"

namespace scene {

// How many numbers REP takes (quat 4, quat-xyzw 4, matrix 9, axis-angle 4, rotvec 3, euler-SEQ 3); 0 if REP is not
// one of the calculator's names.
std::size_t value_count(std::string_view rep);

// One of the 24 conventions (xyz … zyz, upper case intrinsic, lower case extrinsic), as orient parses them.
bool is_euler_sequence(std::string_view seq);
orient::EulerSequence euler_sequence(std::string_view seq);  // throws std::invalid_argument if not

// Why `o` is not a rotation (zero quaternion, matrix not orthonormal or det < 0, zero axis with an angle, wrong
// count), or "" if it is one. The message is orient's, e.g. "matrix is not a rotation: ‖RᵀR−I‖ = 3.2e-02 (> 1e-06)".
std::string rotation_problem(const Orientation& o);

// The rotation matrix (columns = rotated basis, slide "Rotation Matrices"). A `matrix` orientation is returned
// exactly as written (validated, not re-derived). Throws orient::InvalidRotation for an invalid orientation.
orient::Mat3<double> to_matrix(const Orientation& o);
// The unit quaternion, canonical (w ≥ 0) except that quat / quat-xyzw keep the sign the author wrote
// (the sign matters for lerp / nlerp with shortest = false: slide "Quaternion Negation").
orient::Quat<double> to_quat(const Orientation& o);

// Radians of an angle as written in a scene (degrees flag).
inline double to_radians(double a, bool degrees) { return degrees ? a * (3.14159265358979323846 / 180.0) : a; }

}  // namespace scene

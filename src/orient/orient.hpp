#pragma once
// The whole orient library (src/orient/): the lecture's mathematics, no GL, no I/O.
//   types.hpp             Vec3, Mat3, Quat, AxisAngle, Euler, EulerSequence, Frame, InvalidRotation
//   euler_sequence.hpp    parse_euler_sequence, to_string, is_proper_euler, all_euler_sequences
//   quaternion.hpp        Hamilton product, conjugate, inverse, norm, rotate (naive, optimized), canonical
//   rotation_matrix.hpp   compose, rotate, orthonormality_error, validate_rotation_matrix, nearest_rotation
//   quat_matrix.hpp       matrix_from_quat (slide formula), quat_from_matrix (Shepperd)
//   axis_angle.hpp        axis-angle and rotation vectors ⇄ quaternions
//   euler.hpp             the 24 Euler conventions ⇄ matrices and quaternions (gimbal-lock rule)
//   convert.hpp           every remaining pair
//   compose.hpp           compose / inverse / rotate for every representation
//   rotation_between.hpp  the rotation taking v to w
//   mean.hpp              the chordal L2 mean of rotations (Markley 2007)
//   align.hpp             Wahba's problem: the rotation taking vectors a onto b (SVD)
//   sym_eigen4.hpp        symmetric 4×4 eigensolver (Jacobi)
//   interpolate.hpp       matrix lerp, Euler lerp, lerp, nlerp, slerp, angular speed
//   integrate.hpp         explicit steps for ω, the exact exponential map, drift
//   gimbal.hpp            distance to lock, Euler-rate matrix, condition number
//   op_count.hpp          a counting scalar: counted multiplications and additions
//   costs.hpp             the counted cost table of the four representations (orientlab compare)
//   svd3.hpp              3×3 one-sided Jacobi SVD (polar factor, condition numbers)
//   glm_interop.hpp       to_glm / from_glm for glm::dquat
#include "orient/axis_angle.hpp"
#include "orient/compose.hpp"
#include "orient/costs.hpp"
#include "orient/convert.hpp"
#include "orient/euler.hpp"
#include "orient/euler_sequence.hpp"
#include "orient/gimbal.hpp"
#include "orient/glm_interop.hpp"
#include "orient/integrate.hpp"
#include "orient/interpolate.hpp"
#include "orient/mean.hpp"
#include "orient/align.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"
#include "orient/rotation_between.hpp"
#include "orient/rotation_matrix.hpp"
#include "orient/svd3.hpp"
#include "orient/types.hpp"

#pragma once
// The calculator's representations (REP) and how each is read from / written as numbers:
//   quat (w x y z) · quat-xyzw (x y z w) · matrix (9 numbers, row-major) · axis-angle (ax ay az angle)
//   · rotvec (unit axis × angle) · euler-SEQ (a1 a2 a3 about the axes of SEQ, e.g. euler-ZYX).
// All the rotation mathematics is orient's; this file only maps numbers to orient's types and back,
// with the calculator's input rules and canonical output forms.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "orient/orient.hpp"

namespace cli {

enum class RepKind { kQuat, kQuatXyzw, kMatrix, kAxisAngle, kRotvec, kEuler };

struct Rep {
  RepKind kind = RepKind::kQuat;
  orient::EulerSequence seq{};  // only for kEuler
};

// "quat", "matrix", "euler-ZYX", ...; std::nullopt if unknown (mixed-case or invalid sequences too).
std::optional<Rep> parse_rep(std::string_view name);
std::string rep_name(const Rep& rep);
std::size_t number_count(const Rep& rep);
std::string number_layout(const Rep& rep);  // "w x y z", "a1 a2 a3 about Z, Y, X (intrinsic)", ...

// What every REP means, for --help.
extern const char* const kRepHelp;

using Quat = orient::Quat<double>;
using Mat3 = orient::Mat3<double>;
using Euler = orient::Euler<double>;

// A rotation kept in the forms it was read in, so that every conversion starts from the original
// numbers: an Euler matrix in degrees stays exact (cos 90° = 0), not a quaternion's round trip.
// At least one of the three is set; the others are computed by orient on demand.
class Rotation {
 public:
  explicit Rotation(const Quat& q) : quat_(q) {}
  explicit Rotation(const Mat3& m) : matrix_(m) {}
  explicit Rotation(const Euler& e) : euler_(e) {}
  Rotation(const Quat& q, const Mat3& m) : quat_(q), matrix_(m) {}
  Quat quat() const;  // unit, not yet canonical
  Mat3 matrix() const;
  orient::EulerExtraction<double> euler(const orient::EulerSequence& seq) const;

 private:
  std::optional<Quat> quat_;
  std::optional<Mat3> matrix_;
  std::optional<Euler> euler_;  // radians
};

struct ReadOptions {
  bool degrees = false;         // angles (and the rotvec length) in degrees
  bool orthonormalize = false;  // matrix: take the nearest rotation (polar factor)
};

// values[0..number_count(rep)); throws InputError (or orient::InvalidRotation) saying what is wrong.
Rotation read_rotation(const Rep& rep, const double* values, const ReadOptions& options);

// The unit quaternion of values[0..number_count(rep)) read as rep: read_rotation(...).quat(), but
// straight from the numbers for quat and quat-xyzw (the calculator's per-line hot path).
Quat read_quat(const Rep& rep, const double* values, const ReadOptions& options);

// Writes the canonical numbers of `rotation` as `rep` into out[0..number_count(rep)).
// Returns true if an Euler extraction hit gimbal lock (a3 set to 0, a1 carries the rest).
bool write_rotation(const Rep& rep, const Rotation& rotation, bool degrees, double* out);

// The warning for a gimbal-locked Euler output, e.g. "gimbal lock in euler-ZYX: ...".
std::string gimbal_lock_warning(const std::string& what);

double degrees_to_radians(double degrees);
double radians_to_degrees(double radians);

}  // namespace cli

#include "cli/rep_io.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cli/number_io.hpp"
#include "cli/record_input.hpp"
#include "orient/degrees.hpp"
#include "orient/unit_quaternion.hpp"

namespace cli {

namespace {

constexpr struct {
  const char* name;
  RepKind kind;
} kFixedReps[] = {
    {"quat", RepKind::kQuat},           {"quat-xyzw", RepKind::kQuatXyzw}, {"matrix", RepKind::kMatrix},
    {"axis-angle", RepKind::kAxisAngle}, {"rotvec", RepKind::kRotvec},
};
constexpr std::string_view kEulerPrefix = "euler-";

double max_abs(const double* v, std::size_t n) {
  double m = 0;
  for (std::size_t i = 0; i < n; ++i) m = std::max(m, std::abs(v[i]));
  return m;
}

// Input quaternions may have any non-zero norm (orient::unit_quaternion, the scene's rule too).
Quat unit_quat(double w, double x, double y, double z) {
  if (w == 0 && x == 0 && y == 0 && z == 0) throw InputError("the quaternion is zero, it represents no rotation");
  return orient::unit_quaternion(Quat{w, x, y, z});
}

Mat3 matrix_from_row_major(const double* v) {
  Mat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[c][r] = v[3 * r + c];  // glm is column-major: m[column][row]
  return m;
}

// The canonical quaternion: w ≥ 0, and if w = 0 the first non-zero of x, y, z positive.
Quat canonical_quat(const Rotation& r) { return orient::canonical(r.quat()); }

}  // namespace

const char* const kRepHelp =
    "Representations (REP):\n"
    "  quat        w x y z      unit quaternion, scalar first (input: any non-zero norm)\n"
    "  quat-xyzw   x y z w      the same, scalar last\n"
    "  matrix      9 numbers    rotation matrix, row-major; must satisfy |R^T R - I| <= 1e-6 and det > 0\n"
    "                           (--orthonormalize: the nearest rotation, the polar factor)\n"
    "  axis-angle  ax ay az a   axis (any non-zero length) and angle\n"
    "  rotvec      rx ry rz     rotation vector: unit axis times angle\n"
    "  euler-SEQ   a1 a2 a3     Euler angles; SEQ is one of xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz,\n"
    "                           lower case extrinsic (fixed axes), upper case intrinsic (body axes), as in\n"
    "                           scipy's from_euler: euler-ZYX is yaw, pitch, roll\n"
    "Angles are in radians, or degrees with --degrees (also the rotvec length).\n"
    "Canonical output: quaternion w >= 0; axis-angle angle in [0, pi], identity 1 0 0 0; rotvec length\n"
    "in [0, pi]; Euler a1, a3 in [-pi, pi], a2 in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper Euler);\n"
    "at gimbal lock a3 = 0 and a1 carries the rest (with a warning on stderr).\n";

std::optional<Rep> parse_rep(std::string_view name) {
  for (const auto& r : kFixedReps)
    if (name == r.name) return Rep{r.kind, {}};
  if (name.substr(0, kEulerPrefix.size()) == kEulerPrefix)
    if (auto seq = orient::parse_euler_sequence(name.substr(kEulerPrefix.size()))) return Rep{RepKind::kEuler, *seq};
  return std::nullopt;
}

std::string rep_name(const Rep& rep) {
  if (rep.kind == RepKind::kEuler) return std::string(kEulerPrefix) + orient::to_string(rep.seq);
  for (const auto& r : kFixedReps)
    if (r.kind == rep.kind) return r.name;
  return "?";
}

std::size_t number_count(const Rep& rep) {
  switch (rep.kind) {
    case RepKind::kQuat:
    case RepKind::kQuatXyzw:
    case RepKind::kAxisAngle: return 4;
    case RepKind::kMatrix: return 9;
    case RepKind::kRotvec:
    case RepKind::kEuler: return 3;
  }
  return 0;
}

std::string number_layout(const Rep& rep) {
  switch (rep.kind) {
    case RepKind::kQuat: return "w x y z";
    case RepKind::kQuatXyzw: return "x y z w";
    case RepKind::kMatrix: return "a rotation matrix, row by row";
    case RepKind::kAxisAngle: return "ax ay az angle";
    case RepKind::kRotvec: return "rx ry rz";
    case RepKind::kEuler: return "a1 a2 a3 of " + orient::to_string(rep.seq);
  }
  return {};
}

std::string gimbal_lock_warning(const std::string& what) {
  return "gimbal lock in " + what +
         ": the middle angle is at its singular value, where only a1 + a3 (or a1 - a3) is defined; "
         "a3 set to 0, a1 carries the rest";
}

double degrees_to_radians(double degrees) { return degrees / 180 * std::numbers::pi; }  // 90 → π/2 exactly
double radians_to_degrees(double radians) { return radians / std::numbers::pi * 180; }  // π/2 → 90 exactly

Quat Rotation::quat() const {
  if (quat_) return *quat_;
  if (matrix_) return orient::quat_from_matrix_normalized(*matrix_);  // validated to 1e-6 only
  return orient::quat_from_euler(*euler_);
}

Mat3 Rotation::matrix() const {
  if (matrix_) return *matrix_;
  if (euler_) return orient::matrix_from_euler(*euler_);
  return orient::matrix_from_quat(*quat_);
}

orient::EulerExtraction<double> Rotation::euler(const orient::EulerSequence& seq) const {
  // orient's euler_from_matrix goes through the quaternion too (Shepperd, then atan2 pairs).
  return orient::euler_from_quat(quat(), seq);
}

Rotation read_rotation(const Rep& rep, const double* v, const ReadOptions& options) {
  switch (rep.kind) {
    case RepKind::kQuat: return Rotation(unit_quat(v[0], v[1], v[2], v[3]));
    case RepKind::kQuatXyzw: return Rotation(unit_quat(v[3], v[0], v[1], v[2]));
    case RepKind::kMatrix: {
      Mat3 m = matrix_from_row_major(v);
      if (options.orthonormalize) {
        if (orient::determinant(m) <= 0)
          throw InputError("the matrix has det " + format_number(orient::determinant(m)) +
                           " <= 0: a reflection or singular, no rotation is near it (--orthonormalize "
                           "cannot fix that)");
        m = orient::nearest_rotation(m);
      }
      orient::validate_rotation_matrix(m, 1e-6);
      return Rotation(m);
    }
    case RepKind::kAxisAngle:
    case RepKind::kRotvec: {
      // rotvec: the axis is the vector, the angle its length.
      const bool rotvec = rep.kind == RepKind::kRotvec;
      const double scale = max_abs(v, 3);
      const orient::Vec3<double> axis = scale > 0 ? orient::Vec3<double>(v[0], v[1], v[2]) / scale
                                                  : orient::Vec3<double>(0.0);
      const double angle = rotvec ? scale * std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z) : v[3];
      if (scale == 0 && angle != 0) throw InputError("the axis is zero but the angle is not: no rotation axis");
      if (scale == 0) return Rotation(Quat{1, 0, 0, 0}, Mat3(1.0));
      if (options.degrees)
        return Rotation(orient::quat_from_axis_angle_degrees(axis, angle),
                        orient::matrix_from_axis_angle_degrees(axis, angle));
      if (rotvec) return Rotation(orient::quat_from_rotvec(orient::Vec3<double>(v[0], v[1], v[2])));
      return Rotation(orient::quat_from_axis_angle(orient::AxisAngle<double>{axis, angle}));
    }
    case RepKind::kEuler: {
      const Euler e{rep.seq, orient::Vec3<double>(v[0], v[1], v[2])};
      if (options.degrees) return Rotation(orient::quat_from_euler_degrees(e), orient::matrix_from_euler_degrees(e));
      return Rotation(e);
    }
  }
  throw InputError("unknown representation");
}

Quat read_quat(const Rep& rep, const double* v, const ReadOptions& options) {
  if (rep.kind == RepKind::kQuat) return unit_quat(v[0], v[1], v[2], v[3]);
  if (rep.kind == RepKind::kQuatXyzw) return unit_quat(v[3], v[0], v[1], v[2]);
  return read_rotation(rep, v, options).quat();
}

bool write_rotation(const Rep& rep, const Rotation& rotation, bool degrees, double* out) {
  const auto angle = [&](double a) { return degrees ? radians_to_degrees(a) : a; };
  switch (rep.kind) {
    case RepKind::kQuat: {
      const Quat q = canonical_quat(rotation);
      out[0] = q.w, out[1] = q.x, out[2] = q.y, out[3] = q.z;
      return false;
    }
    case RepKind::kQuatXyzw: {
      const Quat q = canonical_quat(rotation);
      out[0] = q.x, out[1] = q.y, out[2] = q.z, out[3] = q.w;
      return false;
    }
    case RepKind::kMatrix: {
      const Mat3 m = rotation.matrix();
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out[3 * r + c] = m[c][r];
      return false;
    }
    case RepKind::kAxisAngle: {
      const auto aa = orient::axis_angle_from_quat(canonical_quat(rotation));
      out[0] = aa.axis.x, out[1] = aa.axis.y, out[2] = aa.axis.z, out[3] = angle(aa.angle);
      return false;
    }
    case RepKind::kRotvec: {
      if (degrees) {  // the unit axis times the angle in degrees: 90° about z is exactly (0, 0, 90)
        const auto aa = orient::axis_angle_from_quat(canonical_quat(rotation));
        const double length = aa.angle == 0 ? 0.0 : radians_to_degrees(aa.angle);
        out[0] = length * aa.axis.x, out[1] = length * aa.axis.y, out[2] = length * aa.axis.z;
        return false;
      }
      const auto r = orient::rotvec_from_quat(canonical_quat(rotation));
      out[0] = r.x, out[1] = r.y, out[2] = r.z;
      return false;
    }
    case RepKind::kEuler: {
      const auto e = rotation.euler(rep.seq);
      for (int i = 0; i < 3; ++i) out[i] = angle(e.euler.angles[i]);
      return e.gimbal_lock;
    }
  }
  return false;
}

}  // namespace cli

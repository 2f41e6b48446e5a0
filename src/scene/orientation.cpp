#include "scene/orientation.hpp"

#include <stdexcept>

#include "orient/convert.hpp"
#include "orient/euler_sequence.hpp"
#include "orient/quaternion.hpp"
#include "orient/rotation_matrix.hpp"
#include "orient/unit_quaternion.hpp"

namespace scene {
namespace {

using orient::Mat3;
using orient::Quat;

bool is_euler_rep(std::string_view rep) { return rep.size() == 9 && rep.substr(0, 6) == "euler-" && is_euler_sequence(rep.substr(6)); }

// Row-major 9 numbers (the calculator's order) → column-major Mat3 (m[c][r]).
Mat3<double> matrix_from_rows(const std::vector<double>& v) {
  Mat3<double> m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[c][r] = v[std::size_t(r * 3 + c)];
  return m;
}

void check_count(const Orientation& o) {
  const std::size_t n = value_count(o.rep);
  if (n == 0) throw orient::InvalidRotation("unknown representation \"" + o.rep + "\"");
  if (o.value.size() != n)
    throw orient::InvalidRotation("expected " + std::to_string(n) + " numbers for " + o.rep + ", got " +
                                  std::to_string(o.value.size()));
}

}  // namespace

std::size_t value_count(std::string_view rep) {
  if (rep == "quat" || rep == "quat-xyzw" || rep == "axis-angle") return 4;
  if (rep == "matrix") return 9;
  if (rep == "rotvec" || is_euler_rep(rep)) return 3;
  return 0;
}

bool is_euler_sequence(std::string_view seq) { return orient::parse_euler_sequence(seq).has_value(); }

orient::EulerSequence euler_sequence(std::string_view seq) {
  const auto s = orient::parse_euler_sequence(seq);
  if (!s) throw std::invalid_argument("\"" + std::string(seq) + "\" is not an Euler sequence");
  return *s;
}

Quat<double> to_quat(const Orientation& o) {
  check_count(o);
  const auto& v = o.value;
  // Any non-zero norm, as the calculator's input (orient::unit_quaternion is the one rule for both).
  if (o.rep == "quat") return orient::unit_quaternion(Quat<double>{v[0], v[1], v[2], v[3]});
  if (o.rep == "quat-xyzw") return orient::unit_quaternion(Quat<double>{v[3], v[0], v[1], v[2]});
  if (o.rep == "matrix") {
    const Mat3<double> m = matrix_from_rows(v);
    orient::validate_rotation_matrix(m);
    return orient::quat_from_matrix_normalized(m);
  }
  if (o.rep == "axis-angle")
    return orient::quat_from_axis_angle(orient::AxisAngle<double>{orient::Vec3<double>(v[0], v[1], v[2]), to_radians(v[3], o.degrees)});
  if (o.rep == "rotvec") {
    const double k = to_radians(1.0, o.degrees);
    return orient::quat_from_rotvec(orient::Vec3<double>(v[0] * k, v[1] * k, v[2] * k));
  }
  const orient::Euler<double> e{euler_sequence(o.rep.substr(6)),
                                orient::Vec3<double>(to_radians(v[0], o.degrees), to_radians(v[1], o.degrees),
                                             to_radians(v[2], o.degrees))};
  return orient::quat_from_euler(e);
}

Mat3<double> to_matrix(const Orientation& o) {
  check_count(o);
  if (o.rep == "matrix") {
    const Mat3<double> m = matrix_from_rows(o.value);
    orient::validate_rotation_matrix(m);
    return m;
  }
  if (is_euler_rep(o.rep)) {
    const auto& v = o.value;
    return orient::matrix_from_euler(orient::Euler<double>{
        euler_sequence(o.rep.substr(6)),
        orient::Vec3<double>(to_radians(v[0], o.degrees), to_radians(v[1], o.degrees), to_radians(v[2], o.degrees))});
  }
  return orient::matrix_from_quat(to_quat(o));
}

std::string rotation_problem(const Orientation& o) {
  try {
    (void)to_matrix(o);
    return {};
  } catch (const std::invalid_argument& e) {  // orient::InvalidRotation derives from it
    return e.what();
  }
}

}  // namespace scene

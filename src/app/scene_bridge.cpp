#include "app/scene_bridge.hpp"

#include <cmath>
#include <variant>

#include "orient/convert.hpp"
#include "orient/euler_sequence.hpp"
#include "orient/quaternion.hpp"
#include "orient/rotation_matrix.hpp"
#include "scene/orientation.hpp"
#include "scene/resolve.hpp"

namespace app {
namespace {
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
}

scene::Orientation orientation_of(const RepState& rep, std::string* note) {
  scene::Orientation o;
  o.degrees = true;
  switch (rep.rep()) {
    case Rep::Matrix: {
      orient::Mat3<double> m = rep.matrix();
      if (!(rep.orthonormality_error() <= 1e-6) || orient::determinant(m) <= 0.0) {
        m = orient::matrix_from_quat(rep.rotation());
        if (note) *note = "the stored matrix is not a rotation; the saved state holds its nearest rotation";
      }
      o.rep = "matrix";
      o.value.clear();
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) o.value.push_back(m[c][r]);  // row-major, as the calculator writes it
      break;
    }
    case Rep::Euler: {
      const orient::Euler<double>& e = rep.euler();
      o.rep = "euler-" + orient::to_string(e.seq);
      o.value = {e.angles[0] * kRadToDeg, e.angles[1] * kRadToDeg, e.angles[2] * kRadToDeg};
      break;
    }
    case Rep::AxisAngle: {
      const orient::AxisAngle<double>& a = rep.axis_angle();
      o.rep = "axis-angle";
      const double len = glm::length(a.axis);
      if (len > 0.0) o.value = {a.axis.x / len, a.axis.y / len, a.axis.z / len, a.angle * kRadToDeg};
      else o.value = {1.0, 0.0, 0.0, 0.0};
      break;
    }
    case Rep::Quaternion: {
      const orient::Quat<double>& q = rep.quat();
      o.rep = "quat";
      if (orient::norm(q) > 0.0) o.value = {q.w, q.x, q.y, q.z};
      else o.value = {1.0, 0.0, 0.0, 0.0};
      break;
    }
  }
  return o;
}

void load_body(RepState& rep, const scene::Scene& s, std::string* note) {
  const auto* o = std::get_if<scene::Orientation>(&s.body);
  if (!o) {
    const orient::Mat3<double> body = scene::body_matrix(s.body);
    rep.select(Rep::Quaternion);
    rep.set_rotation(orient::quat_from_matrix(orient::nearest_rotation(body)));
    if (note) *note = "the scene's moving body is shown at its current point; dragging takes over";
    return;
  }
  const std::string& name = o->rep;
  const double to_rad = o->degrees ? 1.0 / kRadToDeg : 1.0;
  if (name == "matrix") {
    rep.select(Rep::Matrix);
    rep.matrix() = scene::to_matrix(*o);
  } else if (name.rfind("euler-", 0) == 0) {
    rep.select(Rep::Euler);
    rep.euler() = {scene::euler_sequence(name.substr(6)),
                   {o->value[0] * to_rad, o->value[1] * to_rad, o->value[2] * to_rad}};
  } else if (name == "axis-angle" || name == "rotvec") {
    rep.select(Rep::AxisAngle);
    rep.set_rotation(scene::to_quat(*o));
    if (name == "axis-angle") {  // keep the axis and angle as written (e.g. θ > 180°)
      const glm::dvec3 axis{o->value[0], o->value[1], o->value[2]};
      const double len = glm::length(axis);
      if (len > 0.0) rep.axis_angle() = {axis / len, o->value[3] * to_rad};
    }
  } else {
    rep.select(Rep::Quaternion);
    rep.quat() = scene::to_quat(*o);  // keeps the sign the author wrote
  }
}

}  // namespace app

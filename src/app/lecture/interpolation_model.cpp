#include "app/lecture/interpolation_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "orient/axis_angle.hpp"
#include "orient/euler.hpp"
#include "orient/interpolate.hpp"
#include "orient/quat_matrix.hpp"
#include "orient/quaternion.hpp"
#include "orient/rotation_matrix.hpp"

namespace app::lecture {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

orient::Quat<double> about(glm::dvec3 axis, double deg) {
  return orient::quat_from_axis_angle(orient::AxisAngle<double>{glm::normalize(axis), deg * kDeg});
}

orient::Quat<double> from_euler_deg(double a1, double a2, double a3) {
  const orient::EulerSequence zyx{};
  return orient::quat_from_euler(orient::Euler<double>{zyx, {a1 * kDeg, a2 * kDeg, a3 * kDeg}});
}

// Angular speed (° per unit t) of a path t ↦ q(t) at `samples` evenly spaced t, with its extremes.
template <class Path>
SpeedCurve curve_of(const Path& path, int samples) {
  SpeedCurve c;
  samples = std::max(samples, 2);
  c.deg_per_t.reserve(static_cast<std::size_t>(samples));
  c.min = std::numeric_limits<double>::infinity();
  double sum = 0;
  for (int i = 0; i < samples; ++i) {
    const double t = static_cast<double>(i) / (samples - 1);
    const double v = orient::angular_speed(path, t) / kDeg;
    c.deg_per_t.push_back(static_cast<float>(v));
    c.min = std::min(c.min, v);
    c.max = std::max(c.max, v);
    sum += v;
  }
  c.mean = sum / samples;
  c.ratio = c.min > 0 ? c.max / c.min : std::numeric_limits<double>::infinity();
  if (c.mean > 0) c.max_deviation = std::max(c.max / c.mean - 1.0, 1.0 - c.min / c.mean);
  return c;
}

}  // namespace

const char* method_name(Method m) {
  switch (m) {
    case Method::MatrixLerp: return "matrix lerp";
    case Method::EulerLerp: return "Euler lerp";
    case Method::Nlerp: return "NLERP";
    case Method::Slerp: return "SLERP";
  }
  return "?";
}

orient::Quat<double> quat_b_used(const InterpolationKeys& k) {
  const bool same_side = orient::dot(k.a, k.b) >= 0.0;
  return same_side == k.shortest ? k.b : orient::negate(k.b);
}

double arc_angle(const InterpolationKeys& k) {
  const orient::Quat<double> b = quat_b_used(k);
  const double c = std::clamp(orient::dot(k.a, b) / (orient::norm(k.a) * orient::norm(b)), -1.0, 1.0);
  return 2.0 * std::acos(c);
}

orient::Mat3<double> body_at(Method m, const InterpolationKeys& k, double t) {
  switch (m) {
    case Method::MatrixLerp:
      return orient::matrix_lerp(orient::matrix_from_quat(k.a), orient::matrix_from_quat(k.b), t);
    case Method::EulerLerp: return orient::matrix_from_euler(orient::euler_lerp(k.a, k.b, t, k.seq));
    default: return orient::matrix_from_quat(rotation_at(m, k, t));
  }
}

orient::Quat<double> rotation_at(Method m, const InterpolationKeys& k, double t) {
  const orient::Quat<double> b = quat_b_used(k);
  switch (m) {
    case Method::MatrixLerp: {
      const orient::Mat3<double> raw = body_at(m, k, t);
      if (!(std::abs(orient::determinant(raw)) > 1e-9)) return orient::slerp(k.a, k.b, t);  // degenerate: no nearest rotation
      return orient::quat_from_matrix(orient::nearest_rotation(raw));
    }
    case Method::EulerLerp: return orient::quat_from_euler(orient::euler_lerp(k.a, k.b, t, k.seq));
    case Method::Nlerp:
      try {
        return orient::nlerp(k.a, b, t, false);
      } catch (const orient::InvalidRotation&) {  // q and −q blended at t = ½: the lerp is zero
        return orient::slerp(k.a, b, t, false);
      }
    case Method::Slerp: return orient::slerp(k.a, b, t, false);
  }
  return k.a;
}

Squash squash_at(Method m, const InterpolationKeys& k, double t) {
  const orient::Mat3<double> b = body_at(m, k, t);
  return {orient::determinant(b), orient::orthonormality_error(b)};
}

SpeedCurve speed_curve(Method m, const InterpolationKeys& k, int samples) {
  // The quaternion methods move along one arc; speed = d(angle)/dt by a central difference of the
  // rotations themselves (orient::angular_speed), so sign flips of q do not count as motion.
  return curve_of([&](double t) { return rotation_at(m, k, t); }, samples);
}

std::vector<glm::dvec3> nose_path(Method m, const InterpolationKeys& k, double t_end, int samples,
                                  const glm::dvec3& nose) {
  std::vector<glm::dvec3> p;
  samples = std::max(samples, 2);
  for (int i = 0; i < samples; ++i) {
    const double t = static_cast<double>(i) / (samples - 1);
    if (t > t_end + 1e-12) {
      p.push_back(glm::dmat3(body_at(m, k, t_end)) * nose);  // end exactly at the body's nose
      break;
    }
    p.push_back(glm::dmat3(body_at(m, k, t)) * nose);
  }
  return p;
}

ArcPlane arc_plane(const InterpolationKeys& k, double t_now, int n) {
  ArcPlane out;
  const orient::Quat<double> a = orient::normalized(k.a), b = orient::normalized(quat_b_used(k));
  const double c = std::clamp(orient::dot(a, b), -1.0, 1.0);
  out.theta = std::acos(c);
  // The plane's second axis: q_B's part square to q_A (Gram–Schmidt); equal or opposite keys span
  // no plane, and any axis square to q_A serves (every point then lies on the first axis).
  orient::Quat<double> e2 = b - c * a;
  if (orient::norm(e2) < 1e-12) e2 = orient::Quat<double>{-a.x, a.w, -a.z, a.y};
  e2 = orient::normalized(e2);
  const auto in_plane = [&](const orient::Quat<double>& q) { return glm::dvec2(orient::dot(q, a), orient::dot(q, e2)); };
  const auto lerp = [&](double t) { return in_plane(orient::lerp(a, b, t)); };  // (1 − t) q_A + t q_B
  const auto pushed_out = [](glm::dvec2 l) {  // (q and −q at t = ½: no direction, left at 0)
    const double len = std::hypot(l.x, l.y);
    return len > 1e-12 ? l / len : l;
  };
  n = std::max(n, 2);
  for (int i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / (n - 1);
    out.slerp.push_back(in_plane(rotation_at(Method::Slerp, k, t)));
    out.lerp.push_back(lerp(t));
    out.nlerp.push_back(pushed_out(lerp(t)));
  }
  out.slerp_now = in_plane(rotation_at(Method::Slerp, k, t_now));
  out.nlerp_now = pushed_out(lerp(t_now));
  return out;
}

const std::vector<KeyPreset>& key_presets() {
  static const std::vector<KeyPreset> presets{
      {"30° about x → 150° about (0,1,1)  (compare's)", about({1, 0, 0}, 30), about({0, 1, 1}, 150)},
      {"identity → 90° about z  (the slide's example)", {1, 0, 0, 0}, about({0, 0, 1}, 90)},
      // Symmetric about level flight: at t = ½ the rotations pass through the identity while matrix
      // lerp gives diag(cos 65°, 1, cos 65°) — the same level airplane, fuselage and fin squashed to
      // 42 %, wings untouched (det 0.18): a squashed airplane, not a sliver.
      {"pitch −65° → +65°: matrix lerp squashes the airplane", about({0, 1, 0}, -65), about({0, 1, 0}, 65)},
      {"yaw 170° → yaw −170°: Euler goes the long way", from_euler_deg(170, 20, 0), from_euler_deg(-170, 20, 0)},
      {"pitch 80° → 80° with yaw & roll 90°: near the lock", from_euler_deg(0, 80, 0), from_euler_deg(90, 80, 90)},
  };
  return presets;
}

}  // namespace app::lecture

namespace app::lecture {

const char* spline_name(SplineMethod m) { return m == SplineMethod::Squad ? "SQUAD" : "piecewise SLERP"; }

orient::Quat<double> spline_at(SplineMethod m, const std::vector<orient::Quat<double>>& keys, double t) {
  if (keys.size() < 2) return keys.empty() ? orient::Quat<double>{1, 0, 0, 0} : keys[0];
  const std::vector<orient::Quat<double>> a = orient::align_keys(keys);
  const double u = std::clamp(t, 0.0, 1.0) * static_cast<double>(a.size() - 1);
  return m == SplineMethod::Squad ? orient::squad_keys(a, u) : orient::slerp_keys(a, u);
}

SpeedCurve spline_speed_curve(SplineMethod m, const std::vector<orient::Quat<double>>& keys, int samples) {
  return curve_of([&](double t) { return spline_at(m, keys, t); }, samples);
}

std::vector<double> velocity_jumps(SplineMethod m, const std::vector<orient::Quat<double>>& keys) {
  std::vector<double> jumps;
  if (keys.size() < 3) return jumps;
  const double n = static_cast<double>(keys.size() - 1), eps = 1e-6;
  auto omega = [&](double t0, double t1) {  // world angular velocity over [t0, t1], rad per unit t
    return glm::dvec3(orient::rotvec_from_quat(
               orient::hamilton(spline_at(m, keys, t1), orient::conjugate(spline_at(m, keys, t0))))) /
           (t1 - t0);
  };
  const double mean = spline_speed_curve(m, keys, 200).mean * kDeg;
  for (std::size_t k = 1; k + 1 < keys.size(); ++k) {
    const double t = static_cast<double>(k) / n;
    jumps.push_back(glm::length(omega(t, t + eps) - omega(t - eps, t)) / std::max(mean, 1e-12));
  }
  return jumps;
}

std::vector<glm::dvec3> spline_nose_path(SplineMethod m, const std::vector<orient::Quat<double>>& keys, double t_end,
                                         int samples, const glm::dvec3& nose) {
  std::vector<glm::dvec3> p;
  samples = std::max(samples, 2);
  for (int i = 0; i < samples; ++i) {
    const double t = std::min(static_cast<double>(i) / (samples - 1), t_end);
    p.push_back(glm::dmat3(orient::matrix_from_quat(spline_at(m, keys, t))) * nose);
    if (t >= t_end) break;
  }
  return p;
}

const std::vector<ChainPreset>& chain_presets() {
  static const std::vector<ChainPreset> presets{
      {"a loop: yaw, climb, roll, back (5 keys)",
       {from_euler_deg(0, 0, 0), from_euler_deg(80, 0, 0), from_euler_deg(120, -50, 30), from_euler_deg(40, -70, 120),
        from_euler_deg(-20, -10, 60)}},
      {"zig-zag about z and x (4 keys)", {{1, 0, 0, 0}, about({0, 0, 1}, 90), about({1, 0, 1}, 120), about({1, 0, 0}, 60)}},
      {"evenly about one axis: SQUAD = SLERP (4 keys)",
       {{1, 0, 0, 0}, about({0, 0, 1}, 60), about({0, 0, 1}, 120), about({0, 0, 1}, 180)}},
  };
  return presets;
}

}  // namespace app::lecture

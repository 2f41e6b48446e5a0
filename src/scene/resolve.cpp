// Scene → the body's linear map, ghosts, trails and gimbal angles, through the orient library only.
#include "scene/resolve.hpp"

#include <algorithm>
#include <cmath>

#include "orient/orient.hpp"
#include "scene/orientation.hpp"

namespace scene {
namespace {

using orient::Mat3;
using orient::Quat;

// q v q̄ as a matrix: for a unit q the slide's rotation matrix ("Quaternion to Rotational Matrix"); for a raw,
// unnormalized q (lerp, unrenormalized integration) the same rotation scaled by ‖q‖² — applying the slide's
// fast inverse q⁻¹ = (w, −v) to a non-unit quaternion shrinks or grows the body, which is what the picture shows.
Mat3<double> map_of_raw_quat(const Quat<double>& q) {
  const double n2 = orient::dot(q, q);
  return n2 * orient::matrix_from_quat(orient::normalized(q));
}

orient::Vec3<double> radians(const orient::Vec3<double>& a) { return a * to_radians(1.0, true); }

struct EulerState {  // raw Euler angles where the body has them (for the gimbal rings)
  orient::EulerSequence seq;
  orient::Vec3<double> angles;
};

struct BodyState {
  Mat3<double> map;
  std::optional<EulerState> euler;
};

BodyState interpolated(const Interpolation& in, double t) {
  if (in.method == "matrix-lerp") return {orient::matrix_lerp(to_matrix(in.from), to_matrix(in.to), t), {}};
  const Quat<double> a = to_quat(in.from);
  Quat<double> b = to_quat(in.to);
  if (in.method == "euler-lerp") {
    const orient::Euler<double> e = orient::euler_lerp(a, b, t, euler_sequence(in.seq));
    return {orient::matrix_from_euler(e), EulerState{e.seq, e.angles}};
  }
  if (in.method == "slerp") return {orient::matrix_from_quat(orient::slerp(a, b, t, in.shortest)), {}};
  if (in.method == "nlerp") return {orient::matrix_from_quat(orient::nlerp(a, b, t, in.shortest)), {}};
  // lerp: the raw 4-vector blend (slide "Quaternion Operations"), on the shorter arc if asked.
  if (in.shortest && orient::dot(a, b) < 0) b = -b;
  const Quat<double> q = orient::lerp(a, b, t);
  if (orient::norm(q) < 1e-12) throw orient::InvalidRotation("lerp passes through the zero quaternion at t = " + std::to_string(t));
  return {map_of_raw_quat(q), {}};
}

// Every state of an integration run, from the identity (n = 0) to `steps` (the same run as `orientlab integrate`).
class Integrator {
 public:
  explicit Integrator(const Integration& in)
      : in_(in),
        omega_(in.degrees ? radians(orient::Vec3<double>(in.omega[0], in.omega[1], in.omega[2]))
                          : orient::Vec3<double>(in.omega[0], in.omega[1], in.omega[2])),
        frame_(in.frame == "body" ? orient::Frame::Body : orient::Frame::World) {
    if (in.rep.rfind("euler-", 0) == 0) euler_ = orient::Euler<double>{euler_sequence(in.rep.substr(6)), orient::Vec3<double>(0)};
  }
  BodyState state() const {
    if (in_.rep == "matrix") return {r_, {}};
    if (in_.rep == "quat") return {map_of_raw_quat(q_), {}};
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(euler_.angles[i]))
        throw orient::InvalidRotation("Euler integration hit gimbal lock: the Euler-rate matrix is singular");
    return {orient::matrix_from_euler(euler_), EulerState{euler_.seq, euler_.angles}};
  }
  void step() {
    const double dt = in_.dt;
    if (in_.rep == "matrix") {
      r_ = orient::matrix_step(r_, omega_, dt, frame_);
      if (in_.renormalize) r_ = orient::reorthonormalize(r_);
    } else if (in_.rep == "quat") {
      q_ = orient::quat_step(q_, omega_, dt, frame_);
      if (in_.renormalize) q_ = orient::normalized(q_);
    } else {
      euler_.angles = orient::euler_step(euler_, omega_, dt, frame_);
    }
  }

 private:
  Integration in_;
  orient::Vec3<double> omega_;
  orient::Frame frame_;
  Mat3<double> r_ = orient::identity_matrix<double>();
  Quat<double> q_ = orient::identity_quat<double>();
  orient::Euler<double> euler_{};
};

BodyState integrated(const Integration& in, int steps) {
  Integrator run(in);
  for (int n = 0; n < steps; ++n) run.step();
  return run.state();
}

int steps_at(const Integration& in, double fraction) { return int(std::lround(fraction * in.steps)); }

BodyState state_at(const Body& body, double fraction) {
  if (const auto* o = std::get_if<Orientation>(&body)) {
    std::optional<EulerState> e;
    if (o->rep.rfind("euler-", 0) == 0)
      e = EulerState{euler_sequence(o->rep.substr(6)),
                     orient::Vec3<double>(to_radians(o->value[0], o->degrees), to_radians(o->value[1], o->degrees),
                                  to_radians(o->value[2], o->degrees))};
    return {to_matrix(*o), e};
  }
  if (const auto* in = std::get_if<Interpolation>(&body)) return interpolated(*in, fraction);
  const auto& ig = std::get<Integration>(body);
  return integrated(ig, steps_at(ig, fraction));
}

double own_fraction(const Body& body) {
  if (const auto* in = std::get_if<Interpolation>(&body)) return in->t;
  return 1.0;  // an integration's own state is after all its steps
}

bool is_rotation(const Mat3<double>& m) {
  return orient::orthonormality_error(m) <= 1e-6 && orient::determinant(m) > 0;
}

// The world paths of body points: over t ∈ [0, 1] for an interpolation, over every step (at most `samples`
// evenly spread ones) for an integration.
std::vector<std::vector<orient::Vec3<double>>> trails_of(const Scene& s) {
  std::vector<Mat3<double>> maps;
  if (const auto* in = std::get_if<Interpolation>(&s.body)) {
    for (int i = 0; i < s.trails.samples; ++i) maps.push_back(interpolated(*in, double(i) / (s.trails.samples - 1)).map);
  } else if (const auto* ig = std::get_if<Integration>(&s.body)) {
    const int stride = std::max(1, (ig->steps + s.trails.samples - 2) / (s.trails.samples - 1));
    Integrator run(*ig);
    for (int n = 0;; ++n) {
      if (n % stride == 0 || n == ig->steps) maps.push_back(run.state().map);
      if (n == ig->steps) break;
      run.step();
    }
  }
  std::vector<std::vector<orient::Vec3<double>>> out;
  for (const auto& p : s.trails.points) {
    std::vector<orient::Vec3<double>> path;
    for (const auto& m : maps) path.push_back(m * orient::Vec3<double>(p[0], p[1], p[2]));
    out.push_back(std::move(path));
  }
  return out;
}

}  // namespace

orient::EulerSequence gimbal_sequence(const Scene& s) {
  if (!s.overlays.gimbal_rings.sequence.empty()) return euler_sequence(s.overlays.gimbal_rings.sequence);
  if (const auto* o = std::get_if<Orientation>(&s.body); o && o->rep.rfind("euler-", 0) == 0)
    return euler_sequence(o->rep.substr(6));
  if (const auto* in = std::get_if<Interpolation>(&s.body); in && in->method == "euler-lerp") return euler_sequence(in->seq);
  if (const auto* ig = std::get_if<Integration>(&s.body); ig && ig->rep.rfind("euler-", 0) == 0)
    return euler_sequence(ig->rep.substr(6));
  return euler_sequence("ZYX");
}

Mat3<double> body_matrix_at(const Body& body, double fraction) { return state_at(body, fraction).map; }
Mat3<double> body_matrix(const Body& body) { return body_matrix_at(body, own_fraction(body)); }

Scene frame_of(const Scene& s, int i, int n) {
  Scene out = s;
  const double f = n <= 1 ? 0.0 : double(i) / double(n - 1);
  if (auto* in = std::get_if<Interpolation>(&out.body)) in->t = f;
  if (auto* ig = std::get_if<Integration>(&out.body)) {
    // Frame i shows the run after round(f · steps) steps: shorten the run, keep its step size.
    ig->steps = steps_at(*ig, f);
  }
  return out;
}

Resolved resolve(const Scene& s) {
  Resolved r;
  const BodyState body = state_at(s.body, own_fraction(s.body));
  r.body = body.map;
  r.body_is_rotation = is_rotation(body.map);
  for (const auto& o : s.ghosts.orientations) r.ghosts.push_back(to_matrix(o));
  for (double t : s.ghosts.t) r.ghosts.push_back(body_matrix_at(s.body, t));
  if (s.ghosts.keys)
    if (const auto* in = std::get_if<Interpolation>(&s.body)) {
      r.ghosts.push_back(to_matrix(in->from));
      r.ghosts.push_back(to_matrix(in->to));
    }
  r.trails = trails_of(s);
  if (s.overlays.gimbal_rings.show) {
    const orient::EulerSequence seq = gimbal_sequence(s);
    if (body.euler && body.euler->seq == seq) {
      r.gimbal = GimbalState{seq, body.euler->angles};  // the angles as typed / integrated: exact at the lock
    } else {
      // A body that is not a rotation (matrix-lerp, drift) shows the rings of its nearest rotation.
      const Mat3<double> rot = r.body_is_rotation ? body.map : orient::nearest_rotation(body.map);
      r.gimbal = GimbalState{seq, orient::euler_from_matrix(rot, seq).euler.angles};
    }
  }
  return r;
}

}  // namespace scene

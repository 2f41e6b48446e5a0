#include "measure/criteria.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>

#include "orient/orient.hpp"
#include "orient/costs.hpp"

namespace measure {

namespace {

using Qd = orient::Quat<double>;
using Md = orient::Mat3<double>;
using Vd = orient::Vec3<double>;
using Ed = orient::Euler<double>;
using AAd = orient::AxisAngle<double>;

const orient::EulerSequence kSeq = *orient::parse_euler_sequence("ZYX");

// ---- timing: independent operations over small arrays (L1-resident), best of many batches ----

// Keeps the optimizer from dropping work whose results are never read.
template <class T>
void keep(const T& value) {
  asm volatile("" : : "r"(&value) : "memory");
}

constexpr int kArray = 256;
constexpr int kPasses = 16;  // the fewest passes over the array in one timed batch

// How the operations are timed: for about budget_s each, in batches of kArray * passes operations.
struct Timing {
  double budget_s = 0;
  int passes = kPasses;
};

template <class Op>
double best_ns_per_op(const Timing& t, Op&& op) {
  using clock = std::chrono::steady_clock;
  const auto stop = clock::now() + std::chrono::duration<double>(t.budget_s);
  double best = 1e300;
  int batches = 0;
  do {
    const auto t0 = clock::now();
    for (int p = 0; p < t.passes; ++p)
      for (int i = 0; i < kArray; ++i) op(i);
    const double ns = std::chrono::duration<double, std::nano>(clock::now() - t0).count();
    best = std::min(best, ns / (kArray * t.passes));
    ++batches;
  } while (clock::now() < stop || batches < 3);
  return best;
}

// The clock's step: the smallest non-zero difference between two readings. Linux's steady clock
// steps by tens of nanoseconds; a browser's (performance.now()) by 0.1 ms or more.
double clock_step_ns() {
  using clock = std::chrono::steady_clock;
  double step = 1e300;
  for (int i = 0; i < 5; ++i) {
    const auto t0 = clock::now();
    auto t1 = clock::now();
    while (t1 == t0) t1 = clock::now();
    step = std::min(step, std::chrono::duration<double, std::nano>(t1 - t0).count());
  }
  return step;
}

// Passes per batch, doubled from kPasses until a batch of the fastest operation (the Hamilton
// product) lasts 100 clock steps: the clock's step is then at most 1 % of a measured time. (Under a
// browser's 0.1 ms step a 4096-operation batch, a few µs, read as 0 ns.)
int calibrated_passes(const std::vector<Qd>& q1, const std::vector<Qd>& q2) {
  const double enough_ns = 100 * clock_step_ns();
  std::vector<Qd> composed(kArray);
  const auto product = [&](int i) {
    composed[i] = orient::compose(q2[i], q1[i]);
    keep(composed[i]);
  };
  int passes = kPasses;
  while (passes < (1 << 20) && best_ns_per_op(Timing{0, passes}, product) * kArray * passes < enough_ns) passes *= 2;
  return passes;
}

struct Samples {
  std::vector<Qd> q1, q2;
  std::vector<Md> m1, m2;
  std::vector<Ed> e1, e2;
  std::vector<AAd> a1, a2;
  std::vector<Vd> v;
};

Samples make_samples() {
  std::mt19937_64 rng(20191);  // fixed seed: the same rotations on every run
  std::normal_distribution<double> n(0, 1);
  const auto random_quat = [&] { return orient::canonical(orient::normalized(Qd{n(rng), n(rng), n(rng), n(rng)})); };
  Samples s;
  for (int i = 0; i < kArray; ++i) {
    const Qd a = random_quat(), b = random_quat();
    s.q1.push_back(a), s.q2.push_back(b);
    s.m1.push_back(orient::matrix_from_quat(a)), s.m2.push_back(orient::matrix_from_quat(b));
    s.e1.push_back(orient::euler_from_quat(a, kSeq).euler), s.e2.push_back(orient::euler_from_quat(b, kSeq).euler);
    s.a1.push_back(orient::axis_angle_from_quat(a)), s.a2.push_back(orient::axis_angle_from_quat(b));
    s.v.push_back(Vd(n(rng), n(rng), n(rng)));
  }
  return s;
}

template <class R>
void time_ops(const Timing& timing, const std::vector<R>& r1, const std::vector<R>& r2, const std::vector<Vd>& v,
              RepresentationFigures& f) {
  std::vector<R> composed(kArray);
  std::vector<Vd> rotated(kArray);
  f.compose.ns = best_ns_per_op(timing, [&](int i) {
    composed[i] = orient::compose(r2[i], r1[i]);
    keep(composed[i]);
  });
  f.rotate.ns = best_ns_per_op(timing, [&](int i) {
    rotated[i] = orient::rotate(r1[i], v[i]);
    keep(rotated[i]);
  });
}

// ---- interpolation and integration scenarios ----

// Path of a method from qa to qb, sampled for its angular speed: max deviation and length excess.
template <class Path>
void speed_figures(const Path& path, int samples, double arc, std::optional<double>& deviation,
                   std::optional<double>& excess) {
  deviation = orient::angular_speed_profile(path, samples).max_relative_deviation;
  // The length of the path as a fine polyline of geodesic pieces (exact for SLERP's great arc).
  constexpr int kSegments = 1000;
  double length = 0;
  for (int i = 0; i < kSegments; ++i)
    length += orient::angle_between(path(double(i) / kSegments), path(double(i + 1) / kSegments));
  excess = length / arc - 1;
}

void measure_interpolation(const ComparisonSetup& setup, std::vector<RepresentationFigures>& reps) {
  const auto& f = setup.interpolate_from;
  const auto& t = setup.interpolate_to;
  const Qd qa{f[0], f[1], f[2], f[3]}, qb{t[0], t[1], t[2], t[3]};
  const int n = setup.speed_samples;
  const double arc = setup.interpolate_angle;

  InterpolationFigures& m = reps[0].interpolation;
  m.method = "matrix-lerp";
  const Md half = orient::matrix_lerp(orient::matrix_from_quat(qa), orient::matrix_from_quat(qb), 0.5);
  m.det_at_half = orient::determinant(half);
  m.orthonormality_at_half = orient::orthonormality_error(half);

  InterpolationFigures& e = reps[1].interpolation;
  e.method = "euler-lerp";
  speed_figures([&](double s) { return orient::quat_from_euler(orient::euler_lerp(qa, qb, s, kSeq)); }, n, arc,
                e.speed_deviation, e.path_excess);

  InterpolationFigures& a = reps[2].interpolation;
  a.method = "rotvec-lerp";
  const Vd ra = orient::rotvec_from_quat(qa), rb = orient::rotvec_from_quat(qb);
  speed_figures([&](double s) { return orient::quat_from_rotvec((1 - s) * ra + s * rb); }, n, arc, a.speed_deviation,
                a.path_excess);

  InterpolationFigures& q = reps[3].interpolation;
  q.method = "slerp";
  speed_figures([&](double s) { return orient::slerp(qa, qb, s); }, n, arc, q.speed_deviation, q.path_excess);
  speed_figures([&](double s) { return orient::nlerp(qa, qb, s); }, n, arc, q.nlerp_speed_deviation,
                q.nlerp_path_excess);
  q.lerp_norm_at_half = orient::norm(orient::lerp(qa, qb, 0.5));
}

void measure_integration(const ComparisonSetup& setup, std::vector<RepresentationFigures>& reps) {
  const Vd w(setup.omega[0], setup.omega[1], setup.omega[2]);
  const auto omega = orient::constant_omega(w);
  orient::IntegrationSettings s;
  s.dt = setup.dt;
  s.steps = setup.steps;
  const Qd exact = orient::exact_rotation(w, setup.steps * setup.dt);
  const auto error = [&](const orient::IntegrationResult& r) { return orient::angle_between(r.orientation, exact); };

  orient::IntegrationSettings renorm = s;
  renorm.renormalize = true;
  const auto matrix = orient::integrate_matrix(omega, s);
  reps[0].integration = {error(matrix), matrix.drift, error(orient::integrate_matrix(omega, renorm)), ""};
  const auto euler = orient::integrate_euler(omega, s, Ed{kSeq, Vd(0, 0, 0)});
  reps[1].integration = {error(euler), euler.drift, std::nullopt, "Euler angles are always a rotation"};
  reps[2].integration = {std::nullopt, std::nullopt, std::nullopt, "no explicit step: integrate the quaternion"};
  const auto quat = orient::integrate_quat(omega, s);
  reps[3].integration = {error(quat), quat.drift, error(orient::integrate_quat(omega, renorm)), ""};
}

}  // namespace

Comparison measure_comparison(double time_budget_s) {
  Comparison c;
  const Qd from = orient::quat_from_axis_angle(AAd{Vd(1, 0, 0), std::numbers::pi / 6});
  const Qd to = orient::quat_from_axis_angle(AAd{Vd(0, 1, 1), 5 * std::numbers::pi / 6});
  c.setup.interpolate_from = {from.w, from.x, from.y, from.z};
  c.setup.interpolate_to = {to.w, to.x, to.y, to.z};
  c.setup.interpolate_angle = orient::angle_between(from, to);

  c.reps.resize(4);
  RepresentationFigures &m = c.reps[0], &e = c.reps[1], &a = c.reps[2], &q = c.reps[3];
  m.key = "matrix", m.title = "Matrix";
  e.key = "euler-ZYX", e.title = "Euler ZYX";
  a.key = "axis-angle", a.title = "Axis-angle";
  q.key = "quat", q.title = "Quaternion";
  m.compose.route = "R2 R1 (matrix product)";
  m.rotate.route = "R v";
  e.compose.route = "via quaternions: 2 conversions in, 1 out";
  e.rotate.route = "build the matrix, then R v";
  a.compose.route = "via quaternions: 2 conversions in, 1 out";
  a.rotate.route = "Rodrigues' formula";
  q.compose.route = "Hamilton product q2 q1";
  q.rotate.route = "q v q^-1 as v + 2w(r x v) + 2r x (r x v)";

  // Counted by orient (costs.hpp): its own templated code run on the counting scalar.
  const auto costs = orient::counted_costs();  // matrix, Euler ZYX, axis-angle, quaternion
  for (std::size_t i = 0; i < 4; ++i) {
    c.reps[i].numbers = costs[i].numbers_stored;
    c.reps[i].compose.counted = costs[i].compose;
    c.reps[i].rotate.counted = costs[i].rotate;
    c.reps[i].to_matrix = costs[i].to_matrix;
  }
  OpFigures naive;
  naive.route = "q v q^-1 as two Hamilton products";
  naive.counted = costs[3].rotate_alt;

  const Samples s = make_samples();

  const auto t0 = std::chrono::steady_clock::now();
  // 4 representations × (compose, rotate) + the naive rotation
  const Timing timing{time_budget_s / 9, calibrated_passes(s.q1, s.q2)};
  c.setup.timing_batch = kArray * timing.passes;
  time_ops(timing, s.m1, s.m2, s.v, m);
  time_ops(timing, s.e1, s.e2, s.v, e);
  time_ops(timing, s.a1, s.a2, s.v, a);
  time_ops(timing, s.q1, s.q2, s.v, q);
  std::vector<Vd> rotated(kArray);
  naive.ns = best_ns_per_op(timing, [&](int i) {
    rotated[i] = orient::rotate_naive(s.q1[i], s.v[i]);
    keep(rotated[i]);
  });
  q.rotate_naive = naive;
  c.setup.timing_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  measure_interpolation(c.setup, c.reps);
  measure_integration(c.setup, c.reps);
  return c;
}

}  // namespace measure

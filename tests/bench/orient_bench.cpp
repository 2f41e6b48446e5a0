// orient vs GLM (dquat, dmat3) vs Eigen (Quaterniond, Matrix3d) in one run, for the lecture's
// criteria (slide "Criteria for Orientation Formats"): compose, rotate one vector, rotate 10⁶
// vectors (with memcpy of the same bytes as the bandwidth baseline), each conversion, slerp.
// Every benchmark cycles through 1024 precomputed random inputs so nothing constant-folds, and
// hands each result to benchmark::DoNotOptimize.
#include <cstring>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>

#include "orient/glm_interop.hpp"
#include "orient/orient.hpp"

namespace {

using namespace orient;
constexpr std::size_t kN = 1024, kMask = kN - 1;

struct Data {
  std::vector<Quat<double>> q;
  std::vector<Mat3<double>> m;
  std::vector<Euler<double>> e;
  std::vector<AxisAngle<double>> aa;
  std::vector<Vec3<double>> rv, v;
  std::vector<glm::dquat> gq;
  std::vector<glm::dmat3> gm;
  std::vector<glm::dvec3> gv;
  std::vector<Eigen::Quaterniond> eq;
  std::vector<Eigen::Matrix3d> em;
  std::vector<Eigen::Vector3d> ev;
  std::vector<double> t;
};

const Data& data() {
  static const Data d = [] {
    Data d;
    std::mt19937_64 rng(7);
    std::normal_distribution<double> n;
    std::uniform_real_distribution<double> u(0, 1);
    const EulerSequence zyx = *parse_euler_sequence("XYZ");
    for (std::size_t i = 0; i < kN; ++i) {
      const Quat<double> q = normalized(Quat<double>{n(rng), n(rng), n(rng), n(rng)});
      d.q.push_back(q);
      d.m.push_back(matrix_from_quat(q));
      d.e.push_back(euler_from_quat(q, zyx).euler);
      d.aa.push_back(axis_angle_from_quat(q));
      d.rv.push_back(rotvec_from_quat(q));
      d.v.emplace_back(n(rng), n(rng), n(rng));
      d.gq.push_back(to_glm(q));
      d.gm.push_back(d.m.back());
      d.gv.push_back(d.v.back());
      d.eq.emplace_back(q.w, q.x, q.y, q.z);
      Eigen::Matrix3d em;  // the very matrices orient and GLM get (not Eigen's own toRotationMatrix rounding)
      for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) em(r, c) = d.m.back()[c][r];
      d.em.push_back(em);
      d.ev.emplace_back(d.v.back().x, d.v.back().y, d.v.back().z);
      d.t.push_back(u(rng));
    }
    return d;
  }();
  return d;
}

// Runs op(i) for i cycling through the inputs; one item per call.
template <class Op>
void run(benchmark::State& state, Op op) {
  std::size_t i = 0;
  for (auto _ : state) {
    auto r = op(i & kMask);
    benchmark::DoNotOptimize(r);
    ++i;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

// ---- compose ---------------------------------------------------------------------------------
void Compose_Orient_Quat(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return compose(d.q[i], d.q[(i + 1) & kMask]); }); }
void Compose_Orient_Matrix(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return compose(d.m[i], d.m[(i + 1) & kMask]); }); }
void Compose_Orient_AxisAngle(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return compose(d.aa[i], d.aa[(i + 1) & kMask]); }); }
void Compose_Orient_Euler(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return compose(d.e[i], d.e[(i + 1) & kMask]); }); }
void Compose_Glm_Dquat(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return d.gq[i] * d.gq[(i + 1) & kMask]; }); }
void Compose_Glm_Dmat3(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return d.gm[i] * d.gm[(i + 1) & kMask]; }); }
void Compose_Eigen_Quaterniond(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return Eigen::Quaterniond(d.eq[i] * d.eq[(i + 1) & kMask]); }); }
void Compose_Eigen_Matrix3d(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return Eigen::Matrix3d(d.em[i] * d.em[(i + 1) & kMask]); }); }

// ---- rotate one vector -----------------------------------------------------------------------
void Rotate_Orient_Quat(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return rotate(d.q[i], d.v[(i + 3) & kMask]); }); }
void Rotate_Orient_QuatNaive(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return rotate_naive(d.q[i], d.v[(i + 3) & kMask]); }); }
void Rotate_Orient_Matrix(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return rotate(d.m[i], d.v[(i + 3) & kMask]); }); }
void Rotate_Orient_AxisAngle(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return rotate(d.aa[i], d.v[(i + 3) & kMask]); }); }
void Rotate_Orient_Euler(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return rotate(d.e[i], d.v[(i + 3) & kMask]); }); }
void Rotate_Glm_Dquat(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return d.gq[i] * d.gv[(i + 3) & kMask]; }); }
void Rotate_Glm_Dmat3(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return d.gm[i] * d.gv[(i + 3) & kMask]; }); }
void Rotate_Eigen_Quaterniond(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return Eigen::Vector3d(d.eq[i] * d.ev[(i + 3) & kMask]); }); }
void Rotate_Eigen_Matrix3d(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return Eigen::Vector3d(d.em[i] * d.ev[(i + 3) & kMask]); }); }

// ---- rotate 10⁶ vectors (bandwidth; memcpy of the same bytes is the ceiling) ------------------
constexpr std::size_t kBatch = 1000000;

template <class V, class F>
void batch(benchmark::State& state, F f) {
  std::vector<V> in(kBatch), out(kBatch);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n;
  for (auto& x : in) x = V(n(rng), n(rng), n(rng));
  for (auto _ : state) {
    f(in.data(), out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * kBatch));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * kBatch * sizeof(V)));
}

void Batch_Memcpy(benchmark::State& s) {
  batch<Vec3<double>>(s, [](const Vec3<double>* in, Vec3<double>* out) { std::memcpy(out, in, kBatch * sizeof(*in)); });
}
// rotate_batch converts the quaternion to a matrix once; QuatPerVector is the cross-product form
// applied to each vector (what GLM's and Eigen's q * v do).
void Batch_Orient_Quat(benchmark::State& s) {
  const Quat<double> q = data().q[0];
  batch<Vec3<double>>(s, [q](const Vec3<double>* in, Vec3<double>* out) { rotate_batch(q, std::span<const Vec3<double>>(in, kBatch), std::span<Vec3<double>>(out, kBatch)); });
}
void Batch_Orient_QuatPerVector(benchmark::State& s) {
  const Quat<double> q = data().q[0];
  batch<Vec3<double>>(s, [q](const Vec3<double>* in, Vec3<double>* out) { for (std::size_t i = 0; i < kBatch; ++i) out[i] = rotate(q, in[i]); });
}
void Batch_Orient_Matrix(benchmark::State& s) {
  const Mat3<double> m = data().m[0];
  batch<Vec3<double>>(s, [m](const Vec3<double>* in, Vec3<double>* out) { rotate_batch(m, std::span<const Vec3<double>>(in, kBatch), std::span<Vec3<double>>(out, kBatch)); });
}
void Batch_Glm_Dquat(benchmark::State& s) {
  const glm::dquat q = data().gq[0];
  batch<glm::dvec3>(s, [q](const glm::dvec3* in, glm::dvec3* out) { for (std::size_t i = 0; i < kBatch; ++i) out[i] = q * in[i]; });
}
void Batch_Glm_Dmat3(benchmark::State& s) {
  const glm::dmat3 m = data().gm[0];
  batch<glm::dvec3>(s, [m](const glm::dvec3* in, glm::dvec3* out) { for (std::size_t i = 0; i < kBatch; ++i) out[i] = m * in[i]; });
}
void Batch_Eigen_Quaterniond(benchmark::State& s) {
  const Eigen::Quaterniond q = data().eq[0];
  batch<Eigen::Vector3d>(s, [q](const Eigen::Vector3d* in, Eigen::Vector3d* out) { for (std::size_t i = 0; i < kBatch; ++i) out[i] = q * in[i]; });
}
void Batch_Eigen_Matrix3d(benchmark::State& s) {
  const Eigen::Matrix3d m = data().em[0];
  batch<Eigen::Vector3d>(s, [m](const Eigen::Vector3d* in, Eigen::Vector3d* out) { for (std::size_t i = 0; i < kBatch; ++i) out[i] = m * in[i]; });
}

// ---- conversions ----------------------------------------------------------------------------
const EulerSequence kXYZ{{Axis::X, Axis::Y, Axis::Z}, true};
void Convert_Orient_QuatToMatrix(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return matrix_from_quat(d.q[i]); }); }
void Convert_Orient_MatrixToQuat(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return quat_from_matrix(d.m[i]); }); }
void Convert_Orient_QuatToEuler(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return euler_from_quat(d.q[i], kXYZ); }); }
void Convert_Orient_EulerToQuat(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return quat_from_euler(d.e[i]); }); }
void Convert_Orient_EulerToMatrix(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return matrix_from_euler(d.e[i]); }); }
void Convert_Orient_MatrixToEuler(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return euler_from_matrix(d.m[i], kXYZ); }); }
void Convert_Orient_QuatToAxisAngle(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return axis_angle_from_quat(d.q[i]); }); }
void Convert_Orient_AxisAngleToQuat(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return quat_from_axis_angle(d.aa[i]); }); }
void Convert_Orient_QuatToRotvec(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return rotvec_from_quat(d.q[i]); }); }
void Convert_Orient_RotvecToQuat(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return quat_from_rotvec(d.rv[i]); }); }
void Convert_Glm_QuatToMatrix(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return glm::mat3_cast(d.gq[i]); }); }
void Convert_Glm_MatrixToQuat(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return glm::quat_cast(d.gm[i]); }); }
void Convert_Glm_EulerToMatrix(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { const auto& a = d.e[i].angles; return glm::eulerAngleXYZ(a[0], a[1], a[2]); }); }
void Convert_Glm_MatrixToEuler(benchmark::State& s) {
  const auto& d = data();
  run(s, [&](std::size_t i) { glm::dvec3 a; glm::extractEulerAngleXYZ(glm::dmat4(d.gm[i]), a.x, a.y, a.z); return a; });
}
void Convert_Glm_AxisAngleToQuat(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return glm::angleAxis(d.aa[i].angle, d.aa[i].axis); }); }
void Convert_Glm_QuatToAxisAngle(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return std::make_pair(glm::angle(d.gq[i]), glm::axis(d.gq[i])); }); }
void Convert_Eigen_QuatToMatrix(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return Eigen::Matrix3d(d.eq[i].toRotationMatrix()); }); }
void Convert_Eigen_MatrixToQuat(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return Eigen::Quaterniond(d.em[i]); }); }
void Convert_Eigen_MatrixToEuler(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return Eigen::Vector3d(d.em[i].eulerAngles(0, 1, 2)); }); }
void Convert_Eigen_QuatToAxisAngle(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return Eigen::AngleAxisd(d.eq[i]); }); }
void Convert_Eigen_AxisAngleToQuat(benchmark::State& s) {
  const auto& d = data();
  run(s, [&](std::size_t i) { const auto& a = d.aa[i]; return Eigen::Quaterniond(Eigen::AngleAxisd(a.angle, Eigen::Vector3d(a.axis.x, a.axis.y, a.axis.z))); });
}

// ---- interpolation --------------------------------------------------------------------------
void Slerp_Orient(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return slerp(d.q[i], d.q[(i + 1) & kMask], d.t[i]); }); }
void Nlerp_Orient(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return nlerp(d.q[i], d.q[(i + 1) & kMask], d.t[i]); }); }
void Slerp_Glm(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return glm::slerp(d.gq[i], d.gq[(i + 1) & kMask], d.t[i]); }); }
void Slerp_Eigen(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return d.eq[i].slerp(d.t[i], d.eq[(i + 1) & kMask]); }); }
void MatrixLerp_Orient(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return matrix_lerp(d.m[i], d.m[(i + 1) & kMask], d.t[i]); }); }
void EulerLerp_Orient(benchmark::State& s) { const auto& d = data(); run(s, [&](std::size_t i) { return euler_lerp(d.e[i], d.e[(i + 1) & kMask], d.t[i]); }); }

}  // namespace

BENCHMARK(Compose_Orient_Quat);
BENCHMARK(Compose_Glm_Dquat);
BENCHMARK(Compose_Eigen_Quaterniond);
BENCHMARK(Compose_Orient_Matrix);
BENCHMARK(Compose_Glm_Dmat3);
BENCHMARK(Compose_Eigen_Matrix3d);
BENCHMARK(Compose_Orient_AxisAngle);
BENCHMARK(Compose_Orient_Euler);
BENCHMARK(Rotate_Orient_Quat);
BENCHMARK(Rotate_Orient_QuatNaive);
BENCHMARK(Rotate_Glm_Dquat);
BENCHMARK(Rotate_Eigen_Quaterniond);
BENCHMARK(Rotate_Orient_Matrix);
BENCHMARK(Rotate_Glm_Dmat3);
BENCHMARK(Rotate_Eigen_Matrix3d);
BENCHMARK(Rotate_Orient_AxisAngle);
BENCHMARK(Rotate_Orient_Euler);
BENCHMARK(Batch_Memcpy)->Unit(benchmark::kMillisecond);
BENCHMARK(Batch_Orient_Quat)->Unit(benchmark::kMillisecond);
BENCHMARK(Batch_Orient_QuatPerVector)->Unit(benchmark::kMillisecond);
BENCHMARK(Batch_Glm_Dquat)->Unit(benchmark::kMillisecond);
BENCHMARK(Batch_Eigen_Quaterniond)->Unit(benchmark::kMillisecond);
BENCHMARK(Batch_Orient_Matrix)->Unit(benchmark::kMillisecond);
BENCHMARK(Batch_Glm_Dmat3)->Unit(benchmark::kMillisecond);
BENCHMARK(Batch_Eigen_Matrix3d)->Unit(benchmark::kMillisecond);
BENCHMARK(Convert_Orient_QuatToMatrix);
BENCHMARK(Convert_Glm_QuatToMatrix);
BENCHMARK(Convert_Eigen_QuatToMatrix);
BENCHMARK(Convert_Orient_MatrixToQuat);
BENCHMARK(Convert_Glm_MatrixToQuat);
BENCHMARK(Convert_Eigen_MatrixToQuat);
BENCHMARK(Convert_Orient_QuatToEuler);
BENCHMARK(Convert_Orient_EulerToQuat);
BENCHMARK(Convert_Orient_EulerToMatrix);
BENCHMARK(Convert_Glm_EulerToMatrix);
BENCHMARK(Convert_Orient_MatrixToEuler);
BENCHMARK(Convert_Glm_MatrixToEuler);
BENCHMARK(Convert_Eigen_MatrixToEuler);
BENCHMARK(Convert_Orient_QuatToAxisAngle);
BENCHMARK(Convert_Glm_QuatToAxisAngle);
BENCHMARK(Convert_Eigen_QuatToAxisAngle);
BENCHMARK(Convert_Orient_AxisAngleToQuat);
BENCHMARK(Convert_Glm_AxisAngleToQuat);
BENCHMARK(Convert_Eigen_AxisAngleToQuat);
BENCHMARK(Convert_Orient_QuatToRotvec);
BENCHMARK(Convert_Orient_RotvecToQuat);
BENCHMARK(Slerp_Orient);
BENCHMARK(Slerp_Glm);
BENCHMARK(Slerp_Eigen);
BENCHMARK(Nlerp_Orient);
BENCHMARK(MatrixLerp_Orient);
BENCHMARK(EulerLerp_Orient);

BENCHMARK_MAIN();

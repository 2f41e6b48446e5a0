// The calculator against an independent implementation (Eigen) on thousands of rotations, every
// REP pair's direction covered, the edge cases included: identity, 180° turns, angles of
// 1e-9 and π − 1e-9, every Euler sequence at and near gimbal lock, non-unit quaternions.
// Rotations are compared as matrices (Eigen's eulerAngles is not scipy-canonical, angles would not
// compare), to 1e-12; canonical ranges are checked on the printed numbers.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "reference_util.hpp"
#include "run_binary.hpp"

namespace {

using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using clitest::all_reps;
using clitest::is_proper;
using clitest::kSeqs;
using clitest::reference_matrix;

// The canonical ranges (docs/calculator.md), on printed numbers.
void expect_canonical(const std::string& rep, const std::vector<double>& v, bool degrees, const std::string& where) {
  const double pi = degrees ? 180 : M_PI, eps = 1e-12 * pi;
  if (rep == "quat" || rep == "quat-xyzw") {
    const double w = rep == "quat" ? v[0] : v[3];
    const double x = rep == "quat" ? v[1] : v[0], y = rep == "quat" ? v[2] : v[1], z = rep == "quat" ? v[3] : v[2];
    EXPECT_GE(w, 0) << where;
    if (w == 0) {
      EXPECT_GT(x != 0 ? x : (y != 0 ? y : z), 0) << where;
    }
    EXPECT_NEAR(w * w + x * x + y * y + z * z, 1, 1e-15) << where;
  } else if (rep == "axis-angle") {
    EXPECT_NEAR(v[0] * v[0] + v[1] * v[1] + v[2] * v[2], 1, 1e-15) << where;
    EXPECT_GE(v[3], 0) << where;
    EXPECT_LE(v[3], pi + eps) << where;
    if (v[3] == 0) {
      EXPECT_TRUE(v[0] == 1 && v[1] == 0 && v[2] == 0) << where << ": identity is 1 0 0 0";
    }
  } else if (rep == "rotvec") {
    EXPECT_LE(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), pi + eps) << where;
  } else if (rep.rfind("euler-", 0) == 0) {
    EXPECT_LE(std::abs(v[0]), pi + eps) << where;
    EXPECT_LE(std::abs(v[2]), pi + eps) << where;
    if (is_proper(rep.substr(6))) {
      EXPECT_GE(v[1], -eps) << where;
      EXPECT_LE(v[1], pi + eps) << where;
    } else {
      EXPECT_LE(std::abs(v[1]), pi / 2 + eps) << where;
    }
  }
}

std::string join(const std::vector<std::vector<double>>& rows) {
  std::string s;
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (i) s += ' ';
      s += clitest::format17(r[i]);
    }
    s += '\n';
  }
  return s;
}

// Lines the calculator flagged with a gimbal-lock warning (the rule then moves up to ~1e-7 rad).
std::set<std::size_t> locked_lines(const std::string& err) {
  std::set<std::size_t> lines;
  std::istringstream s(err);
  for (std::string l; std::getline(s, l);) {
    const auto p = l.find(": line ");
    if (p != std::string::npos && l.find("gimbal lock") != std::string::npos)
      lines.insert(std::stoul(l.substr(p + 7)));
  }
  return lines;
}

Quaterniond random_quat(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  return Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
}

// The test set, as quaternions (w x y z, not all unit): random ones and the edge cases.
std::vector<std::vector<double>> quaternion_cases() {
  std::mt19937_64 rng(12345);
  std::vector<std::vector<double>> q;
  const auto add = [&](const Quaterniond& r, double scale = 1) {
    q.push_back({r.w() * scale, r.x() * scale, r.y() * scale, r.z() * scale});
  };
  add(Quaterniond::Identity());
  for (int a = 0; a < 3; ++a) add(Quaterniond(AngleAxisd(M_PI, Vector3d::Unit(a))));
  for (int i = 0; i < 20; ++i) {
    const Vector3d axis = random_quat(rng).vec().normalized();
    for (double angle : {M_PI, 1e-9, M_PI - 1e-9, 1e-15, M_PI / 2}) add(Quaterniond(AngleAxisd(angle, axis)));
  }
  // Every sequence at and near gimbal lock: middle angle at its singular value, ±1e-9, ±1e-6.
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  for (const char* s : kSeqs) {
    const std::string seq = s;
    for (double singular : is_proper(seq) ? std::vector<double>{0, M_PI} : std::vector<double>{-M_PI / 2, M_PI / 2})
      for (double off : {0.0, 1e-9, -1e-9, 1e-6, -1e-6}) {
        const std::vector<double> e = {u(rng), singular + off, u(rng)};
        add(Quaterniond(reference_matrix("euler-" + seq, e, false)));
      }
  }
  for (int i = 0; i < 2000; ++i) add(random_quat(rng));
  for (int i = 0; i < 50; ++i) add(random_quat(rng), i % 2 ? 1e-3 : 1e3);  // non-unit inputs
  return q;
}

struct Checked {
  std::size_t lines = 0, locked = 0;
};

// Runs `convert` over `inputs` and checks every output line against Eigen.
Checked check_convert(const std::string& from, const std::string& to, const std::vector<std::vector<double>>& inputs,
                      bool degrees) {
  std::vector<std::string> args = {"convert", "--from", from, "--to", to};
  if (degrees) args.push_back("--degrees");
  const auto r = clitest::run(args, join(inputs));
  EXPECT_EQ(r.status, 0) << from << " -> " << to << ": " << r.err.substr(0, 300);
  const auto outputs = clitest::parse_lines(r.out);
  EXPECT_EQ(outputs.size(), inputs.size()) << from << " -> " << to;
  const std::set<std::size_t> locked = locked_lines(r.err);
  Checked c;
  for (std::size_t i = 0; i < std::min(inputs.size(), outputs.size()); ++i) {
    const std::string where = from + " -> " + to + " line " + std::to_string(i + 1);
    const Matrix3d want = reference_matrix(from, inputs[i], degrees);
    const Matrix3d got = reference_matrix(to, outputs[i], degrees);
    const bool lock = locked.count(i + 1) > 0;
    // At lock the rule a3 = 0 moves the rotation by up to ~1e-7 · |a3| (the threshold).
    const double tol = lock ? 1e-6 : 1e-12;
    EXPECT_LE((got - want).cwiseAbs().maxCoeff(), tol) << where << (lock ? " (gimbal lock)" : "");
    expect_canonical(to, outputs[i], degrees, where);
    ++c.lines;
    c.locked += lock;
  }
  return c;
}

TEST(Reference, QuaternionToEveryRepAgreesWithEigen) {
  const auto q = quaternion_cases();
  std::size_t locked_euler = 0;
  for (const std::string& to : all_reps()) locked_euler += check_convert("quat", to, q, false).locked;
  EXPECT_GE(q.size(), 2000u);
  EXPECT_GT(locked_euler, 24u * 2);  // the exact-lock cases of every sequence were flagged
}

// Inputs of every REP, built by Eigen from the same rotations.
std::vector<std::vector<double>> inputs_as(const std::string& rep, const std::vector<std::vector<double>>& quats,
                                           std::mt19937_64& rng, bool degrees) {
  const double k = degrees ? 180 / M_PI : 1.0;
  std::uniform_real_distribution<double> u(-2 * M_PI, 2 * M_PI);
  std::vector<std::vector<double>> out;
  for (const auto& qv : quats) {
    const Quaterniond q = Quaterniond(qv[0], qv[1], qv[2], qv[3]).normalized();
    if (rep == "quat-xyzw") out.push_back({qv[1], qv[2], qv[3], qv[0]});
    else if (rep == "matrix") {
      const Matrix3d m = q.toRotationMatrix();
      out.push_back({m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)});
    } else if (rep == "axis-angle") {
      const AngleAxisd a(q);
      const double scale = 0.5 + (out.size() % 7);  // non-unit axes
      out.push_back({a.axis().x() * scale, a.axis().y() * scale, a.axis().z() * scale, a.angle() * k});
    } else if (rep == "rotvec") {
      const AngleAxisd a(q);
      out.push_back({a.axis().x() * a.angle() * k, a.axis().y() * a.angle() * k, a.axis().z() * a.angle() * k});
    } else {
      // Any three angles are a rotation: random ones (outside the canonical ranges too).
      out.push_back({u(rng) * k, u(rng) * k, u(rng) * k});
    }
  }
  return out;
}

TEST(Reference, EveryRepToMatrixAgreesWithEigen) {
  // Every REP in, matrix out (quat → every REP above covers every REP out). With --degrees too for
  // REPs with angles: a sample of the Euler conventions (each run is a process start, and slow
  // under the sanitizers).
  std::mt19937_64 rng(777);
  const auto q = quaternion_cases();
  for (const std::string& from : all_reps()) {
    if (from == "quat") continue;
    check_convert(from, "matrix", inputs_as(from, q, rng, false), false);
  }
  for (const std::string from : {"axis-angle", "rotvec", "euler-ZYX", "euler-xyz", "euler-zxz", "euler-YXY",
                                 "euler-XZY", "euler-yzy"})
    check_convert(from, "matrix", inputs_as(from, q, rng, true), true);
}

TEST(Reference, MatrixAndEulerInputsToOtherReps) {
  // The matrix route (Shepperd), and Euler → Euler re-canonicalization across conventions.
  std::mt19937_64 rng(4242);
  const auto q = quaternion_cases();
  const auto m = inputs_as("matrix", q, rng, false);
  for (const std::string to : {"quat", "axis-angle", "rotvec", "euler-ZYX", "euler-zxz", "euler-YZY"})
    check_convert("matrix", to, m, false);
  const auto e = inputs_as("euler-ZYX", q, rng, true);
  for (const std::string to : {"euler-XYZ", "euler-zyz", "euler-yxz"}) check_convert("euler-ZYX", to, e, true);
}

}  // namespace

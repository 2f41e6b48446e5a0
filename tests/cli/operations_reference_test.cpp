// compose, rotate, inverse, between, mean and align through the binary against Eigen alone
// (reference_util.hpp): thousands of lines for the per-line operations, dozens of whole inputs
// for mean and align (each one answer per run). Rotations compared as matrices to 1e-12.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "reference_util.hpp"
#include "run_binary.hpp"

namespace {

using clitest::reference_matrix;
using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using Lines = std::vector<std::vector<double>>;

constexpr int kLines = 3000;

Quaterniond random_quat(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  return Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
}
Vector3d random_vec(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  return Vector3d(n(rng), n(rng), n(rng));
}

// One random rotation's numbers in `rep` (radians), built by Eigen; Euler: any three angles.
std::vector<double> random_rotation(const std::string& rep, std::mt19937_64& rng) {
  const Quaterniond q = random_quat(rng);
  if (rep == "quat") return {q.w(), q.x(), q.y(), q.z()};
  if (rep == "matrix") {
    const Matrix3d m = q.toRotationMatrix();
    return {m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)};
  }
  const AngleAxisd a(q);
  if (rep == "axis-angle") return {a.axis().x() * 2, a.axis().y() * 2, a.axis().z() * 2, a.angle()};
  if (rep == "rotvec") return {a.axis().x() * a.angle(), a.axis().y() * a.angle(), a.axis().z() * a.angle()};
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  return {u(rng), u(rng), u(rng)};
}

std::string join(const Lines& rows) {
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

std::vector<double> slice(const std::vector<double>& v, std::size_t from, std::size_t n) {
  return std::vector<double>(v.begin() + static_cast<long>(from), v.begin() + static_cast<long>(from + n));
}

double max_diff(const Matrix3d& a, const Matrix3d& b) { return (a - b).cwiseAbs().maxCoeff(); }

// Runs args over `inputs`: one output line per input line, exit 0.
Lines run_lines(const std::vector<std::string>& args, const Lines& inputs) {
  const auto r = clitest::run(args, join(inputs));
  EXPECT_EQ(r.status, 0) << r.err.substr(0, 300);
  const Lines out = clitest::parse_lines(r.out);
  EXPECT_EQ(out.size(), inputs.size());
  return out;
}

std::size_t count_of(const std::string& rep) {
  return rep == "matrix" ? 9 : (rep == "quat" || rep == "axis-angle" ? 4 : 3);
}

TEST(OperationsReference, ComposeAgreesWithEigen) {
  std::mt19937_64 rng(1801);
  const std::pair<std::string, std::string> pairs[] = {
      {"quat", "quat"}, {"matrix", "matrix"}, {"axis-angle", "euler-ZYX"}, {"euler-xyz", "rotvec"}, {"rotvec", "matrix"}};
  for (const auto& [from, to] : pairs) {
    Lines in;
    for (int i = 0; i < kLines; ++i) {
      std::vector<double> line;
      for (int k = 0; k < 2 + i % 3; ++k) {
        const auto r = random_rotation(from, rng);
        line.insert(line.end(), r.begin(), r.end());
      }
      in.push_back(line);
    }
    const Lines out = run_lines({"compose", "--from", from, "--to", to}, in);
    const std::size_t n = count_of(from);
    for (std::size_t i = 0; i < std::min(in.size(), out.size()); ++i) {
      Matrix3d want = Matrix3d::Identity();
      for (std::size_t k = 0; k < in[i].size(); k += n) want = reference_matrix(from, slice(in[i], k, n), false) * want;
      ASSERT_LT(max_diff(reference_matrix(to, out[i], false), want), 1e-12) << from << "->" << to << " line " << i + 1;
    }
  }
}

TEST(OperationsReference, RotateAndInverseAgreeWithEigen) {
  std::mt19937_64 rng(1802);
  for (const std::string from : {"quat", "matrix", "axis-angle", "euler-ZXZ", "euler-yxz"}) {
    Lines in, inv_in;
    for (int i = 0; i < kLines; ++i) {
      std::vector<double> line = random_rotation(from, rng);
      inv_in.push_back(line);
      for (int k = 0; k < 1 + i % 4; ++k) {
        const Vector3d v = random_vec(rng) * std::pow(10.0, i % 7 - 3);
        line.insert(line.end(), {v.x(), v.y(), v.z()});
      }
      in.push_back(line);
    }
    const std::size_t n = count_of(from);
    const Lines out = run_lines({"rotate", "--from", from}, in);
    for (std::size_t i = 0; i < std::min(in.size(), out.size()); ++i) {
      const Matrix3d r = reference_matrix(from, slice(in[i], 0, n), false);
      ASSERT_EQ(out[i].size(), in[i].size() - n);
      for (std::size_t k = n; k < in[i].size(); k += 3) {
        const Vector3d v(in[i][k], in[i][k + 1], in[i][k + 2]);
        const Vector3d got(out[i][k - n], out[i][k - n + 1], out[i][k - n + 2]);
        ASSERT_LT((got - r * v).norm(), 1e-14 * v.norm()) << from << " line " << i + 1;
      }
    }
    const Lines inv = run_lines({"inverse", "--from", from}, inv_in);
    for (std::size_t i = 0; i < std::min(inv_in.size(), inv.size()); ++i)
      ASSERT_LT(max_diff(reference_matrix(from, inv[i], false), reference_matrix(from, inv_in[i], false).transpose()),
                1e-12)
          << from << " line " << i + 1;
  }
}

// Eigen's FromTwoVectors is the same minimal rotation; towards antiparallel it loses digits (it
// normalizes (1 + v̂·ŵ, v̂ × ŵ)), so for v̂·ŵ < −0.9 only R v̂ = ŵ is compared.
TEST(OperationsReference, BetweenAgreesWithEigen) {
  std::mt19937_64 rng(1803);
  Lines in;
  for (int i = 0; i < 3 * kLines; ++i) {
    const Vector3d v = random_vec(rng) * std::pow(10.0, i % 5 - 2);
    Vector3d w = random_vec(rng);
    if (i % 4 == 1) w = 3 * v + random_vec(rng).normalized() * v.norm() * std::pow(10.0, -(i % 13));
    if (i % 4 == 2) w = -v + random_vec(rng).normalized() * v.norm() * std::pow(10.0, -(i % 13));
    in.push_back({v.x(), v.y(), v.z(), w.x(), w.y(), w.z()});
  }
  const Lines out = run_lines({"between", "--to", "matrix"}, in);
  for (std::size_t i = 0; i < std::min(in.size(), out.size()); ++i) {
    const Vector3d v = Vector3d(in[i][0], in[i][1], in[i][2]).normalized();
    const Vector3d w = Vector3d(in[i][3], in[i][4], in[i][5]).normalized();
    const Matrix3d got = reference_matrix("matrix", out[i], false);
    ASSERT_LT((got * v - w).norm(), 1e-13) << "line " << i + 1;
    if (v.dot(w) > -0.9) {
      ASSERT_LT(max_diff(got, Quaterniond::FromTwoVectors(v, w).toRotationMatrix()), 1e-12) << "line " << i + 1;
    }
  }
}

// The mean of clustered and spread sets, weighted or not, against Eigen's eigensolver of M.
TEST(OperationsReference, MeanAgreesWithEigen) {
  std::mt19937_64 rng(1804);
  std::uniform_real_distribution<double> u(0, 2);
  for (int run = 0; run < 24; ++run) {
    const bool weighted = run % 2;
    const std::string from = run % 3 == 0 ? "quat" : (run % 3 == 1 ? "matrix" : "rotvec");
    const Quaterniond centre = random_quat(rng);
    Lines in;
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    for (int i = 0; i < 200; ++i) {
      const Quaterniond d = random_quat(rng);
      const double spread = run < 12 ? 0.2 : 1.0;
      Quaterniond q = Quaterniond(centre.coeffs() + spread * d.coeffs()).normalized();
      if (i % 2) q.coeffs() = -q.coeffs();  // q and −q are the same rotation
      const Matrix3d r = q.toRotationMatrix();
      const Quaterniond qr(r);  // the rotation as the REP will carry it
      std::vector<double> line = from == "quat"     ? std::vector<double>{q.w(), q.x(), q.y(), q.z()}
                                 : from == "matrix" ? std::vector<double>{r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1),
                                                                          r(1, 2), r(2, 0), r(2, 1), r(2, 2)}
                                                    : [&] {
                                                        const AngleAxisd a(q);
                                                        const Vector3d rv = a.axis() * a.angle();
                                                        return std::vector<double>{rv.x(), rv.y(), rv.z()};
                                                      }();
      const double w = weighted ? u(rng) : 1.0;
      if (weighted) line.push_back(w);
      const Eigen::Vector4d v(qr.w(), qr.x(), qr.y(), qr.z());
      m += w * v * v.transpose();
      in.push_back(line);
    }
    std::vector<std::string> args = {"mean", "--from", from, "--to", "matrix"};
    if (weighted) args.push_back("--weighted");
    const auto r = clitest::run(args, join(in));
    ASSERT_EQ(r.status, 0) << r.err;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(m);
    const Eigen::Vector4d top = es.eigenvectors().col(3);
    const Matrix3d want = Quaterniond(top(0), top(1), top(2), top(3)).toRotationMatrix();
    ASSERT_LT(max_diff(reference_matrix("matrix", clitest::parse_lines(r.out).at(0), false), want), 1e-12)
        << "run " << run;
  }
}

// Noisy pairs, weighted or not, against Eigen's Kabsch (JacobiSVD with the sign correction);
// the rmsd against the residual computed from Eigen's answer.
TEST(OperationsReference, AlignAgreesWithEigen) {
  std::mt19937_64 rng(1805);
  std::uniform_real_distribution<double> u(0.1, 2);
  for (int run = 0; run < 30; ++run) {
    const bool weighted = run % 2;
    const Matrix3d truth = random_quat(rng).toRotationMatrix();
    Lines in;
    Matrix3d b = Matrix3d::Zero();
    std::vector<std::pair<Vector3d, Vector3d>> pairs;
    std::vector<double> weights;
    for (int i = 0; i < 2 + run * 10; ++i) {
      const Vector3d a = random_vec(rng);
      const Vector3d t = truth * a + random_vec(rng) * (run % 3) * 0.1;
      const double w = weighted ? u(rng) : 1.0;
      std::vector<double> line = {a.x(), a.y(), a.z(), t.x(), t.y(), t.z()};
      if (weighted) line.push_back(w);
      in.push_back(line);
      b += w * t * a.transpose();
      pairs.emplace_back(a, t);
      weights.push_back(w);
    }
    std::vector<std::string> args = {"align", "--to", "matrix", "--rmsd"};
    if (weighted) args.push_back("--weighted");
    const auto r = clitest::run(args, join(in));
    ASSERT_EQ(r.status, 0) << r.err;
    const Eigen::JacobiSVD<Matrix3d> svd(b, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Matrix3d d = Matrix3d::Identity();
    d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
    const Matrix3d want = svd.matrixU() * d * svd.matrixV().transpose();
    const Lines out = clitest::parse_lines(r.out);
    ASSERT_EQ(out.size(), 2u);
    ASSERT_LT(max_diff(reference_matrix("matrix", out[0], false), want), 1e-12) << "run " << run;
    double sum = 0, total = 0;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      sum += weights[i] * (pairs[i].second - want * pairs[i].first).squaredNorm();
      total += weights[i];
    }
    ASSERT_NEAR(out[1].at(0), std::sqrt(sum / total), 1e-12) << "run " << run;
  }
}

}  // namespace

// `orientlab integrate`: every representation with and without renormalization; first-order
// convergence in dt; the drift figures; errors.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "run_binary.hpp"

namespace {

using clitest::run;

struct Line {
  double w, x, y, z, angle_error, drift;
};

Line integrate(const std::string& rep, const std::string& dt, const std::string& steps,
               std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"integrate", "--rep", rep, "--omega", "0.2", "-0.3", "1",
                                   "--dt", dt, "--steps", steps};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = run(args);
  EXPECT_EQ(r.status, 0) << rep << ": " << r.err;
  const auto rows = clitest::parse_lines(r.out);
  EXPECT_EQ(rows.size(), 1u);
  if (rows.empty() || rows[0].size() != 6) {
    ADD_FAILURE() << "expected one line of 6 numbers: " << r.out;
    return {};
  }
  const auto& v = rows[0];
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

// exp(T ω) with T = 1 s: the rotation vector (0.2, −0.3, 1), by Eigen.
Eigen::Quaterniond exact_after_one_second() {
  const Eigen::Vector3d r(0.2, -0.3, 1);
  return Eigen::Quaterniond(Eigen::AngleAxisd(r.norm(), r.normalized()));
}

TEST(Integrate, EveryRepConvergesFirstOrderInDt) {
  const auto exact = exact_after_one_second();
  for (const std::string rep : {"quat", "matrix", "euler-ZYX", "euler-xyz"}) {
    for (const bool renormalize : {false, true}) {
      std::vector<std::string> extra;
      if (renormalize) extra.push_back("--renormalize");
      const Line coarse = integrate(rep, "0.01", "100", extra);
      const Line fine = integrate(rep, "0.001", "1000", extra);
      // Ten times smaller steps: at least five times smaller error (first order; for constant ω the
      // quaternion and matrix steps' angle is even second order, only their norm drifts at first order).
      EXPECT_GT(coarse.angle_error, 0) << rep;
      EXPECT_LT(fine.angle_error, coarse.angle_error / 5) << rep;
      EXPECT_LT(coarse.angle_error, 1e-2) << rep;
      // The printed angle error is the angle between the printed orientation and Eigen's exact one.
      const double distance = Eigen::Quaterniond(fine.w, fine.x, fine.y, fine.z).angularDistance(exact);
      EXPECT_NEAR(distance, fine.angle_error, 1e-12 + 1e-6 * fine.angle_error) << rep;
      EXPECT_GE(fine.w, 0);
      EXPECT_NEAR(fine.w * fine.w + fine.x * fine.x + fine.y * fine.y + fine.z * fine.z, 1, 1e-15);
    }
  }
}

TEST(Integrate, RenormalizationRemovesTheDrift) {
  for (const std::string rep : {"quat", "matrix"}) {
    const Line raw = integrate(rep, "0.01", "1000");
    const Line renormalized = integrate(rep, "0.01", "1000", {"--renormalize"});
    EXPECT_GT(raw.drift, 1e-3) << rep;  // the explicit step leaves the unit sphere / SO(3)
    EXPECT_LT(renormalized.drift, 1e-14) << rep;
  }
  // Euler angles are always a rotation.
  EXPECT_EQ(integrate("euler-ZYX", "0.01", "1000").drift, 0);
}

TEST(Integrate, DegreesFrameAndZeroSteps) {
  // 90°/s about z for 1 s in 1e4 steps: close to 90° about z, in either frame (constant ω).
  for (const char* frame : {"world", "body"}) {
    const auto r = run({"integrate", "--rep", "quat", "--omega", "0", "0", "90", "--degrees", "--dt", "1e-4",
                        "--steps", "10000", "--frame", frame, "--renormalize"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto v = clitest::parse_lines(r.out).at(0);
    EXPECT_NEAR(v[0], std::sqrt(0.5), 1e-6);
    EXPECT_NEAR(v[3], std::sqrt(0.5), 1e-6);
    EXPECT_LT(v[4], 1e-6);
  }
  const Line zero = integrate("matrix", "0.01", "0");
  EXPECT_EQ(zero.w, 1);
  EXPECT_EQ(zero.angle_error, 0);
  EXPECT_EQ(zero.drift, 0);
}

TEST(Integrate, BothFramesConvergeForTheMatrixStep) {
  // For a constant ω both frames describe the same exact motion from the identity.
  const Line w = integrate("matrix", "0.001", "1000", {"--frame", "world"});
  const Line b = integrate("matrix", "0.001", "1000", {"--frame", "body"});
  EXPECT_LT(w.angle_error, 1e-3);
  EXPECT_LT(b.angle_error, 1e-3);
}

TEST(Integrate, ProperEulerFromIdentityIsSingular) {
  const auto r = run({"integrate", "--rep", "euler-ZXZ", "--omega", "0.1", "0.2", "0.3", "--dt", "0.01", "--steps", "10"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("gimbal lock"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST(Integrate, UsageErrors) {
  const std::vector<std::vector<std::string>> cases = {
      {"integrate"},
      {"integrate", "--rep", "axis-angle", "--omega", "0", "0", "1", "--dt", "0.1", "--steps", "3"},
      {"integrate", "--rep", "quat", "--omega", "0", "1", "--dt", "0.1", "--steps", "3"},
      {"integrate", "--rep", "quat", "--omega", "0", "0", "1", "--dt", "nan", "--steps", "3"},
      {"integrate", "--rep", "quat", "--omega", "0", "0", "-inf", "--dt", "0.1", "--steps", "3"},
      {"integrate", "--rep", "quat", "--omega", "0", "0", "1", "--dt", "0.1", "--steps", "-3"},
      {"integrate", "--rep", "quat", "--omega", "0", "0", "1", "--dt", "0.1", "--steps", "3", "--frame", "moon"},
      {"integrate", "--rep", "quat", "--omega", "0", "0", "1", "--dt", "0.1"},
  };
  for (const auto& args : cases) {
    const auto r = run(args);
    EXPECT_EQ(r.status, 2) << args.back() << ": " << r.err;
    EXPECT_NE(r.err.find("usage: orientlab integrate"), std::string::npos) << r.err;
  }
  // Negative ω components are numbers, not options.
  EXPECT_EQ(run({"integrate", "--rep", "quat", "--omega", "-1", "-.5", "-2e-1", "--dt", "0.1", "--steps", "3"}).status, 0);
  const auto h = run({"integrate", "--help"});
  EXPECT_EQ(h.status, 0);
  EXPECT_NE(h.out.find("angle_error"), std::string::npos);
}

}  // namespace

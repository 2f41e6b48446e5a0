// `orientlab interpolate`: each method on known values, the shorter-arc rule, raw outputs, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "run_binary.hpp"

namespace {

using clitest::run;

const double kS = std::sqrt(0.5);
// Identity to 90° about z, half way: 45° about z.
const std::string kHalfZ = "1 0 0 0  0.70710678118654757 0 0 0.70710678118654757  0.5\n";
const double kC = std::cos(M_PI / 8), kSn = std::sin(M_PI / 8);

std::vector<double> one(const std::vector<std::string>& args, const std::string& in) {
  const auto r = run(args, in);
  EXPECT_EQ(r.status, 0) << r.err;
  const auto rows = clitest::parse_lines(r.out);
  EXPECT_EQ(rows.size(), 1u) << r.out;
  return rows.empty() ? std::vector<double>{} : rows[0];
}

void expect_near_all(const std::vector<double>& got, const std::vector<double>& want, double tol) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], tol) << i;
}

TEST(Interpolate, SlerpAndNlerpHalfWayAgreeOnTheBisector) {
  expect_near_all(one({"interpolate", "--method", "slerp"}, kHalfZ), {kC, 0, 0, kSn}, 2e-16);
  expect_near_all(one({"interpolate", "--method", "nlerp"}, kHalfZ), {kC, 0, 0, kSn}, 2e-16);
}

TEST(Interpolate, SlerpHasConstantSpeedNlerpDoesNot) {
  // At t = 1/4 of a 90° turn: SLERP is at exactly 22.5°, NLERP lags behind.
  const std::string quarter = "1 0 0 0  0.70710678118654757 0 0 0.70710678118654757  0.25\n";
  const auto s = one({"interpolate", "--method", "slerp", "--to", "axis-angle", "--degrees"}, quarter);
  expect_near_all(s, {0, 0, 1, 22.5}, 1e-12);
  const auto n = one({"interpolate", "--method", "nlerp", "--to", "axis-angle", "--degrees"}, quarter);
  EXPECT_LT(n.at(3), 22.0);  // 2·atan2(0.25 sin 45°, 0.75 + 0.25 cos 45°) ≈ 21.6°: slower near the ends
  EXPECT_NEAR(n.at(3), 2 * std::atan2(0.25 * kS, 0.75 + 0.25 * kS) * 180 / M_PI, 1e-12);
}

TEST(Interpolate, LerpIsRawAndMatrixLerpIsNotARotation) {
  const auto l = one({"interpolate", "--method", "lerp"}, kHalfZ);
  expect_near_all(l, {(1 + kS) / 2, 0, 0, kS / 2}, 2e-16);
  EXPECT_LT(std::hypot(l[0], l[3]), 0.93);  // not unit
  const auto m = one({"interpolate", "--method", "matrix-lerp"}, kHalfZ);  // raw: no --to (operations_test)
  expect_near_all(m, {0.5, -0.5, 0, 0.5, 0.5, 0, 0, 0, 1}, 2e-16);  // det 0.5: the slide's "NO!"
}

TEST(Interpolate, EulerLerpOfCanonicalAngles) {
  // ZYX yaw 0 → yaw 90°: half way yaw 45°, printed as Euler in degrees.
  const auto e = one({"interpolate", "--method", "euler-lerp", "--to", "euler-ZYX", "--degrees"}, kHalfZ);
  expect_near_all(e, {45, 0, 0}, 1e-12);
  // --seq XYZ: the same path about z (a3), and the default --to quat.
  const auto q = one({"interpolate", "--method", "euler-lerp", "--seq", "XYZ"}, kHalfZ);
  expect_near_all(q, {kC, 0, 0, kSn}, 1e-15);
  // The long way round: yaw 170° → yaw −170° lerps through 0, not through 180°.
  const std::string in = clitest::format17(std::cos(85 * M_PI / 180)) + " 0 0 " + clitest::format17(std::sin(85 * M_PI / 180)) +
                         "  " + clitest::format17(std::cos(85 * M_PI / 180)) + " 0 0 " +
                         clitest::format17(-std::sin(85 * M_PI / 180)) + "  0.5\n";
  const auto w = one({"interpolate", "--method", "euler-lerp", "--to", "euler-ZYX", "--degrees"}, in);
  expect_near_all(w, {0, 0, 0}, 1e-12);
  const auto sl = one({"interpolate", "--method", "slerp", "--to", "euler-ZYX", "--degrees"}, in);
  EXPECT_NEAR(std::abs(sl.at(0)), 180, 1e-9);  // slerp takes the 20° arc through 180°
}

TEST(Interpolate, ShortestArcUnlessNoShortest) {
  // B = −(90° about z) is the same rotation: shortest → 45°; --no-shortest → the long way, 135° about −z.
  const std::string in = "1 0 0 0  -0.70710678118654757 0 0 -0.70710678118654757  0.5\n";
  for (const char* m : {"slerp", "nlerp"}) {
    expect_near_all(one({"interpolate", "--method", m}, in), {kC, 0, 0, kSn}, 2e-16);
    const auto lng = one({"interpolate", "--method", m, "--no-shortest", "--to", "axis-angle", "--degrees"}, in);
    expect_near_all(lng, {0, 0, -1, 135}, 1e-12);
  }
}

TEST(Interpolate, NonUnitInputsAndEndpoints) {
  const std::string in = "2 0 0 0  0 0 0 5  0\n2 0 0 0  0 0 0 5  1\n";
  const auto r = run({"interpolate", "--method", "slerp"}, in);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = clitest::parse_lines(r.out);
  ASSERT_EQ(rows.size(), 2u);
  expect_near_all(rows[0], {1, 0, 0, 0}, 0);
  expect_near_all(rows[1], {0, 0, 0, 1}, 1e-15);
}

TEST(Interpolate, BadLinesAndUsage) {
  const std::string good = "1 0 0 0 0 0 0 1 0.5\n";
  struct Case {
    std::string line, reason;
  };
  for (const Case& c : {Case{"1 0 0 0 0 0 0 1", "expected 9 numbers"}, Case{"1 0 0 0 0 0 0 1 1.5", "outside [0, 1]"},
                        Case{"1 0 0 0 0 0 0 1 -0.1", "outside [0, 1]"}, Case{"0 0 0 0 0 0 0 1 0.5", "zero"},
                        Case{"1 0 0 0 0 0 0 x 0.5", "field 8 'x' is not a number"}}) {
    const auto r = run({"interpolate", "--method", "nlerp"}, good + "# c\n" + c.line + "\n" + good);
    EXPECT_EQ(r.status, 2) << c.line;
    EXPECT_NE(r.err.find("orientlab interpolate: line 3: " ), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.reason), std::string::npos) << r.err;
    EXPECT_EQ(clitest::split_lines(r.out).size(), 1u);
  }
  for (const auto& args : std::vector<std::vector<std::string>>{{"interpolate"},
                                                               {"interpolate", "--method", "squad"},
                                                               {"interpolate", "--method", "slerp", "--to", "euler"},
                                                               {"interpolate", "--method", "euler-lerp", "--seq", "XXY"},
                                                               {"interpolate", "--method", "slerp", "1", "0"}}) {
    const auto r = run(args, good);
    EXPECT_EQ(r.status, 2) << args.back();
    EXPECT_NE(r.err.find("usage: orientlab interpolate"), std::string::npos) << r.err;
  }
  // An unknown method is named, with the ones there are (not the parser's internals); case does not matter.
  const auto squad = run({"interpolate", "--method", "squad"}, good);
  EXPECT_NE(squad.err.find("orientlab interpolate: unknown method 'squad' for --method (slerp, nlerp, lerp, "
                           "matrix-lerp or euler-lerp)"),
            std::string::npos)
      << squad.err;
  EXPECT_EQ(squad.err.find("FAILED"), std::string::npos) << squad.err;
  const auto upper = run({"interpolate", "--method", "SLERP"}, good);
  EXPECT_EQ(upper.status, 0) << upper.err;
  EXPECT_EQ(upper.out, run({"interpolate", "--method", "slerp"}, good).out);
  const auto h = run({"interpolate", "--help"});
  EXPECT_EQ(h.status, 0);
  EXPECT_NE(h.out.find("matrix-lerp"), std::string::npos);
}

TEST(Interpolate, GimbalLockedOutputWarns) {
  // Half way from identity to 180° about y is 90° about y: pitch 90° in ZYX.
  const auto r = run({"interpolate", "--method", "slerp", "--to", "euler-ZYX"}, "1 0 0 0 0 0 1 0 0.5\n");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.err.find("line 1: warning: gimbal lock in euler-ZYX"), std::string::npos) << r.err;
}

}  // namespace

// `orientlab convert` driven as a user would: known values for every REP pair, stdin mode,
// canonical forms, gimbal-lock warnings, --degrees, and every bad input the calculator rejects.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "run_binary.hpp"

namespace {

using clitest::run;

std::vector<std::string> convert_args(const std::string& from, const std::string& to, std::vector<std::string> extra = {}) {
  std::vector<std::string> a = {"convert", "--from", from, "--to", to};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

void expect_near_all(const std::vector<double>& got, const std::vector<double>& want, double tol,
                     const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], tol) << what << " [" << i << "]";
}

TEST(Convert, LectureExampleZBy90Degrees) {
  const auto r = run({"convert", "--from", "axis-angle", "--to", "quat", "0", "0", "1", "90", "--degrees"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "0.70710678118654757 0 0 0.70710678118654757\n");
  EXPECT_EQ(r.err, "");
}

TEST(Convert, NegativeNumbersArePositionals) {
  // x by -90°: the quaternion need not be unit (0.7, -0.7 → 1/√2, -1/√2).
  auto r = run(convert_args("quat", "matrix", {"0.7", "-0.7", "0", "0"}));
  ASSERT_EQ(r.status, 0) << r.err;
  expect_near_all(clitest::parse_lines(r.out).at(0), {1, 0, 0, 0, 0, 1, 0, -1, 0}, 1e-15, "x by -90");
  // Leading-dot and exponent forms too, before and after the options.
  r = run({"convert", "-.5", "--from", "quat", "-0.5", "--to", "quat", "-5e-1", "-.5"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "0.5 0.5 0.5 0.5\n");
  // Commas inside one argument, as on a line.
  r = run(convert_args("quat", "quat", {"1,0,0,0"}));
  EXPECT_EQ(r.out, "1 0 0 0\n");
}

// Known rotations in every REP, worked out by hand (degrees): 120° about (1,1,1)/√3, which maps
// x→y, y→z, z→x, and the lecture's 90° about z. No Euler entry is at gimbal lock.
const double kS = std::sqrt(0.5), kT = 1 / std::sqrt(3.0);
const std::map<std::string, std::vector<std::vector<double>>> kKnownDegrees = {
    {"quat", {{0.5, 0.5, 0.5, 0.5}, {kS, 0, 0, kS}}},
    {"quat-xyzw", {{0.5, 0.5, 0.5, 0.5}, {0, 0, kS, kS}}},
    {"matrix", {{0, 0, 1, 1, 0, 0, 0, 1, 0}, {0, -1, 0, 1, 0, 0, 0, 0, 1}}},
    {"axis-angle", {{kT, kT, kT, 120}, {0, 0, 1, 90}}},
    {"rotvec", {{120 * kT, 120 * kT, 120 * kT}, {0, 0, 90}}},
    {"euler-ZYX", {{90, 0, 90}, {90, 0, 0}}},
    {"euler-xyz", {{90, 0, 90}, {0, 0, 90}}},
    {"euler-yxy", {{90, 90, 0}, {90, 90, -90}}},
    {"euler-XZX", {{0, 90, 90}, {0, 90, 0}}},
};

std::string known_lines(const std::vector<std::vector<double>>& rows) {
  std::string text;
  for (const auto& row : rows) {
    for (double x : row) text += clitest::format17(x) + " ";
    text += "\n";
  }
  return text;
}

TEST(Convert, EveryPairOnKnownRotations) {
  for (const auto& [from, in] : kKnownDegrees) {
    for (const auto& [to, want] : kKnownDegrees) {
      const auto r = run(convert_args(from, to, {"--degrees"}), known_lines(in));
      ASSERT_EQ(r.status, 0) << from << " -> " << to << ": " << r.err;
      EXPECT_EQ(r.err, "") << from << " -> " << to;
      const auto rows = clitest::parse_lines(r.out);
      ASSERT_EQ(rows.size(), want.size()) << from << " -> " << to;
      for (std::size_t i = 0; i < rows.size(); ++i)
        expect_near_all(rows[i], want[i], 1e-12, from + " -> " + to + " row " + std::to_string(i));
    }
  }
}

TEST(Convert, EveryRepInRadiansOnZBy90) {
  // The same 90° about z with angles in radians, through the matrix and back to the quaternion.
  for (const auto& [from, in] : kKnownDegrees) {
    std::vector<double> row = in[1];
    if (from == "axis-angle") row[3] = M_PI / 2;
    if (from == "rotvec") row[2] = M_PI / 2;
    if (from.rfind("euler-", 0) == 0)
      for (double& a : row) a = a * M_PI / 180;
    std::vector<std::string> args;
    for (double x : row) args.push_back(clitest::format17(x));
    auto r = run(convert_args(from, "matrix", args));
    ASSERT_EQ(r.status, 0) << from << ": " << r.err;
    expect_near_all(clitest::parse_lines(r.out).at(0), {0, -1, 0, 1, 0, 0, 0, 0, 1}, 1e-15, from + " -> matrix");
    r = run(convert_args(from, "quat", args));
    expect_near_all(clitest::parse_lines(r.out).at(0), {kS, 0, 0, kS}, 1e-15, from + " -> quat");
  }
}

TEST(Convert, StdinModeSkipsCommentsAndBlanksAndKeepsOrder) {
  const std::string input =
      "# identity first\n"
      "1 0 0 0\n"
      "\n"
      "   \t\n"
      "0,0,1,0   # 180 about y\n"
      "0.5\t0.5\t0.5\t0.5\r\n"
      "  # indented comment\n"
      "0 , 2 , 0 , 0";  // no final newline
  const auto r = run(convert_args("quat", "axis-angle", {"--degrees"}), input);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = clitest::parse_lines(r.out);
  ASSERT_EQ(rows.size(), 4u);
  expect_near_all(rows[0], {1, 0, 0, 0}, 0, "identity is 1 0 0 0");
  expect_near_all(rows[1], {0, 1, 0, 180}, 1e-13, "y 180");
  expect_near_all(rows[2], {1 / std::sqrt(3.0), 1 / std::sqrt(3.0), 1 / std::sqrt(3.0), 120}, 1e-13, "cyclic");
  expect_near_all(rows[3], {1, 0, 0, 180}, 1e-13, "x 180 from a non-unit quaternion");
}

// quat → Euler normalizes the input once (when it is read): any non-zero norm, tiny or huge, gives
// the unit quaternion's angles, in both component orders.
TEST(Convert, QuatOfAnyNormToEuler) {
  const auto unit = run(convert_args("quat", "euler-ZYX"), "0.5 0.5 0.5 0.5\n");
  ASSERT_EQ(unit.status, 0) << unit.err;
  const std::vector<double> want = clitest::parse_lines(unit.out).at(0);
  expect_near_all(want, {M_PI / 2, 0, M_PI / 2}, 1e-15, "120 degrees about (1, 1, 1)");
  const auto r = run(convert_args("quat", "euler-ZYX"), "2 2 2 2\n1e-300 1e-300 1e-300 1e-300\n3e200,3e200,3e200,3e200\n");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = clitest::parse_lines(r.out);
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& row : rows) expect_near_all(row, want, 4e-16, "scaled quaternion");
  const auto xyzw = run(convert_args("quat-xyzw", "euler-ZYX", {"0.5", "0.5", "0.5", "0.5"}));
  ASSERT_EQ(xyzw.status, 0) << xyzw.err;
  expect_near_all(clitest::parse_lines(xyzw.out).at(0), want, 4e-16, "quat-xyzw");
}

TEST(Convert, CanonicalForms) {
  // w ≥ 0; w = 0: first non-zero of x, y, z positive.
  EXPECT_EQ(run(convert_args("quat", "quat", {"-1", "-1", "-1", "-1"})).out, "0.5 0.5 0.5 0.5\n");
  expect_near_all(clitest::parse_lines(run(convert_args("quat", "quat", {"0", "0", "-3", "4"})).out).at(0),
                  {0, 0, 0.6, -0.8}, 2e-16, "w = 0: first non-zero positive");
  EXPECT_EQ(run(convert_args("quat", "quat-xyzw", {"0", "-1", "0", "0"})).out, "1 0 0 0\n");
  // Identity axis-angle is 1 0 0 0, also from a zero axis with angle 0.
  EXPECT_EQ(run(convert_args("quat", "axis-angle", {"1", "0", "0", "0"})).out, "1 0 0 0\n");
  EXPECT_EQ(run(convert_args("axis-angle", "axis-angle", {"0", "0", "0", "0"})).out, "1 0 0 0\n");
  EXPECT_EQ(run(convert_args("rotvec", "axis-angle", {"0", "0", "0"})).out, "1 0 0 0\n");
  // Angle in [0, π]: 270° about z is 90° about -z; rotvec length in [0, π] too.
  auto rows = clitest::parse_lines(run(convert_args("axis-angle", "axis-angle", {"0", "0", "1", "270", "--degrees"})).out);
  expect_near_all(rows.at(0), {0, 0, -1, 90}, 1e-13, "270 about z");
  rows = clitest::parse_lines(run(convert_args("axis-angle", "rotvec", {"0", "0", "2", "270", "--degrees"})).out);
  expect_near_all(rows.at(0), {0, 0, -90}, 1e-13, "rotvec of 270 about z");
  // Euler ranges: a2 in [-90°, 90°] for Tait–Bryan, a1, a3 in [-180°, 180°].
  rows = clitest::parse_lines(run(convert_args("euler-ZYX", "euler-ZYX", {"200", "100", "-190", "--degrees"})).out);
  ASSERT_EQ(rows.at(0).size(), 3u);
  EXPECT_LE(std::abs(rows[0][1]), 90);
  EXPECT_LE(std::abs(rows[0][0]), 180);
  EXPECT_LE(std::abs(rows[0][2]), 180);
  // ... and the same rotation: compare as matrices.
  const auto m1 = clitest::parse_lines(run(convert_args("euler-ZYX", "matrix", {"200", "100", "-190", "--degrees"})).out);
  std::vector<std::string> back;
  for (double x : rows[0]) back.push_back(clitest::format17(x));
  auto a = convert_args("euler-ZYX", "matrix", back);
  a.push_back("--degrees");
  const auto m2 = clitest::parse_lines(run(a).out);
  expect_near_all(m2.at(0), m1.at(0), 1e-13, "canonical Euler angles are the same rotation");
  // Proper Euler: a2 in [0, 180°].
  rows = clitest::parse_lines(run(convert_args("euler-ZXZ", "euler-ZXZ", {"10", "-40", "20", "--degrees"})).out);
  EXPECT_GE(rows.at(0).at(1), 0);
}

TEST(Convert, GimbalLockWarnsNamingTheLineAndSetsA3ToZero) {
  // Line 3 (after a comment): pitch exactly 90° in ZYX.
  const auto r = run(convert_args("euler-ZYX", "euler-ZYX", {"--degrees"}), "10 20 30\n# locked next\n30 90 20\n");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("line 3: warning: gimbal lock in euler-ZYX"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("line 1"), std::string::npos) << r.err;
  const auto rows = clitest::parse_lines(r.out);
  ASSERT_EQ(rows.size(), 2u);
  expect_near_all(rows[0], {10, 20, 30}, 1e-12, "line 1 unchanged");
  EXPECT_EQ(rows[1][2], 0);
  EXPECT_NEAR(rows[1][1], 90, 1e-12);
  EXPECT_NEAR(rows[1][0], 10, 1e-9);  // only a1 - a3 is defined at +90° pitch: 30 - 20
  // The one-shot form names the command line; a proper Euler sequence locks at a2 = 0.
  const auto z = run(convert_args("quat", "euler-ZXZ", {"1", "0", "0", "1"}));
  EXPECT_EQ(z.status, 0);
  EXPECT_NE(z.err.find("command line: warning: gimbal lock in euler-ZXZ"), std::string::npos) << z.err;
  expect_near_all(clitest::parse_lines(z.out).at(0), {M_PI / 2, 0, 0}, 1e-15, "z 90 in ZXZ");
}

TEST(Convert, OrthonormalizeTakesThePolarFactor) {
  // A slightly sheared z-90 matrix: rejected as is, fixed by --orthonormalize.
  const std::vector<std::string> off = {"0.001", "-1", "0", "1", "0.002", "0", "0", "0", "1"};
  auto r = run(convert_args("matrix", "quat", off));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("command line"), std::string::npos) << r.err;
  auto a = convert_args("matrix", "matrix", off);
  a.push_back("--orthonormalize");
  r = run(a);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto m = clitest::parse_lines(r.out).at(0);
  // Polar factor of [[e1,-1],[1,e2]] (2×2 block): symmetric shear removed, rotation angle atan2(1 + ...)
  // Check orthonormality and closeness.
  double rtr[3][3] = {};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) rtr[i][j] += m[3 * k + i] * m[3 * k + j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(rtr[i][j], i == j ? 1 : 0, 1e-15);
  EXPECT_NEAR(m[1], -1, 1e-5);
  EXPECT_NEAR(m[3], 1, 1e-5);
}

struct BadCase {
  std::string from, to;
  std::vector<std::string> extra;
  std::string bad_line;   // the line after one good line
  std::string reason;     // expected in the message
};

TEST(Convert, BadLinesStopWithTheLineAndReasonAfterEarlierOutput) {
  const std::vector<BadCase> cases = {
      {"quat", "quat", {}, "1 0 0", "expected 4 numbers (w x y z), got 3"},
      {"quat", "quat", {}, "1 0 0 0 0", "expected 4 numbers (w x y z), got 5"},
      {"quat", "quat", {}, "1 0 zero 0", "field 3 'zero' is not a number"},
      {"quat", "quat", {}, "1 nan 0 0", "field 2 'nan' is not finite"},
      {"quat", "quat", {}, "inf 0 0 0", "field 1 'inf' is not finite"},
      {"quat", "quat", {}, "1 -inf 0 0", "field 2 '-inf' is not finite"},
      {"quat", "quat", {}, "1 -nan 0 0", "field 2 '-nan' is not finite"},
      {"quat", "quat", {}, "1e999 0 0 0", "out of the range"},
      {"quat", "quat", {}, "0 0 0 0", "the quaternion is zero"},
      {"quat-xyzw", "quat", {}, "0,0,0,0", "the quaternion is zero"},
      {"quat", "euler-ZYX", {}, "0 0 0 0", "the quaternion is zero"},
      {"quat-xyzw", "euler-zxz", {}, "0 0 0 0", "the quaternion is zero"},
      {"quat", "euler-ZYX", {}, "1 nan 0 0", "field 2 'nan' is not finite"},
      {"quat", "euler-xyz", {}, "1e999 0 0 0", "out of the range"},
      {"quat", "quat", {}, "1,,0,0", "empty field"},
      {"matrix", "quat", {}, "1 0 0 0 1 0 0 0 1.1", "matrix is not a rotation"},
      {"matrix", "quat", {}, "1 0 0 0 1 0 0 0 -1", "reflection"},
      {"matrix", "quat", {"--orthonormalize"}, "1 0 0 0 1 0 0 0 -1", "det"},
      {"matrix", "quat", {"--orthonormalize"}, "0 0 0 0 0 0 0 0 0", "det"},
      {"matrix", "quat", {}, "1 0 0 0 1 0 0 0", "expected 9 numbers"},
      {"axis-angle", "quat", {}, "0 0 0 1", "the axis is zero but the angle is not"},
      {"euler-ZYX", "quat", {}, "1 2", "expected 3 numbers (a1 a2 a3 of ZYX), got 2"},
      {"rotvec", "quat", {}, "1 2 3 4", "expected 3 numbers"},
  };
  for (std::size_t index = 0; index < cases.size(); ++index) {
    const BadCase& c = cases[index];
    std::string good;
    if (c.from == "matrix") good = "1 0 0 0 1 0 0 0 1";
    else if (c.from == "euler-ZYX" || c.from == "rotvec") good = "0 0 0";
    else if (c.from == "axis-angle") good = "0 0 1 0";
    else good = "1 0 0 0";
    const std::string input = "# header\n" + good + "\n\n" + c.bad_line + "\n" + good + "\n";
    auto args = convert_args(c.from, c.to, c.extra);
    const auto r = run(args, input);
    EXPECT_EQ(r.status, 2) << c.bad_line;
    EXPECT_NE(r.err.find("orientlab convert: line 4: "), std::string::npos) << c.bad_line << ": " << r.err;
    EXPECT_NE(r.err.find(c.reason), std::string::npos) << c.bad_line << ": " << r.err;
    EXPECT_EQ(clitest::split_lines(r.out).size(), 1u) << c.bad_line << ": the good line before is written";
    // The same as arguments names the command line (a few cases: each run is a process start).
    if (index % 4 != 0) continue;
    std::vector<std::string> one = args;
    for (const std::string& tok : clitest::split_words(c.bad_line)) one.push_back(tok);
    const auto r1 = run(one);
    EXPECT_EQ(r1.status, 2) << c.bad_line;
    EXPECT_EQ(r1.out, "");
    EXPECT_NE(r1.err.find("orientlab convert: "), std::string::npos) << r1.err;
  }
}

TEST(Convert, UsageErrorsExitTwoWithUsage) {
  const std::vector<std::vector<std::string>> cases = {
      {"convert"},
      {"convert", "--from", "quat"},
      {"convert", "--from", "quat", "--to"},
      {"convert", "--from", "quaternion", "--to", "quat", "1", "0", "0", "0"},
      {"convert", "--from", "quat", "--to", "euler-Zyx", "1", "0", "0", "0"},
      {"convert", "--from", "quat", "--to", "euler-xxy", "1", "0", "0", "0"},
      {"convert", "--from", "quat", "--to", "euler-", "1", "0", "0", "0"},
      {"convert", "--from", "quat", "--to", "quat", "--bogus", "1", "0", "0", "0"},
  };
  for (const auto& args : cases) {
    const auto r = run(args);
    EXPECT_EQ(r.status, 2) << args.back();
    EXPECT_NE(r.err.find("usage: orientlab convert"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
  }
}

TEST(Convert, HelpOnStdoutExitZero) {
  const auto r = run({"convert", "--help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--orthonormalize"), std::string::npos);
  EXPECT_NE(r.out.find("euler-SEQ"), std::string::npos);
  EXPECT_EQ(r.err, "");
}

TEST(Convert, DegreesForEveryAngleRep) {
  // Euler in, axis-angle and rotvec out, all in degrees: 30° about x.
  auto rows = clitest::parse_lines(run(convert_args("euler-xyz", "axis-angle", {"30", "0", "0", "--degrees"})).out);
  expect_near_all(rows.at(0), {1, 0, 0, 30}, 1e-13, "axis-angle degrees");
  rows = clitest::parse_lines(run(convert_args("rotvec", "euler-XYZ", {"30", "0", "0", "--degrees"})).out);
  expect_near_all(rows.at(0), {30, 0, 0}, 1e-13, "rotvec degrees in, euler degrees out");
  rows = clitest::parse_lines(run(convert_args("rotvec", "rotvec", {"0", "-45", "0", "--degrees"})).out);
  expect_near_all(rows.at(0), {0, -45, 0}, 1e-13, "rotvec degrees");
  // The rotvec length in degrees is the axis-angle angle, digit for digit (the unit axis times it):
  // 90° about z is exactly 0 0 90.
  for (const auto& [in, out] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"0", "0", "1", "90"}, "0 0 90\n"}, {{"1", "0", "0", "180"}, "180 0 0\n"},
           {{"0", "0", "1", "0"}, "0 0 0\n"}}) {
    std::vector<std::string> numbers = in;
    numbers.push_back("--degrees");
    EXPECT_EQ(run(convert_args("axis-angle", "rotvec", numbers)).out, out) << in.back();
  }
  const std::string aa = run(convert_args("axis-angle", "axis-angle", {"0", "-2", "0", "45", "--degrees"})).out;
  ASSERT_EQ(aa.substr(0, 7), "0 -1 0 ") << aa;
  EXPECT_EQ(run(convert_args("axis-angle", "rotvec", {"0", "-2", "0", "45", "--degrees"})).out,
            "0 -" + aa.substr(7, aa.size() - 8) + " 0\n");
  // Quaternions and matrices have no angles: --degrees leaves them alone.
  EXPECT_EQ(run(convert_args("quat", "quat", {"1", "0", "0", "0", "--degrees"})).out, "1 0 0 0\n");
}

}  // namespace

// The lecture's operations (compose, rotate, inverse, between, mean, align) and the output options
// (--precision, --decimals, convert --to all, integrate --header, interpolate --to), driven through
// the binary as a user would: the slides' examples, stdin conventions, and every bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "run_binary.hpp"

namespace {

using clitest::run;

void expect_near_all(const std::vector<double>& got, const std::vector<double>& want, double tol,
                     const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], tol) << what << " [" << i << "]";
}

// A bad input: exit 2, nothing more on stdout than `out_before`, a message naming `where` and `what`.
void expect_bad(const std::vector<std::string>& args, const std::string& input, const std::string& where,
                const std::string& what, const std::string& out_before = "") {
  const auto r = run(args, input);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out, out_before);
  EXPECT_NE(r.err.find(where), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
}

TEST(Compose, SlideExampleFirstXThenY) {
  const auto r = run({"compose", "--from", "axis-angle", "--degrees", "1", "0", "0", "90", "0", "1", "0", "90"});
  ASSERT_EQ(r.status, 0) << r.err;
  const double k = 1 / std::sqrt(3.0);
  expect_near_all(clitest::parse_lines(r.out).at(0), {k, k, -k, 120}, 1e-13, "q_y q_x");
}

TEST(Compose, OrderIsFirstThenSecondAndKRotations) {
  // Stdin, three quaternions: 90° about z three times = 270° about z = 90° about −z.
  const std::string z90 = "0.70710678118654757 0 0 0.70710678118654757";
  auto r = run({"compose", "--from", "quat", "--to", "axis-angle", "--degrees"},
               z90 + " " + z90 + " " + z90 + "\n# comment\n\n1 0 0 0, 1 0 0 0\n");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = clitest::parse_lines(r.out);
  ASSERT_EQ(lines.size(), 2u);
  expect_near_all(lines[0], {0, 0, -1, 90}, 1e-13, "z90^3");
  EXPECT_EQ(r.out.substr(r.out.find('\n') + 1), "1 0 0 0\n");
  // Matrices stay exact: x by 90° then z by 90° takes x to y... as the matrix product R_z R_x.
  r = run({"compose", "--from", "euler-ZYX", "--to", "matrix", "--degrees", "0", "0", "90", "90", "0", "0"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "0 0 1 1 0 0 0 1 0\n");
}

TEST(Compose, BadInputs) {
  const std::vector<std::string> args = {"compose", "--from", "quat"};
  expect_bad(args, "1 0 0 0\n", "line 1", "expected 8, 12, 16, ... numbers");
  expect_bad(args, "1 0 0 0 1 0 0 0\n1 0 0 0 1 0 0\n", "line 2", "got 7", "1 0 0 0\n");
  expect_bad(args, "1 0 0 0 0 0 0 0\n", "line 1", "zero");
  expect_bad(args, "1 0 0 0 1 0 0 x\n", "line 1", "'x' is not a number");
  std::string seventeen;
  for (int i = 0; i < 17; ++i) seventeen += "1 0 0 0 ";
  expect_bad(args, seventeen + "\n", "line 1", "too many numbers on one line (at most 64), got 68");
  expect_bad({"compose", "--from", "quaternion"}, "", "compose", "unknown REP 'quaternion'");
  expect_bad({"compose", "--from", "quat", "--to", "eul"}, "", "compose", "unknown REP 'eul'");
  expect_bad({"compose"}, "", "compose", "--from is required");
  expect_bad({"compose", "--from", "matrix"}, "1 0 0 0 1 0 0 0 2 1 0 0 0 1 0 0 0 1\n", "line 1", "matrix");
}

TEST(Rotate, SlideExampleAndSeveralVectors) {
  auto r = run({"rotate", "--from", "axis-angle", "--degrees", "0", "0", "1", "90", "1", "0", "0", "0", "1", "0"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "0 1 0 -1 0 0\n");  // exact: the degree path gives cos 90° = 0
  // Stdin, a quaternion and vectors of any length.
  r = run({"rotate", "--from", "quat"}, "0 1 0 0  1 2 3\n1 0 0 0 4 5 6 7 8 9\n");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "1 -2 -3\n4 5 6 7 8 9\n");
}

TEST(Rotate, BadInputs) {
  const std::vector<std::string> args = {"rotate", "--from", "quat"};
  expect_bad(args, "1 0 0 0\n", "line 1", "then x y z per vector");
  expect_bad(args, "1 0 0 0 1 2 3\n1 0 0 0 1 2\n", "line 2", "got 6", "1 2 3\n");
  expect_bad(args, "0 0 0 0 1 2 3\n", "line 1", "zero");
  expect_bad(args, "1 0 0 0 1 2 nan\n", "line 1", "not finite");
}

TEST(Inverse, EveryRepAndComposeBackToIdentity) {
  auto r = run({"inverse", "--from", "euler-ZYX", "--degrees", "90", "0", "0"});
  ASSERT_EQ(r.status, 0) << r.err;
  expect_near_all(clitest::parse_lines(r.out).at(0), {-90, 0, 0}, 1e-12, "ZYX");
  r = run({"inverse", "--from", "matrix"}, "0 -1 0 1 0 0 0 0 1\n");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "0 1 0 -1 0 0 0 0 1\n");  // the transpose, exactly
  r = run({"inverse", "--from", "quat", "--to", "axis-angle"}, "0.5 0.5 0.5 0.5\n");
  ASSERT_EQ(r.status, 0) << r.err;
  const double k = 1 / std::sqrt(3.0);
  expect_near_all(clitest::parse_lines(r.out).at(0), {-k, -k, -k, 2 * M_PI / 3}, 1e-15, "120 about -(1,1,1)");
  expect_bad({"inverse", "--from", "quat"}, "1 0 0 0\n1 0 0\n", "line 2", "expected 4 numbers", "1 0 0 0\n");
  expect_bad({"inverse", "--from", "axis-angle"}, "0 0 0 1\n", "line 1", "axis is zero");
}

TEST(Between, SlideExampleParallelAndAntiparallel) {
  auto r = run({"between", "--degrees", "1", "0", "0", "0", "1", "0"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "0 0 1 90\n");
  EXPECT_EQ(r.err, "");
  r = run({"between"}, "1 2 3 2 4 6\n0 0 1 0 0 -3\n");
  ASSERT_EQ(r.status, 0) << r.err;
  // Parallel: the identity; antiparallel: π about z × x = y, with a warning naming line 2.
  EXPECT_EQ(r.out, "1 0 0 0\n0 1 0 3.1415926535897931\n");
  EXPECT_NE(r.err.find("orientlab between: line 2: warning: v and w are antiparallel"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("line 1"), std::string::npos) << r.err;
  r = run({"between", "--to", "quat"}, "1 0 0 0 1 0\n");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "0.70710678118654757 0 0 0.70710678118654757\n");
}

TEST(Between, BadInputs) {
  expect_bad({"between"}, "1 0 0 0 1 0\n0 0 0 1 0 0\n", "line 2", "v is the zero vector",
             "0 0 1 1.5707963267948966\n");
  expect_bad({"between"}, "1 0 0 0 0 0\n", "line 1", "w is the zero vector");
  expect_bad({"between"}, "1 0 0 0 1\n", "line 1", "expected 6 numbers (vx vy vz wx wy wz)");
  expect_bad({"between"}, "1 0 0 0 1 1e999\n", "line 1", "out of the range");
  expect_bad({"between", "--to", "nope"}, "", "between", "unknown REP 'nope'");
}

TEST(Mean, SlideExampleWeightsAndSigns) {
  auto r = run({"mean", "--from", "axis-angle", "--degrees"}, "0 0 1 0\n# two rotations\n0 0 1 90\n");
  ASSERT_EQ(r.status, 0) << r.err;
  expect_near_all(clitest::parse_lines(r.out).at(0), {0, 0, 1, 45}, 1e-12, "mean of 0 and 90");
  // q and −q are the same rotation; weight 3 : 1 pulls the mean towards the first.
  r = run({"mean", "--from", "quat", "--weighted", "--to", "axis-angle", "--degrees"},
          "1 0 0 0 3\n-0.70710678118654757 0 0 -0.70710678118654757 1\n");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto v = clitest::parse_lines(r.out).at(0);
  EXPECT_GT(v.at(3), 0);
  EXPECT_LT(v.at(3), 45);
  // 180° apart: not unique, a warning.
  r = run({"mean", "--from", "quat"}, "1 0 0 0\n0 1 0 0\n");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.err.find("warning: the mean is not unique"), std::string::npos) << r.err;
}

TEST(Mean, BadInputs) {
  expect_bad({"mean", "--from", "quat"}, "1 0 0 0\n1 0 0\n", "line 2", "expected 4 numbers");
  expect_bad({"mean", "--from", "quat", "--weighted"}, "1 0 0 0 1\n1 0 0 0 -1\n", "line 2", "weight -1 is < 0");
  expect_bad({"mean", "--from", "quat", "--weighted"}, "1 0 0 0 0\n", "mean", "every weight is 0");
  expect_bad({"mean", "--from", "quat"}, "# nothing\n\n", "mean", "no rotations");
  expect_bad({"mean", "--from", "matrix"}, "1 0 0 0 1 0 0 0 -1\n", "line 1", "det");
}

TEST(Align, SlideExampleRmsdAndWeights) {
  auto r = run({"align", "--to", "axis-angle", "--degrees", "--rmsd"}, "1 0 0 0 1 0\n0 1 0 -1 0 0\n");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = clitest::parse_lines(r.out);
  ASSERT_EQ(lines.size(), 2u);
  expect_near_all(lines[0], {0, 0, 1, 90}, 1e-12, "x->y, y->-x");
  EXPECT_LT(lines[1].at(0), 1e-15);
  // Inconsistent pairs: the rmsd is sqrt(sum w |b - R a|^2 / sum w), here with R = identity.
  r = run({"align", "--weighted", "--rmsd"}, "1 0 0 1 0 0 1\n0 1 0 0 1 0 1\n0 0 1 0 0 1 1\n0 0 0 0 0 2 2\n");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "1 0 0 0\n" + clitest::format17(std::sqrt(8.0 / 5.0)) + "\n");
  // One pair: not unique, a warning, and a rotation that fits.
  r = run({"align", "--to", "matrix"}, "1 0 0 0 0 1\n");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.err.find("warning: fewer than two non-parallel pairs"), std::string::npos) << r.err;
  const auto m = clitest::parse_lines(r.out).at(0);
  expect_near_all({m.at(0), m.at(3), m.at(6)}, {0, 0, 1}, 1e-15, "R x = z");
}

TEST(Align, BadInputs) {
  expect_bad({"align"}, "1 0 0 0 1 0\n1 0 0 0 1\n", "line 2", "expected 6 numbers (ax ay az bx by bz)");
  expect_bad({"align", "--weighted"}, "1 0 0 0 1 0 -2\n", "line 1", "weight -2 is < 0");
  expect_bad({"align", "--weighted"}, "1 0 0 0 1 0 0\n", "align", "no pairs with a positive weight");
  expect_bad({"align"}, "", "align", "no pairs");
}

TEST(OutputOptions, PrecisionAndDecimals) {
  const std::vector<std::string> slide = {"convert", "--from", "quat", "--to", "matrix",
                                          "0.70710678118654757", "0", "0", "0.70710678118654757"};
  auto r = run(slide);
  EXPECT_EQ(r.out, "-2.2204460492503131e-16 -1.0000000000000002 0 1.0000000000000002 -2.2204460492503131e-16 0 0 0 1\n");
  auto args = slide;
  args.insert(args.end(), {"--decimals", "12"});
  r = run(args);
  EXPECT_EQ(r.out, "0 -1 0 1 0 0 0 0 1\n");  // rounded, trailing zeros dropped, no -0
  args = slide;
  args.insert(args.end(), {"--precision", "3"});
  r = run(args);
  EXPECT_EQ(r.out, "-2.22e-16 -1 0 1 -2.22e-16 0 0 0 1\n");
  r = run({"rotate", "--from", "quat", "--decimals", "2", "1", "0", "0", "0", "-0.001", "1.255", "2"});
  EXPECT_EQ(r.out, "0 1.25 2\n");  // 1.255 is 1.25499… as a double
  r = run({"between", "--precision", "5", "1", "0", "0", "0", "1", "0"});
  EXPECT_EQ(r.out, "0 0 1 1.5708\n");
  for (const std::string bad : {"0", "18", "x"}) {
    r = run({"convert", "--from", "quat", "--to", "quat", "--precision", bad, "1", "0", "0", "0"});
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_EQ(r.out, "");
  }
  r = run({"convert", "--from", "quat", "--to", "quat", "--precision", "3", "--decimals", "3", "1", "0", "0", "0"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("excludes"), std::string::npos) << r.err;
  r = run({"compose", "--from", "quat", "--decimals", "-1", "1", "0", "0", "0", "1", "0", "0", "0"});
  EXPECT_EQ(r.status, 2);
}

TEST(ConvertAll, LabelledBlocksPerInput) {
  auto r = run({"convert", "--from", "axis-angle", "--to", "all", "--degrees", "--seq", "zxz"},
               "0 0 1 90\n1 0 0 0\n");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string block1 =
      "quat        0.70710678118654757 0 0 0.70710678118654757\n"
      "matrix      0 -1 0\n"
      "            1 0 0\n"
      "            0 0 1\n"
      "axis-angle  0 0 1 90\n"
      "rotvec      0 0 90\n"
      "euler-ZYX   90 0 0\n"
      "euler-XYZ   0 0 90\n"
      "euler-zxz   90 0 0\n";
  EXPECT_EQ(r.out.substr(0, block1.size()), block1);
  EXPECT_EQ(r.out.substr(block1.size(), 1), "\n");  // a blank line between blocks
  EXPECT_NE(r.out.find("quat        1 0 0 0\n", block1.size()), std::string::npos) << r.out;
  // The proper Euler identity is at gimbal lock: warned for line 2.
  EXPECT_NE(r.err.find("line 2: warning: gimbal lock in euler-zxz"), std::string::npos) << r.err;
  r = run({"convert", "--from", "quat", "--to", "quat", "--seq", "zxz", "1", "0", "0", "0"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--seq is only for --to all"), std::string::npos) << r.err;
  r = run({"convert", "--from", "quat", "--to", "all", "--seq", "abc", "1", "0", "0", "0"});
  EXPECT_EQ(r.status, 2);
}

TEST(IntegrateHeader, NamesTheColumns) {
  const std::vector<std::string> args = {"integrate", "--rep", "quat", "--omega", "0", "0", "1", "--dt", "0.01",
                                         "--steps", "10"};
  auto with = args;
  with.push_back("--header");
  const auto plain = run(args), headed = run(with);
  ASSERT_EQ(headed.status, 0) << headed.err;
  EXPECT_EQ(headed.out, "# w x y z angle_error drift\n" + plain.out);
  with.insert(with.end(), {"--precision", "4"});
  const auto short_numbers = run(with);
  const std::string w = clitest::split_words(clitest::split_lines(short_numbers.out).at(1)).at(0);
  EXPECT_EQ(w.substr(0, 5), "0.998");
  EXPECT_LE(w.size(), 6u) << w;
}

TEST(InterpolateTo, IsAnErrorForRawMethods) {
  const std::string line = "1 0 0 0 0 1 0 0 0.5\n";
  for (const std::string method : {"lerp", "matrix-lerp"}) {
    const auto r = run({"interpolate", "--method", method, "--to", "quat"}, line);
    EXPECT_EQ(r.status, 2) << method;
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("--to cannot be used with --method " + method), std::string::npos) << r.err;
  }
  const auto r = run({"interpolate", "--method", "slerp", "--to", "axis-angle", "--decimals", "6"}, line);
  EXPECT_EQ(r.out, "1 0 0 1.570796\n");
}

TEST(Help, EveryNewSubCommandHasHelp) {
  for (const std::string cmd : {"compose", "rotate", "inverse", "between", "mean", "align"}) {
    const auto r = run({cmd, "--help"});
    EXPECT_EQ(r.status, 0) << cmd;
    EXPECT_NE(r.out.find("orientlab " + cmd), std::string::npos) << cmd;
    EXPECT_NE(r.out.find("Example"), std::string::npos) << cmd;
    EXPECT_NE(r.out.find("--decimals"), std::string::npos) << cmd;
  }
  const auto r = run({"--help"});
  for (const std::string cmd : {"compose", "rotate", "inverse", "between", "mean", "align"})
    EXPECT_NE(r.out.find("  " + cmd), std::string::npos) << cmd;
}

}  // namespace

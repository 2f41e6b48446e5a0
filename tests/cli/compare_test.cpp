// `orientlab compare`: the table is there and readable, the JSON is valid and carries the counted
// figures the lecture states (16 mul + 12 add to compose quaternions).
#include <cmath>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_binary.hpp"

namespace {

using clitest::run;

TEST(Compare, JsonHasTheCountedLectureFigures) {
  const auto r = run({"compare", "--json", "--time", "0.02"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);  // throws (fails the test) if not valid JSON
  const auto& reps = j.at("representations");
  EXPECT_EQ(reps.at("quat").at("compose").at("mul"), 16);
  EXPECT_EQ(reps.at("quat").at("compose").at("add"), 12);
  EXPECT_EQ(reps.at("matrix").at("compose").at("mul"), 27);
  EXPECT_EQ(reps.at("matrix").at("compose").at("add"), 18);
  EXPECT_EQ(reps.at("matrix").at("rotate").at("mul"), 9);
  EXPECT_EQ(reps.at("matrix").at("rotate").at("add"), 6);
  EXPECT_EQ(reps.at("matrix").at("numbers"), 9);
  EXPECT_EQ(reps.at("euler-ZYX").at("numbers"), 3);
  EXPECT_EQ(reps.at("quat").at("numbers"), 4);
  // Euler angles compose through conversions: trigonometry, far more work than a quaternion.
  EXPECT_GT(reps.at("euler-ZYX").at("compose").at("func"), 0);
  EXPECT_GT(reps.at("euler-ZYX").at("compose").at("mul"), 16);
  for (const char* k : {"matrix", "euler-ZYX", "axis-angle", "quat"}) {
    EXPECT_GT(reps.at(k).at("compose").at("ns").get<double>(), 0) << k;
    EXPECT_GT(reps.at(k).at("rotate").at("ns").get<double>(), 0) << k;
  }
  // Interpolation: SLERP constant speed, NLERP not; matrix lerp not a rotation half way.
  const auto& qi = reps.at("quat").at("interpolation");
  EXPECT_LT(qi.at("speed_deviation").get<double>(), 1e-6);
  EXPECT_GT(qi.at("nlerp_speed_deviation").get<double>(), 0.05);
  EXPECT_LT(qi.at("lerp_norm_at_half").get<double>(), 0.99);
  const auto& mi = reps.at("matrix").at("interpolation");
  EXPECT_LT(mi.at("det_at_half").get<double>(), 0.9);
  EXPECT_GT(mi.at("orthonormality_error_at_half").get<double>(), 0.1);
  EXPECT_TRUE(mi.at("speed_deviation").is_null());
  // Integration: the raw explicit steps drift, renormalized ones do not gain accuracy from it.
  EXPECT_GT(reps.at("quat").at("integration").at("drift").get<double>(), 1e-4);
  EXPECT_GT(reps.at("matrix").at("integration").at("drift").get<double>(), 1e-4);
  EXPECT_EQ(reps.at("euler-ZYX").at("integration").at("drift").get<double>(), 0);
  EXPECT_TRUE(reps.at("axis-angle").at("integration").at("angle_error").is_null());
}

TEST(Compare, TextTableHasEveryRowAndColumn) {
  const auto r = run({"compare", "--time", "0.02"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* s : {"Matrix", "Euler ZYX", "Axis-angle", "Quaternion", "Numbers stored", "Compose: mul, add",
                        "16 mul 12 add", "27 mul 18 add", "Rotate vector: time", "Angular speed deviation",
                        "Integration: drift", "renormalized"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  // Aligned: every row line starts its Matrix cell in the same column as the header's "Matrix".
  const auto lines = clitest::split_lines(r.out);
  std::size_t header = std::string::npos;
  for (const auto& l : lines)
    if (l.rfind("Criterion", 0) == 0) header = l.find("Matrix");
  ASSERT_NE(header, std::string::npos);
  for (const auto& l : lines) {
    if (l.rfind("Numbers stored", 0) == 0) {
      EXPECT_EQ(l.find("9"), header) << l;
    }
  }
}

// --decimals N / --precision N as on every sub-command: the measured figures (a time, the drift)
// printed with those digits, in the table and in the JSON; the counts stay exact; both at once is a
// usage error.
TEST(Compare, PrecisionAndDecimalsApplyToTheMeasuredFigures) {
  const auto j = nlohmann::json::parse(run({"compare", "--json", "--time", "0.02", "--decimals", "1"}).out);
  const auto& quat = j.at("representations").at("quat");
  EXPECT_EQ(quat.at("compose").at("mul"), 16);
  const double drift = quat.at("integration").at("drift").get<double>();
  EXPECT_EQ(drift, 0.0) << "a drift of ~1e-3 rounds to 0 at one decimal";
  const double ns = quat.at("compose").at("ns").get<double>();
  EXPECT_EQ(ns * 10, std::round(ns * 10)) << ns;
  const auto p = nlohmann::json::parse(run({"compare", "--json", "--time", "0.02", "--precision", "2"}).out);
  const double drift2 = p.at("representations").at("quat").at("integration").at("drift").get<double>();
  EXPECT_GT(drift2, 0);
  const std::string digits = nlohmann::json(drift2).dump();
  EXPECT_LE(digits.size(), std::string("1.2e-03").size()) << digits;
  const auto t = run({"compare", "--time", "0.02", "--decimals", "3"});
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_NE(t.out.find("16 mul 12 add"), std::string::npos);
  EXPECT_EQ(run({"compare", "--precision", "3", "--decimals", "2"}).status, 2);
  EXPECT_EQ(run({"compare", "--precision", "0"}).status, 2);
}

TEST(Compare, UsageAndHelp) {
  EXPECT_EQ(run({"compare", "--bogus"}).status, 2);
  const auto h = run({"compare", "--help"});
  EXPECT_EQ(h.status, 0);
  EXPECT_NE(h.out.find("--json"), std::string::npos);
}

TEST(Orientlab, VersionAndTheListOfSubCommands) {
  const auto v = run({"--version"});
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out.rfind("orientlab ", 0), 0u) << v.out;
  EXPECT_EQ(v.out.back(), '\n');
  const auto h = run({"--help"});
  EXPECT_EQ(h.status, 0);
  for (const char* sub : {"convert", "interpolate", "integrate", "compare", "render", "golden", "window"})
    EXPECT_NE(h.out.find(std::string("  ") + sub + " "), std::string::npos) << sub;
  const auto bad = run({"frobnicate"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("unknown sub-command 'frobnicate'"), std::string::npos) << bad.err;
}

}  // namespace

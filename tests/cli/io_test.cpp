// Unit tests of the calculator's I/O helpers: number parsing and formatting, fields of a line,
// the block line reader and the output buffer.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <random>
#include <cstdio>
#include <string>
#include <unistd.h>

#include "cli/line_input.hpp"
#include "cli/number_io.hpp"

namespace {

TEST(ParseNumber, AcceptsTheUsualSpellings) {
  double x = 0;
  EXPECT_EQ(cli::parse_number("1", x), nullptr);
  EXPECT_EQ(x, 1.0);
  EXPECT_EQ(cli::parse_number("-0.5", x), nullptr);
  EXPECT_EQ(x, -0.5);
  EXPECT_EQ(cli::parse_number("+2e-3", x), nullptr);
  EXPECT_EQ(x, 2e-3);
  EXPECT_EQ(cli::parse_number(".5", x), nullptr);
  EXPECT_EQ(x, 0.5);
  EXPECT_EQ(cli::parse_number("-.25", x), nullptr);
  EXPECT_EQ(x, -0.25);
  EXPECT_EQ(cli::parse_number("0.70710678118654757", x), nullptr);
  EXPECT_EQ(x, std::sqrt(0.5));
}

TEST(ParseNumber, RejectsNonNumbersAndNonFinite) {
  double x = 0;
  for (const char* bad : {"", "abc", "1x", "1.0.0", "--1", "+-1", "++1", "+", "-", "0x10", "1,5"})
    EXPECT_NE(cli::parse_number(bad, x), nullptr) << bad;
  for (const char* bad : {"nan", "NaN", "inf", "-inf", "infinity", "+inf"})
    EXPECT_STREQ(cli::parse_number(bad, x), "is not finite (NaN or infinity)") << bad;
  EXPECT_STREQ(cli::parse_number("1e400", x), "is out of the range of a double");
}

TEST(ParseFields, SpacesTabsCommasAndComments) {
  cli::Fields f;
  cli::parse_fields("1 2\t3,4 , 5\r", f);
  ASSERT_EQ(f.error, "");
  ASSERT_EQ(f.count, 5u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(f.values[i], i + 1);
  cli::parse_fields("  -1, -2 # a comment, 3", f);
  ASSERT_EQ(f.error, "");
  EXPECT_EQ(f.count, 2u);
  cli::parse_fields("", f);
  EXPECT_EQ(f.count, 0u);
  EXPECT_EQ(f.error, "");
}

// A '#' ends the line wherever it stands: right after a number, after a comma, inside a bad token.
TEST(ParseFields, CommentRightAfterANumberOrAComma) {
  const struct {
    const char* line;
    const char* error;
    std::size_t count;  // when there is no error
  } cases[] = {{"1 2.5e-3#3 4", "", 2},
               {"#1 2", "", 0},
               {"1,#2", "empty field after the last comma", 0},
               {"1 2x#3", "field 2 '2x' is not a number", 0},
               {"1 1e#3", "field 2 '1e' is not a number", 0}};
  cli::Fields f;
  for (const auto& c : cases) {
    cli::parse_fields(c.line, f);
    EXPECT_EQ(f.error, c.error) << c.line;
    if (f.error.empty()) {
      EXPECT_EQ(f.count, c.count) << c.line;
    }
  }
  cli::parse_fields("1 2.5e-3#3", f);
  EXPECT_EQ(f.values[1], 2.5e-3);
}

TEST(ParseFields, SaysWhichFieldIsWrong) {
  cli::Fields f;
  cli::parse_fields("1 2 abc 4", f);
  EXPECT_EQ(f.error, "field 3 'abc' is not a number");
  cli::parse_fields("1 nan", f);
  EXPECT_EQ(f.error, "field 2 'nan' is not finite (NaN or infinity)");
  cli::parse_fields("1,,2", f);
  EXPECT_EQ(f.error, "empty field before comma (field 2)");
  cli::parse_fields(",1", f);
  EXPECT_EQ(f.error, "empty field before comma (field 1)");
  cli::parse_fields("1,2,", f);
  EXPECT_EQ(f.error, "empty field after the last comma");
}

TEST(ParseFields, CountsBeyondTheStoredMaximum) {
  cli::Fields f;
  std::string line;
  for (int i = 0; i < 40; ++i) line += "1 ";
  cli::parse_fields(line, f);
  EXPECT_EQ(f.error, "");
  EXPECT_EQ(f.count, 40u);
}

TEST(BlankOrComment, Recognizes) {
  EXPECT_TRUE(cli::is_blank_or_comment(""));
  EXPECT_TRUE(cli::is_blank_or_comment(" \t\r"));
  EXPECT_TRUE(cli::is_blank_or_comment("# x"));
  EXPECT_TRUE(cli::is_blank_or_comment("   # x"));
  EXPECT_FALSE(cli::is_blank_or_comment(" 1 # x"));
}

TEST(FormatNumber, SeventeenSignificantDigitsAndNoNegativeZero) {
  EXPECT_EQ(cli::format_number(std::sqrt(0.5)), "0.70710678118654757");
  EXPECT_EQ(cli::format_number(1.0), "1");
  EXPECT_EQ(cli::format_number(0.1), "0.10000000000000001");
  EXPECT_EQ(cli::format_number(-0.0), "0");
  EXPECT_EQ(cli::format_number(-2.5), "-2.5");
  EXPECT_EQ(cli::format_number(1e-9), "1.0000000000000001e-09");
  EXPECT_EQ(cli::format_number(90.0), "90");
  for (double x : {M_PI, -1.0 / 3.0, 6.02214076e23, 4.9e-324, 1.7976931348623157e308}) {
    double back = 0;
    ASSERT_EQ(cli::parse_number(cli::format_number(x), back), nullptr);
    EXPECT_EQ(back, x);  // exact round trip
  }
}

// Feeds `text` through a pipe to a LineReader with a tiny block, so lines straddle blocks.
std::vector<std::string> read_all(const std::string& text, std::size_t block) {
  int fds[2];
  EXPECT_EQ(pipe(fds), 0);
  EXPECT_EQ(write(fds[1], text.data(), text.size()), static_cast<ssize_t>(text.size()));
  close(fds[1]);
  cli::LineReader reader(fds[0], block);
  std::vector<std::string> lines;
  std::string_view line;
  while (reader.next(line)) {
    lines.emplace_back(line);
    EXPECT_EQ(reader.line_number(), lines.size());
  }
  close(fds[0]);
  return lines;
}

TEST(LineReader, LinesAcrossBlocksCrLfAndNoFinalNewline) {
  const std::vector<std::string> expected = {"first line", "", "a much longer third line than the block", "crlf",
                                             "last"};
  for (std::size_t block : {1, 3, 7, 64, 4096}) {
    EXPECT_EQ(read_all("first line\n\na much longer third line than the block\ncrlf\r\nlast", block), expected)
        << "block " << block;
  }
  EXPECT_TRUE(read_all("", 16).empty());
  EXPECT_EQ(read_all("\n", 16), std::vector<std::string>{""});
}

TEST(OutBuffer, WritesLinesInOrderThroughManyFlushes) {
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  std::string expected;
  {
    cli::OutBuffer out(fds[1]);
    const double v[3] = {1.5, -0.0, 0.25};
    for (int i = 0; i < 1000; ++i) {  // ~ 12 kB: fits the pipe
      out.line(v, 3);
      expected += "1.5 0 0.25\n";
    }
  }
  close(fds[1]);
  std::string got(expected.size() + 1, '\0');
  std::size_t n = 0;
  for (ssize_t r; (r = read(fds[0], got.data() + n, got.size() - n)) > 0;) n += static_cast<std::size_t>(r);
  close(fds[0]);
  got.resize(n);
  EXPECT_EQ(got, expected);
}

}  // namespace

namespace {

// The fast 17-digit path must print exactly what std::to_chars(general, 17) prints.
void expect_same_as_to_chars(double x) {
  char want[64];
  const auto r = std::to_chars(want, want + sizeof want, x, std::chars_format::general, 17);
  const std::string expected = x == 0 ? "0" : std::string(want, r.ptr);
  ASSERT_EQ(cli::format_number(x), expected) << "bits of " << expected;
}

TEST(FormatNumber, FastPathIsExactlyToChars) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_real_distribution<double> exponent(-6, 17);
  for (int i = 0; i < 300000; ++i) {
    const double x = unit(rng);
    expect_same_as_to_chars(x);
    expect_same_as_to_chars(x * std::pow(10.0, exponent(rng)));
    std::uint64_t bits = rng();  // arbitrary bit patterns, finite ones
    double y;
    std::memcpy(&y, &bits, sizeof y);
    if (std::isfinite(y)) expect_same_as_to_chars(y);
  }
  // Boundaries of the fast path, powers of ten and of two, values that round up to a new decade.
  for (double x : {1e-4, 0.99999999999999999e-4, 1.0000000000000002e-4, 1e15, 999999999999999.88, 1.0, 0.1, 0.5,
                   10.0, 100.0, 0.99999999999999989, 9.9999999999999982, 99.999999999999986, 0.70710678118654757,
                   3.1415926535897931, 1.5707963267948966, 2.2204460492503131e-16, 123456789012345.67,
                   0.00012345678901234567, 4503599627370496.0, 5e-324})
    for (double s : {1.0, -1.0}) {
      expect_same_as_to_chars(s * x);
      expect_same_as_to_chars(std::nextafter(s * x, 0.0));
      expect_same_as_to_chars(std::nextafter(s * x, s * 1e300));
    }
  for (int p = -320; p <= 308; ++p) expect_same_as_to_chars(std::pow(10.0, p));
  for (int p = -1074; p <= 1023; ++p) expect_same_as_to_chars(std::ldexp(1.0, p));
}

}  // namespace

#pragma once
// Numbers in and out of the calculator: exact, locale-free and fast.
// std::from_chars / std::to_chars round-trip doubles exactly and cost ~10x less than iostreams,
// which is what lets `convert` turn 10^6 stdin lines around in well under half a second.
#include <cstddef>
#include <string>
#include <string_view>
#include <unistd.h>

namespace cli {

// Parses one whole token as a finite double ("1", "-0.5", "+2e-3", ".5").
// Returns nullptr on success, else the reason, e.g. "is not a number" or "is not finite".
const char* parse_number(std::string_view token, double& out);

// The fields of one input line: numbers separated by spaces, tabs or single commas.
// Everything from '#' to the end of the line is a comment.
struct Fields {
  static constexpr std::size_t kMax = 64;  // the longest record (compose, rotate); the rest only counted
  double values[kMax];
  std::size_t count = 0;       // how many fields the line had (may exceed kMax)
  std::string error;           // non-empty: why the line is not a list of numbers
};
void parse_fields(std::string_view line, Fields& fields);

// A line that holds nothing but blanks and/or a comment.
bool is_blank_or_comment(std::string_view line);

// Writes x with 17 significant digits (exact round trip), -0 printed as 0. Returns the end.
// Needs at most kMaxNumberChars bytes.
inline constexpr std::size_t kMaxNumberChars = 32;
char* format_number(char* first, char* last, double x);
std::string format_number(double x);

// How the calculator prints its answers (--precision N / --decimals N): `precision` significant
// digits (1…17; 17 is the exact round trip), or, when decimals ≥ 0, fixed point rounded to that
// many digits after the point with trailing zeros dropped. Either way a number that prints as
// zero prints as "0", never "-0".
struct NumberFormat {
  int precision = 17;
  int decimals = -1;
  bool is_default() const { return precision == 17 && decimals < 0; }
};
// Needs at most kMaxFormattedChars bytes (fixed point of 1e308 has 309 digits).
inline constexpr std::size_t kMaxFormattedChars = 360;
char* format_number(char* first, char* last, double x, const NumberFormat& format);
std::string format_number(double x, const NumberFormat& format);

// All standard output goes through one big buffer and raw write(2): one system call per
// ~64 KiB instead of one per number. flush() before anything goes to stderr, so that the
// order on a terminal is the order of the input lines.
class OutBuffer {
 public:
  explicit OutBuffer(int fd = STDOUT_FILENO) : fd_(fd) {}
  void set_format(const NumberFormat& format) { format_ = format; }
  const NumberFormat& format() const { return format_; }
  OutBuffer(const OutBuffer&) = delete;
  OutBuffer& operator=(const OutBuffer&) = delete;
  ~OutBuffer() { flush(); }

  // Numbers separated by one space, then a newline.
  void line(const double* values, std::size_t n);
  void text(std::string_view s);
  void flush();
  // A failed write is reported once on stderr with the OS's reason ("No space left on device", a closed
  // stdout's "Bad file descriptor"); the command then exits 1.
  bool failed() const { return failed_; }

 private:
  void fail(int error);
  void reserve(std::size_t n) {
    if (size_ + n > kSize) flush();
  }
  static constexpr std::size_t kSize = 1 << 16;
  int fd_;
  NumberFormat format_;
  std::size_t size_ = 0;
  bool failed_ = false;
  char buf_[kSize];
};

}  // namespace cli

#include "cli/number_io.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <system_error>

namespace cli {

namespace {

bool is_separator(char c) { return c == ' ' || c == '\t' || c == '\r' || c == ','; }
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string quoted(std::string_view token) {
  constexpr std::size_t kShown = 24;
  std::string s = "'";
  s.append(token.substr(0, kShown));
  if (token.size() > kShown) s += "...";
  return s + "'";
}

}  // namespace

const char* parse_number(std::string_view token, double& out) {
  const char* first = token.data();
  const char* last = first + token.size();
  // from_chars takes no leading '+'; accept it, but not "+-1" or "++1".
  if (first != last && *first == '+' && last - first > 1 && first[1] != '-' && first[1] != '+') ++first;
  if (first == last) return "is not a number";
  const auto [ptr, ec] = std::from_chars(first, last, out, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) return "is out of the range of a double";
  if (ec != std::errc() || ptr != last) return "is not a number";
  if (!std::isfinite(out)) return "is not finite (NaN or infinity)";
  return nullptr;
}

void parse_fields(std::string_view line, Fields& fields) {
  fields.count = 0;
  fields.error.clear();
  // A '#' ends the line (a comment); it is met while scanning, the line is not searched for it first.
  std::size_t i = 0;
  const std::size_t n = line.size();
  bool comma_pending = true;  // a field is expected: at the start, or after a comma
  bool at_start = true;
  while (true) {
    while (i < n && is_blank(line[i])) ++i;
    if (i == n || line[i] == '#') {
      if (comma_pending && !at_start) fields.error = "empty field after the last comma";
      return;
    }
    if (line[i] == ',') {
      if (comma_pending) {
        fields.error = "empty field before comma (field " + std::to_string(fields.count + 1) + ")";
        return;
      }
      comma_pending = true;
      ++i;
      continue;
    }
    const std::size_t start = i;
    double value = 0;
    // The common case in one pass: from_chars stops right at the separator.
    const char* const begin = line.data() + i;
    const char* const end = line.data() + n;
    const bool plus = *begin == '+' && end - begin > 1 && begin[1] != '-' && begin[1] != '+';  // as parse_number
    const auto [ptr, ec] = std::from_chars(begin + plus, end, value, std::chars_format::general);
    if (ec == std::errc() && (ptr == end || is_separator(*ptr) || *ptr == '#') && std::isfinite(value)) {
      i = static_cast<std::size_t>(ptr - line.data());
    } else {
      while (i < n && !is_separator(line[i]) && line[i] != '#') ++i;
      const std::string_view token = line.substr(start, i - start);
      const char* why = parse_number(token, value);
      fields.error = "field " + std::to_string(fields.count + 1) + " " + quoted(token) + " " +
                     (why ? why : "is not a number");
      return;
    }
    if (fields.count < Fields::kMax) fields.values[fields.count] = value;
    ++fields.count;
    comma_pending = false;
    at_start = false;
  }
}

bool is_blank_or_comment(std::string_view line) {
  for (char c : line) {
    if (c == '#') return true;
    if (!is_blank(c)) return false;
  }
  return true;
}

namespace {

constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// %.17g of a double in [1e-4, 1e15), exactly as std::to_chars(general, 17) prints it, ~5x faster
// (libstdc++'s precision path goes through generic Ryu-printf tables). Exact integer arithmetic:
// |x| = m·2^e with e < 0, so the 17 significant digits are D = round(m·10^k / 2^-e), computed in
// 128 bits (m < 2^53, 10^k ≤ 10^21 < 2^70) and rounded half to even on the exact remainder.
char* format_fixed17(char* p, double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  if (bits >> 63) *p++ = '-';
  const int e = static_cast<int>((bits >> 52) & 0x7FF) - 1075;  // x = m · 2^e
  const std::uint64_t m = (bits & ((std::uint64_t{1} << 52) - 1)) | (std::uint64_t{1} << 52);
  static constexpr std::uint64_t kPow10[] = {1,
                                             10,
                                             100,
                                             1000,
                                             10000,
                                             100000,
                                             1000000,
                                             10000000,
                                             100000000,
                                             1000000000,
                                             10000000000,
                                             100000000000,
                                             1000000000000,
                                             10000000000000,
                                             100000000000000,
                                             1000000000000000,
                                             10000000000000000,
                                             100000000000000000,
                                             1000000000000000000,
                                             10000000000000000000u};
  const auto digits_at = [&](int k) {  // round(|x| · 10^k), k in [1, 21]: m · 10^k < 2^123
    __extension__ typedef unsigned __int128 u128;  // GCC/Clang; __extension__: no -Wpedantic noise
    const u128 n = k <= 19 ? u128{m} * kPow10[k] : u128{m} * kPow10[19] * kPow10[k - 19];
    const int shift = -e;
    const u128 q = n >> shift, rem = n & ((u128{1} << shift) - 1), half = u128{1} << (shift - 1);
    return static_cast<std::uint64_t>(q + (rem > half || (rem == half && (q & 1))));
  };
  // Decimal exponent X of |x|: floor(log10 2^(e+52)) or one more. (78913 / 2^18 ≈ log10 2, exact
  // floor for these small exponents; >> of a negative int is floor in C++20.)
  int exp10 = ((e + 52) * 78913) >> 18;
  std::uint64_t d = digits_at(16 - exp10);
  if (d >= kPow10[17]) d = digits_at(16 - ++exp10);
  if (d >= kPow10[17]) d /= 10, ++exp10;  // rounded up to 10^17: exact, 1 followed by zeros
  char digits[17];
  // Two independent 32-bit chains, two digits per step: 9 high digits and 8 low ones.
  std::uint32_t hi = static_cast<std::uint32_t>(d / 100000000), lo = static_cast<std::uint32_t>(d % 100000000);
  for (int i = 15; i >= 9; i -= 2) {
    std::memcpy(digits + i, kDigitPairs + 2 * (lo % 100), 2), lo /= 100;
    std::memcpy(digits + i - 8, kDigitPairs + 2 * (hi % 100), 2), hi /= 100;
  }
  digits[0] = static_cast<char>('0' + hi);
  int n = 17;
  while (n > 1 && digits[n - 1] == '0') --n;  // %g drops trailing zeros
  // The digits in blocks (memcpy/memset), not one character at a time: this runs for every number printed.
  const auto copy = [&p](const char* from, int count) {
    std::memcpy(p, from, static_cast<std::size_t>(count));
    p += count;
  };
  const auto zeros = [&p](int count) {
    std::memset(p, '0', static_cast<std::size_t>(count));
    p += count;
  };
  if (exp10 >= 0) {
    const int int_digits = exp10 + 1;
    if (n <= int_digits) {
      copy(digits, n);
      zeros(int_digits - n);
    } else {
      copy(digits, int_digits);
      *p++ = '.';
      copy(digits + int_digits, n - int_digits);
    }
  } else {
    *p++ = '0';
    *p++ = '.';
    zeros(-1 - exp10);
    copy(digits, n);
  }
  return p;
}

}  // namespace

char* format_number(char* first, char* last, double x) {
  // -0 carries no information about a rotation and reads like a mistake on a projector.
  if (x == 0) {
    *first = '0';
    return first + 1;
  }
  const double a = std::abs(x);
  if (a >= 1e-4 && a < 1e15) return format_fixed17(first, x);
  return std::to_chars(first, last, x, std::chars_format::general, 17).ptr;
}

std::string format_number(double x) {
  char buf[kMaxNumberChars];
  return std::string(buf, format_number(buf, buf + sizeof buf, x));
}

namespace {

// "-0", "-0.000" (a negative number rounded to zero) → "0"; "1.500" → "1.5", "2.000" → "2".
char* tidy_fixed(char* first, char* p) {
  if (std::memchr(first, '.', static_cast<std::size_t>(p - first))) {
    while (p[-1] == '0') --p;
    if (p[-1] == '.') --p;
  }
  if (p - first == 2 && first[0] == '-' && first[1] == '0') {
    first[0] = '0';
    return first + 1;
  }
  return p;
}
}  // namespace

char* format_number(char* first, char* last, double x, const NumberFormat& format) {
  if (format.is_default()) return format_number(first, last, x);
  if (x == 0) {
    *first = '0';
    return first + 1;
  }
  if (format.decimals >= 0)
    return tidy_fixed(first, std::to_chars(first, last, x, std::chars_format::fixed, format.decimals).ptr);
  return std::to_chars(first, last, x, std::chars_format::general, format.precision).ptr;
}

std::string format_number(double x, const NumberFormat& format) {
  char buf[kMaxFormattedChars];
  return std::string(buf, format_number(buf, buf + sizeof buf, x, format));
}

void OutBuffer::line(const double* values, std::size_t n) {
  const bool fast = format_.is_default();
  const std::size_t per_number = fast ? kMaxNumberChars : kMaxFormattedChars;
  reserve(n * (per_number + 1) + 1);
  char* p = buf_ + size_;
  char* const end = buf_ + kSize;
  for (std::size_t i = 0; i < n; ++i) {
    if (i) *p++ = ' ';
    p = fast ? format_number(p, end, values[i]) : format_number(p, end, values[i], format_);
  }
  *p++ = '\n';
  size_ = static_cast<std::size_t>(p - buf_);
}

void OutBuffer::text(std::string_view s) {
  if (s.size() > kSize) {
    flush();
    // Rare (long help texts): write through, same error handling.
    std::size_t done = 0;
    while (done < s.size() && !failed_) {
      const ssize_t w = ::write(fd_, s.data() + done, s.size() - done);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) fail(w < 0 ? errno : ENOSPC); else done += static_cast<std::size_t>(w);
    }
    return;
  }
  reserve(s.size());
  std::memcpy(buf_ + size_, s.data(), s.size());
  size_ += s.size();
}

void OutBuffer::flush() {
  std::size_t done = 0;
  while (done < size_ && !failed_) {
    const ssize_t w = ::write(fd_, buf_ + done, size_ - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) fail(w < 0 ? errno : ENOSPC); else done += static_cast<std::size_t>(w);
  }
  size_ = 0;
}

void OutBuffer::fail(int error) {
  if (!failed_)
    std::fprintf(stderr, "orientlab: cannot write the output to %s: %s\n",
                 fd_ == STDOUT_FILENO ? "standard output" : "its file", std::strerror(error));
  failed_ = true;
}

}  // namespace cli

// The calculator's number formatter (cli/number_io.hpp): its fast fixed-point path must print the
// same 17 significant digits as std::to_chars, every finite double must read back bit for bit
// (−0 is printed as 0 on purpose), and parse_number must accept what format_number writes.
// Input: 8 bytes are a double's bits; anything else is a token for parse_number.
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "cli/number_io.hpp"
#include "fuzz_check.hpp"

namespace {

// A decimal number as (sign, significant digits, exponent): value = ±0.DIGITS × 10^exponent.
// Two spellings of the same decimal ("1.5e3", "1500") give the same triple.
struct Decimal {
  bool negative = false;
  std::string digits;
  long exponent = 0;
  bool operator==(const Decimal&) const = default;
};

Decimal decimal(std::string_view s) {
  Decimal d;
  std::size_t i = 0;
  if (i < s.size() && s[i] == '-') d.negative = true, ++i;
  long int_digits = 0;
  bool point = false;
  for (; i < s.size() && s[i] != 'e'; ++i) {
    if (s[i] == '.') point = true;
    else {
      d.digits += s[i];
      if (!point) ++int_digits;
    }
  }
  long e = 0;
  if (i < s.size()) std::from_chars(s.data() + i + 1 + (s[i + 1] == '+'), s.data() + s.size(), e);
  d.exponent = int_digits + e;
  std::size_t lead = d.digits.find_first_not_of('0');
  if (lead == std::string::npos) return Decimal{};
  d.exponent -= static_cast<long>(lead);
  d.digits.erase(0, lead);
  d.digits.erase(d.digits.find_last_not_of('0') + 1);
  return d;
}

void check_double(double x) {
  if (!std::isfinite(x)) return;  // parse_number refuses them; the calculator never prints one
  char buf[cli::kMaxNumberChars];
  char* end = cli::format_number(buf, buf + sizeof buf, x);
  fuzz::check(end > buf && end <= buf + sizeof buf, "format_number wrote outside its buffer");
  const std::string ours(buf, end);
  char ref[64];
  const std::string theirs(ref, std::to_chars(ref, ref + sizeof ref, x, std::chars_format::general, 17).ptr);
  if (x != 0) fuzz::check(decimal(ours) == decimal(theirs), "format_number " + ours + " != to_chars " + theirs);
  else fuzz::check(ours == "0", "zero printed as " + ours);
  double back = 0;
  const char* why = cli::parse_number(ours, back);
  fuzz::check(why == nullptr, "parse_number refuses format_number's " + ours);
  const double expect = x == 0 ? 0.0 : x;
  fuzz::check(std::memcmp(&back, &expect, sizeof back) == 0, "round trip of " + theirs + " gave " + ours);
  fuzz::check(cli::format_number(x) == ours, "the two format_number overloads differ for " + ours);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == sizeof(double)) {
    double x;
    std::memcpy(&x, data, sizeof x);
    check_double(x);
    return 0;
  }
  double x = 0;
  if (cli::parse_number(std::string_view(reinterpret_cast<const char*>(data), size), x) == nullptr) {
    fuzz::check(std::isfinite(x), "parse_number accepted a non-finite number");
    check_double(x);
  }
  return 0;
}

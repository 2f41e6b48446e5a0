#pragma once
// Range checks for numeric command-line options (every sub-command's and the window's). CLI11's own
// CLI::Range lets NaN through (NaN < lo and NaN > hi are both false) and, for an integer that does not fit,
// reports what the failed conversion left ("got -1"): these check the text as given, so the message names
// the option and quotes what was typed ("--ui-scale: expected a number in [0.5, 4], got nan").
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <CLI/CLI.hpp>

#include "sys/text.hpp"

namespace sys {

inline std::string range_text(long double lo, long double hi) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%.10Lg, %.10Lg]", lo, hi);
  return buf;
}

// A finite number (an integer if `integer`) in [lo, hi], checked on the option's text before CLI11 converts it.
inline CLI::Validator checked_range(long double lo, long double hi, bool integer) {
  const std::string kind = integer ? "an integer" : "a number";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const std::string got = "got '" + sys::short_token(text) + "'";
        const char* begin = text.c_str();
        char* end = nullptr;
        errno = 0;
        const long double v = std::strtold(begin, &end);
        if (end == begin || *end != '\0') return "expected " + kind + " in " + range_text(lo, hi) + ", " + got;
        if (!std::isfinite(v)) return "expected a finite number in " + range_text(lo, hi) + ", " + got;
        if (integer && v != std::floor(v)) return "expected an integer in " + range_text(lo, hi) + ", " + got;
        // CLI11 then converts an integer with base 0, where "016" is octal 14: only plain decimal digits pass.
        const std::size_t digits = text.find_first_not_of("+-");
        if (integer && text.size() > digits + 1 && text[digits] == '0')
          return "expected an integer in " + range_text(lo, hi) + " written without leading zeros, " + got;
        if (v < lo || v > hi) return "expected " + kind + " in " + range_text(lo, hi) + ", " + got;
        return {};
      },
      range_text(lo, hi), "checked range");
}

inline CLI::Validator number_in(double lo, double hi) { return checked_range(lo, hi, false); }
inline CLI::Validator integer_in(long long lo, long long hi) {
  return checked_range(static_cast<long double>(lo), static_cast<long double>(hi), true);
}

}  // namespace sys

#include "app/number_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <vector>

namespace app::ui {

double shown(double v, int decimals) {
  // Half a unit of the last place written as a literal, so each is the double printf's rounding compares with.
  static constexpr double kHalfUnit[] = {0.5,   0.05,  0.005, 5e-4,  5e-5,  5e-6,  5e-7,  5e-8,
                                         5e-9,  5e-10, 5e-11, 5e-12, 5e-13, 5e-14, 5e-15, 5e-16};
  const int last = static_cast<int>(std::size(kHalfUnit)) - 1;
  return std::signbit(v) && -v < kHalfUnit[std::clamp(decimals, 0, last)] ? 0.0 : v;  // (a positive prints its own zero)
}

int format(char* out, std::size_t size, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  const int n = std::vsnprintf(out, size, fmt, ap);
  va_end(ap);
  return n;
}

std::string vstr(const char* fmt, va_list ap) {
  va_list again;
  va_copy(again, ap);
  char small[256];
  const int n = std::vsnprintf(small, sizeof small, fmt, ap);
  std::string s;
  if (n >= 0 && static_cast<std::size_t>(n) < sizeof small) {
    s.assign(small, static_cast<std::size_t>(n));
  } else if (n >= 0) {
    std::vector<char> big(static_cast<std::size_t>(n) + 1);
    std::vsnprintf(big.data(), big.size(), fmt, again);
    s.assign(big.data(), static_cast<std::size_t>(n));
  }
  va_end(again);
  return s;
}

std::string str(const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  std::string s = vstr(fmt, ap);
  va_end(ap);
  return s;
}

}  // namespace app::ui

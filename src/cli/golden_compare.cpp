#include "cli/golden_compare.hpp"

#include <cmath>
#include <cstdio>

namespace cli {

GoldenVerdict judge(const pixels::Rgba8Image& expected, const pixels::Rgba8Image& actual) {
  GoldenVerdict v;
  char line[256];
  if (expected.width != actual.width || expected.height != actual.height) {
    v.size_mismatch = true;
    std::snprintf(line, sizeof line, "size differs: expected %dx%d, got %dx%d", expected.width, expected.height,
                  actual.width, actual.height);
    v.summary = line;
    return v;
  }
  v.figures = image::compare(expected, actual, kGoldenFailThreshold, kGoldenWarnThreshold);
  v.allowed_fail_pixels = std::uint64_t(std::floor(kGoldenMaxFailFraction * double(expected.width) * expected.height));
  v.pass = v.figures.n_fail <= v.allowed_fail_pixels;
  std::snprintf(line, sizeof line, "%llu px over %.2g (allowed %llu), max %.3f at (%d, %d)",
                static_cast<unsigned long long>(v.figures.n_fail), double(kGoldenFailThreshold),
                static_cast<unsigned long long>(v.allowed_fail_pixels), v.figures.max_error, v.figures.max_x,
                v.figures.max_y);
  v.summary = line;
  return v;
}

}  // namespace cli

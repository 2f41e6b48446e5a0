#pragma once
// The golden-image verdict: what "the same picture" means for `orientlab golden check`
// (docs/rendering-and-goldens.md). llvmpipe renders bit-identically run to run, so the thresholds only have to
// absorb what another Mesa/LLVM build may do at anti-aliased edges — and must still catch a 0.5° turn of the body
// (tests/golden/sensitivity_test.cpp proves they do).
#include <cstdint>
#include <string>

#include "image/image.hpp"

namespace cli {

// A pixel fails when any channel differs by more than this (OIIO compare's failthresh; 0.1 ≈ 26/255).
inline constexpr float kGoldenFailThreshold = 0.1f;
// Pixels over this are counted as warnings (reported, never fatal; ≈ 3/255).
inline constexpr float kGoldenWarnThreshold = 0.01f;
// A scene fails when more than this fraction of its pixels fail (0.05 % = 153 px of a 640×480 frame).
inline constexpr double kGoldenMaxFailFraction = 0.0005;

struct GoldenVerdict {
  bool pass = false;
  bool size_mismatch = false;
  image::Comparison figures;
  std::uint64_t allowed_fail_pixels = 0;
  std::string summary;  // one line: "12 px over 0.1 (allowed 153), max 0.84 at (301, 200)"
};

GoldenVerdict judge(const pixels::Rgba8Image& expected, const pixels::Rgba8Image& actual);

}  // namespace cli

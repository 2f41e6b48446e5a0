#pragma once
// The HTML report of `orientlab golden check`: for every failing scene the expected, actual and difference
// pictures side by side with the comparison's figures, in REPORT/index.html (images beside it).
#include <filesystem>
#include <string>
#include <vector>

#include "cli/golden_compare.hpp"

namespace cli {

struct GoldenFailure {
  std::string name;       // scene name (file stem)
  std::string reason;     // the verdict's summary, or the error that stopped the scene
  bool has_expected = false, has_actual = false, has_diff = false;  // which NAME.*.png files exist
  GoldenVerdict verdict;  // figures (when both images existed and had one size)
};

// Writes REPORT/index.html (atomically). `passed` lists the scenes that passed, by name.
void write_golden_report(const std::filesystem::path& report_dir, const std::vector<GoldenFailure>& failures,
                         const std::vector<std::string>& passed);

}  // namespace cli

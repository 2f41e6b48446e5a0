#include "cli/golden_report.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "sys/files.hpp"

namespace cli {
namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string cell(bool present, const std::string& file, const std::string& caption) {
  if (!present) return "<td class=missing>no " + escape(caption) + " image</td>";
  return "<td><a href=\"" + escape(file) + "\"><img src=\"" + escape(file) + "\" alt=\"" + escape(caption) +
         "\"></a><br>" + escape(caption) + "</td>";
}

std::string figures(const GoldenFailure& f) {
  if (!f.has_expected || !f.has_actual || f.verdict.size_mismatch) return escape(f.reason);
  const auto& c = f.verdict.figures;
  char text[512];
  std::snprintf(text, sizeof text,
                "%llu pixels over the fail threshold %.3g (allowed: %llu)<br>%llu pixels over the warn threshold "
                "%.3g<br>largest difference %.4f at pixel (%d, %d), channel %d<br>mean %.3g, RMS %.3g, PSNR %.1f dB",
                static_cast<unsigned long long>(c.n_fail), double(kGoldenFailThreshold),
                static_cast<unsigned long long>(f.verdict.allowed_fail_pixels),
                static_cast<unsigned long long>(c.n_warn), double(kGoldenWarnThreshold), c.max_error, c.max_x, c.max_y,
                c.max_c, c.mean_error, c.rms_error, c.psnr);
  return text;
}

}  // namespace

void write_golden_report(const std::filesystem::path& report_dir, const std::vector<GoldenFailure>& failures,
                         const std::vector<std::string>& passed) {
  std::ostringstream html;
  html << "<!doctype html>\n<html><head><meta charset=utf-8><title>orientlab golden check</title>\n"
          "<style>body{font-family:sans-serif;margin:2em}td{vertical-align:top;padding:6px;text-align:center}"
          "img{max-width:420px;border:1px solid #ccc}td.fig{text-align:left;font-size:90%}"
          "td.missing{color:#a00}h2{margin-top:2em}</style></head><body>\n"
       << "<h1>orientlab golden check: " << failures.size() << " failing, " << passed.size() << " passing</h1>\n"
       << "<p>Thresholds: a pixel fails when a channel differs by more than " << kGoldenFailThreshold
       << " (of 1.0); a scene fails when more than " << kGoldenMaxFailFraction * 100
       << " % of its pixels fail. Difference picture: red = failing pixel, yellow = over the warn threshold "
       << kGoldenWarnThreshold << ", grey = the expected image, dimmed.</p>\n";
  for (const auto& f : failures) {
    html << "<h2>" << escape(f.name) << "</h2>\n<table><tr>" << cell(f.has_expected, f.name + ".expected.png", "expected")
         << cell(f.has_actual, f.name + ".actual.png", "actual") << cell(f.has_diff, f.name + ".diff.png", "difference")
         << "<td class=fig>" << figures(f) << "</td></tr></table>\n";
  }
  if (!passed.empty()) {
    html << "<h2>Passing</h2>\n<p>";
    for (std::size_t i = 0; i < passed.size(); ++i) html << (i ? ", " : "") << escape(passed[i]);
    html << "</p>\n";
  }
  html << "</body></html>\n";

  try {
    sys::write_file_atomically(report_dir / "index.html", html.str(), sys::Replace::yes);
  } catch (const sys::FileError& e) {
    throw std::runtime_error(std::string("cannot write the report: ") + e.what());
  }
}

}  // namespace cli

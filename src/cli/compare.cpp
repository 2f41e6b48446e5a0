// orientlab compare: the lecture's comparison of the four orientation formats (slide "Criteria for
// Orientation Formats"), every figure computed on the spot (measure/criteria.cpp). Plain text for a
// projector by default, --json for machines.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "cli/number_io.hpp"
#include "cli/output_options.hpp"
#include "measure/criteria.hpp"
#include "sys/option_checks.hpp"

namespace {

const std::string kSynopsis = "orientlab compare [--json] [--time SECONDS] [--precision N | --decimals N]";

std::string printf_string(const char* format, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

// The measured figures (times, percentages, errors) as text and as JSON numbers: rounded as
// --precision / --decimals say, or, without them, each kind of figure in a short form of its own.
class FigureFormat {
 public:
  explicit FigureFormat(const cli::NumberFormat& format) : format_(format) {}

  std::string figure(const char* printf_format, double x) const {
    return format_.is_default() ? printf_string(printf_format, x) : cli::format_number(x, format_);
  }
  std::string ns_text(double ns) const { return figure(ns < 10 ? "%.2f" : "%.1f", ns) + " ns"; }
  std::string percent_text(double x) const {
    const double pct = 100 * x;
    return figure("%.1f", std::abs(pct) < 0.05 && format_.is_default() ? 0.0 : pct) + " %";  // no "-0.0 %"
  }
  std::string small_text(double x) const { return x == 0 ? "0" : figure("%.1e", x); }
  std::string short_number(double x) const { return figure("%.3g", x); }
  // A figure for --json: 17 digits by default.
  double json_figure(double x) const {
    return format_.is_default() ? x : std::stod(cli::format_number(x, format_));
  }

 private:
  cli::NumberFormat format_;
};

// Characters on screen, not bytes: the legends may hold UTF-8 (ω, √); cells are padded by this.
std::size_t display_width(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

struct Row {
  std::string criterion;
  std::vector<std::string> cells;  // one per representation
  std::string legend;              // one line under the row saying what the figures mean
};

std::string other_ops_text(const orient::OpCounts& c) {
  if (!c.div && !c.func) return "-";
  std::string s;
  if (c.div) s += std::to_string(c.div) + " div";
  if (c.func) s += (s.empty() ? "" : " ") + std::to_string(c.func) + " fn";
  return s;
}

std::vector<Row> table_rows(const measure::Comparison& c, const FigureFormat& f) {
  const auto each = [&](auto&& f) {
    std::vector<std::string> cells;
    for (const measure::RepresentationFigures& r : c.reps) cells.push_back(f(r));
    return cells;
  };
  const measure::RepresentationFigures& quat = c.reps[3];
  const measure::InterpolationFigures& mi = c.reps[0].interpolation;
  const measure::InterpolationFigures& qi = quat.interpolation;
  const measure::ComparisonSetup& s = c.setup;
  const auto mul_add = [](const orient::OpCounts& n) {
    return std::to_string(n.mul) + " mul " + std::to_string(n.add) + " add";
  };
  const auto with_nlerp = [&](const std::optional<double>& slerp, const std::optional<double>& nlerp, bool plus) {
    const auto pct = [&](double x) { return (plus ? "+" : "") + f.percent_text(x); };
    if (!slerp) return std::string("no rotation");
    return nlerp ? pct(*slerp) + " (" + pct(*nlerp) + ")" : pct(*slerp);
  };
  std::vector<Row> rows;
  rows.push_back({"Numbers stored", each([](const auto& r) { return std::to_string(r.numbers); }),
                  "numbers kept per rotation; a rotation has 3 degrees of freedom"});
  rows.push_back({"Compose: mul, add", each([&](const auto& r) { return mul_add(r.compose.counted); }),
                  "\"first r1, then r2\": counted by running orient's code on a counting scalar"});
  rows.push_back({"Compose: div, fn", each([](const auto& r) { return other_ops_text(r.compose.counted); }),
                  "divisions, and sqrt/sin/cos/atan2 calls: Euler and axis-angle compose via quaternions"});
  rows.push_back({"Compose: time", each([&](const auto& r) { return f.ns_text(r.compose.ns); }),
                  "measured now: best of many batches of " + std::to_string(s.timing_batch) +
                      " independent compositions"});
  rows.push_back({"To a matrix: mul, add", each([&](const auto& r) {
                    return &r == &c.reps[0] ? std::string("-") : mul_add(r.to_matrix);
                  }),
                  "\"resort to converting back to matrix\" (slide), plus " + other_ops_text(c.reps[1].to_matrix) +
                      " for Euler, " + other_ops_text(c.reps[2].to_matrix) + " for axis-angle"});
  rows.push_back({"Rotate vector: mul, add", each([&](const auto& r) { return mul_add(r.rotate.counted); }),
                  "quaternion: v + 2w(r x v) + 2r x (r x v); as q v q^-1 (two products): " +
                      (quat.rotate_naive ? mul_add(quat.rotate_naive->counted) : std::string("?"))});
  rows.push_back({"Rotate vector: div, fn", each([](const auto& r) { return other_ops_text(r.rotate.counted); }),
                  "Euler angles build the matrix first; axis-angle uses Rodrigues' formula"});
  rows.push_back({"Rotate vector: time", each([&](const auto& r) { return f.ns_text(r.rotate.ns); }),
                  "measured now" + (quat.rotate_naive ? "; q v q^-1 as two products: " + f.ns_text(quat.rotate_naive->ns)
                                                      : std::string())});
  rows.push_back({"Interpolation", each([](const auto& r) {
                    return r.interpolation.method + (r.interpolation.nlerp_speed_deviation ? " (nlerp)" : "");
                  }),
                  "from 30° about x to 150° about (0,1,1)/√2, " + f.short_number(s.interpolate_angle * 180 / M_PI) +
                      "° apart; t from 0 to 1"});
  rows.push_back({"Angular speed deviation", each([&](const auto& r) {
                    return with_nlerp(r.interpolation.speed_deviation, r.interpolation.nlerp_speed_deviation, false);
                  }),
                  "worst |speed/mean - 1| over " + std::to_string(s.speed_samples) +
                      " values of t: SLERP is constant, NLERP fastest in the middle"});
  rows.push_back({"Path vs the great arc", each([&](const auto& r) {
                    return with_nlerp(r.interpolation.path_excess, r.interpolation.nlerp_path_excess, true);
                  }),
                  "how much longer the path is than the shortest one (SLERP's great arc)"});
  rows.push_back({"Rotation at t = 1/2?", each([&](const auto& r) {
                    const auto& i = r.interpolation;
                    if (i.det_at_half) return "no: det " + f.short_number(*i.det_at_half);
                    return std::string(i.lerp_norm_at_half ? "yes (lerp: no)" : "yes");
                  }),
                  "matrix-lerp: |MtM - I|_F = " + f.short_number(mi.orthonormality_at_half.value_or(0)) +
                      " (the slide's \"NO!\"); raw quaternion lerp: |q| = " +
                      f.short_number(qi.lerp_norm_at_half.value_or(0))});
  const auto integration_cell = [&](const std::optional<double>& x) { return x ? f.small_text(*x) : std::string("-"); };
  rows.push_back({"Integration: angle error",
                  each([&](const auto& r) { return integration_cell(r.integration.angle_error); }),
                  std::to_string(s.steps) + " first-order steps of ω = (" + f.short_number(s.omega[0]) + ", " +
                      f.short_number(s.omega[1]) + ", " + f.short_number(s.omega[2]) + ") rad/s, dt = " +
                      f.short_number(s.dt) + " s: radians off the exact exp map"});
  rows.push_back({"Integration: drift", each([&](const auto& r) { return integration_cell(r.integration.drift); }),
                  "how far the raw state left the rotations: |MtM - I|_F, | |q| - 1 |; Euler angles cannot drift"});
  rows.push_back({"  renormalized: error",
                  each([&](const auto& r) { return integration_cell(r.integration.angle_error_renormalized); }),
                  "re-orthonormalizing / normalizing every step removes the drift, not the first-order error"});
  return rows;
}

std::string pad(const std::string& s, std::size_t width) {
  const std::size_t w = display_width(s);
  return s + std::string(width > w ? width - w : 0, ' ');
}

std::string format_text(const measure::Comparison& c, const FigureFormat& f) {
  const std::vector<Row> rows = table_rows(c, f);
  std::vector<std::size_t> widths(c.reps.size() + 1, 0);
  widths[0] = 9;
  for (std::size_t i = 0; i < c.reps.size(); ++i) widths[i + 1] = display_width(c.reps[i].title);
  for (const Row& r : rows) {
    widths[0] = std::max(widths[0], display_width(r.criterion));
    for (std::size_t i = 0; i < r.cells.size(); ++i) widths[i + 1] = std::max(widths[i + 1], display_width(r.cells[i]));
  }
  const auto line = [&](const std::string& first, const std::vector<std::string>& cells) {
    std::string s = pad(first, widths[0]);
    for (std::size_t i = 0; i < cells.size(); ++i) s += "  " + pad(cells[i], widths[i + 1]);
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s + "\n";
  };
  std::string out = "Orientation formats compared (slide \"Criteria for Orientation Formats\"), measured just now\n\n";
  std::vector<std::string> titles, rules;
  for (std::size_t i = 0; i < c.reps.size(); ++i) {
    titles.push_back(c.reps[i].title);
    rules.push_back(std::string(widths[i + 1], '-'));
  }
  out += line("Criterion", titles);
  out += line(std::string(widths[0], '-'), rules);
  for (const Row& r : rows) {
    out += line(r.criterion, r.cells);
    out += "    " + r.legend + "\n";
  }
  out += "\nTimes are from this run (" + f.short_number(c.setup.timing_seconds) +
         " s of timing loops) and vary from machine to machine; counts do not.\n";
  return out;
}

nlohmann::ordered_json optional_json(const std::optional<double>& x, const FigureFormat& f) {
  return x ? nlohmann::ordered_json(f.json_figure(*x)) : nullptr;
}

nlohmann::ordered_json ops_json(const measure::OpFigures& o, const FigureFormat& f) {
  return {{"mul", o.counted.mul}, {"add", o.counted.add},    {"div", o.counted.div},
          {"func", o.counted.func}, {"ns", f.json_figure(o.ns)}, {"route", o.route}};
}

std::string format_json(const measure::Comparison& c, const FigureFormat& f) {
  nlohmann::ordered_json reps = nlohmann::ordered_json::object();
  for (const measure::RepresentationFigures& r : c.reps) {
    nlohmann::ordered_json j;
    j["title"] = r.title;
    j["numbers"] = r.numbers;
    j["degrees_of_freedom"] = r.degrees_of_freedom;
    j["compose"] = ops_json(r.compose, f);
    j["rotate"] = ops_json(r.rotate, f);
    if (r.rotate_naive) j["rotate_naive"] = ops_json(*r.rotate_naive, f);
    j["to_matrix"] = {{"mul", r.to_matrix.mul}, {"add", r.to_matrix.add}, {"div", r.to_matrix.div},
                      {"func", r.to_matrix.func}};
    const auto& i = r.interpolation;
    j["interpolation"] = {{"method", i.method},
                          {"speed_deviation", optional_json(i.speed_deviation, f)},
                          {"path_excess", optional_json(i.path_excess, f)},
                          {"det_at_half", optional_json(i.det_at_half, f)},
                          {"orthonormality_error_at_half", optional_json(i.orthonormality_at_half, f)},
                          {"nlerp_speed_deviation", optional_json(i.nlerp_speed_deviation, f)},
                          {"nlerp_path_excess", optional_json(i.nlerp_path_excess, f)},
                          {"lerp_norm_at_half", optional_json(i.lerp_norm_at_half, f)}};
    j["integration"] = {{"angle_error", optional_json(r.integration.angle_error, f)},
                        {"drift", optional_json(r.integration.drift, f)},
                        {"angle_error_renormalized", optional_json(r.integration.angle_error_renormalized, f)},
                        {"note", r.integration.note}};
    reps[r.key] = j;
  }
  const measure::ComparisonSetup& s = c.setup;
  nlohmann::ordered_json out = {
      {"setup",
       {{"interpolation",
         {{"from", s.interpolate_from},
          {"to", s.interpolate_to},
          {"angle", s.interpolate_angle},
          {"speed_samples", s.speed_samples}}},
        {"integration", {{"omega", s.omega}, {"dt", s.dt}, {"steps", s.steps}, {"frame", "world"}}},
        {"timing", {{"seconds", s.timing_seconds}, {"batch", s.timing_batch}}}}},
      {"representations", reps}};
  return out.dump(2) + "\n";
}

}  // namespace

int run_compare(int argc, char** argv) {
  CLI::App app{"The lecture's comparison of rotation matrices, Euler angles, axis-angle and quaternions: storage, "
               "counted and timed composition and vector rotation, interpolation, integration drift; every "
               "figure computed on the spot.",
               "orientlab compare"};
  bool json = false;
  double seconds = 0.2;
  app.add_flag("--json", json, "machine-readable output");
  app.add_option("--time", seconds, "seconds to spend in the timing loops (default 0.2)")
      ->check(sys::number_in(0.0, 60.0));
  cli::NumberFormat format;
  cli::add_output_options(app, format);
  app.footer(std::string("Counts are exact; times, percentages and errors are printed in a short form of their own\n"
                         "unless --precision or --decimals is given.\n\n") +
             cli::kOutputHelp);
  if (auto status = cli::parse_command_line(app, kSynopsis, argc, argv)) return *status;
  const measure::Comparison c = measure::measure_comparison(seconds);
  cli::OutBuffer out;
  const FigureFormat figures(format);
  out.text(json ? format_json(c, figures) : format_text(c, figures));
  out.flush();
  return out.failed() ? cli::kExitFailure : cli::kExitOk;
}

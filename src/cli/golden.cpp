// orientlab golden check | update: the golden-image regression suite.
//   check   renders every SCENES/NAME.json and compares it with GOLDEN/NAME.png (thresholds: golden_compare.hpp);
//           exit 0 if all pass, 1 if any fails — then REPORT/ holds NAME.{expected,actual,diff}.png and index.html.
//   update  rewrites only the goldens that are new or fail the comparison, and says which; the
//           scenes named on the command line are also refreshed when they differ at all (a golden
//           that `check` reports near its limit is refreshed that way, deliberately, after looking).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "cli/golden_compare.hpp"
#include "cli/golden_report.hpp"
#include "cli/scene_render.hpp"
#include "image/image.hpp"
#include "scene/json.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kSynopsis =
    "orientlab golden check|update [--scenes DIR] [--golden DIR] [--report DIR] [--backend osmesa|egl] [NAME...]";

struct Options {
  std::string mode;
  std::string scenes = "tests/golden/scenes";
  std::string golden;  // default: the parent of --scenes
  std::string report = "golden-report";
  std::string backend = "osmesa";
  std::vector<std::string> names;  // only these scenes (file stems)
};

std::vector<fs::path> scene_files(const Options& o) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(o.scenes, ec))
    if (e.path().extension() == ".json") files.push_back(e.path());
  if (ec) throw std::runtime_error(o.scenes + ": cannot list the scene folder: " + ec.message());
  std::sort(files.begin(), files.end());
  if (!o.names.empty()) {
    std::vector<fs::path> chosen;
    for (const auto& n : o.names) {
      const auto it = std::find_if(files.begin(), files.end(), [&](const fs::path& p) { return p.stem() == n; });
      if (it == files.end()) throw std::runtime_error(o.scenes + ": no scene " + n + ".json");
      chosen.push_back(*it);
    }
    files = chosen;
  }
  if (files.empty()) throw std::runtime_error(o.scenes + ": no *.json scenes");
  return files;
}

// The scene as embedded in a golden PNG: an OBJ path relative to the golden folder, so the committed PNG does
// not depend on where the repository is checked out (`render --from-png` resolves it against the PNG's folder).
std::string embedded_json(scene::Scene s, const fs::path& golden_dir) {
  if (s.mesh != scene::kBuiltinAirplane) s.mesh = fs::relative(s.mesh, fs::absolute(golden_dir)).generic_string();
  return scene::write_scene(s);
}

struct Outcome {
  bool pass = false;
  bool near_limit = false;  // passes with more than half of its allowance of failing pixels used
  std::string line;  // what to print after the name
  cli::GoldenFailure failure;
};

Outcome check_one(cli::SceneRenderer& renderer, const fs::path& file, const fs::path& golden_dir,
                  const fs::path& report_dir) {
  Outcome out;
  const std::string name = file.stem().string();
  out.failure.name = name;
  pixels::Rgba8Image actual;
  try {
    actual = renderer.render(scene::load_scene_file(file));
  } catch (const std::exception& e) {
    out.line = std::string("cannot render: ") + e.what();
    out.failure.reason = out.line;
    return out;
  }
  const fs::path golden = golden_dir / (name + ".png");
  std::optional<pixels::Rgba8Image> expected;
  try {
    expected = image::read_png(golden).image;
  } catch (const image::Error& e) {
    out.line = fs::exists(golden) ? std::string("unreadable golden: ") + e.what()
                                  : "no golden " + golden.string() + " (run `orientlab golden update`)";
  }
  cli::GoldenVerdict verdict;
  if (expected) {
    verdict = cli::judge(*expected, actual);
    out.pass = verdict.pass;
    out.line = verdict.summary;
    out.near_limit = verdict.pass && verdict.figures.n_fail * 2 > verdict.allowed_fail_pixels;
    if (out.near_limit) out.line += "  — near the limit";
  }
  if (out.pass) return out;

  // Evidence for the report (our own output folder: its files are replaced on every run).
  fs::create_directories(report_dir);
  out.failure.reason = out.line;
  out.failure.verdict = verdict;
  image::write_png(report_dir / (name + ".actual.png"), actual, "", image::Overwrite::yes);
  out.failure.has_actual = true;
  if (expected) {
    image::write_png(report_dir / (name + ".expected.png"), *expected, "", image::Overwrite::yes);
    out.failure.has_expected = true;
    if (!verdict.size_mismatch) {
      image::write_png(report_dir / (name + ".diff.png"),
                       image::difference_picture(*expected, actual, cli::kGoldenFailThreshold, cli::kGoldenWarnThreshold),
                       "", image::Overwrite::yes);
      out.failure.has_diff = true;
    }
  }
  return out;
}

int check(const Options& o, const fs::path& golden_dir) {
  const auto files = scene_files(o);
  cli::SceneRenderer renderer(platform::parse_backend(o.backend));
  std::vector<cli::GoldenFailure> failures;
  std::vector<std::string> passed, near_limit;
  const fs::path report_dir = o.report;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const Outcome r = check_one(renderer, files[i], golden_dir, report_dir);
    std::printf("[%2zu/%zu] %s  %-28s %s\n", i + 1, files.size(), r.pass ? "pass" : "FAIL",
                files[i].stem().c_str(), r.line.c_str());
    std::fflush(stdout);
    if (r.pass) passed.push_back(files[i].stem().string());
    else failures.push_back(r.failure);
    if (r.near_limit) near_limit.push_back(files[i].stem().string());
  }
  if (!near_limit.empty()) {
    // Still a pass — but the next small change of the renderer fails it, far from its cause.
    std::string names;
    for (const auto& n : near_limit) names += " " + n;
    std::printf("golden check: %zu scene(s) pass near the limit; look at them, then refresh them deliberately: "
                "orientlab golden update%s\n", near_limit.size(), names.c_str());
  }
  if (failures.empty()) {
    std::printf("golden check: all %zu scenes pass\n", files.size());
    return cli::kExitOk;
  }
  fs::create_directories(report_dir);  // also when no scene could even be rendered
  write_golden_report(report_dir, failures, passed);
  std::printf("golden check: %zu of %zu scenes FAIL — report: %s\n", failures.size(), files.size(),
              (report_dir / "index.html").c_str());
  return cli::kExitFailure;
}

int update(const Options& o, const fs::path& golden_dir) {
  const auto files = scene_files(o);
  cli::SceneRenderer renderer(platform::parse_backend(o.backend));
  int written = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string name = files[i].stem().string();
    const scene::Scene s = scene::load_scene_file(files[i]);
    const pixels::Rgba8Image actual = renderer.render(s);
    const fs::path golden = golden_dir / (name + ".png");
    const std::string json = embedded_json(s, golden_dir);
    std::string what = "new";
    const pixels::Rgba8Image* to_write = &actual;
    image::Png old;
    if (fs::exists(golden)) {
      what = "updated";
      try {
        old = image::read_png(golden);
        const auto verdict = cli::judge(old.image, actual);
        if (!verdict.pass) what += " (was: " + verdict.summary + ")";
        else if (!o.names.empty() && !(old.image == actual)) what = "refreshed (was: " + verdict.summary + ")";
        else if (old.scene_json.value_or("") != json) {
          // The scene's JSON changed but not its picture: the golden keeps its pixels and gets the new
          // scene, so `render --from-png` of it renders today's scene (it kept the old one and said
          // "unchanged").
          what = "scene refreshed (pixels unchanged)";
          to_write = &old.image;
        } else {
          what = "unchanged";
        }
      } catch (const image::Error& e) {
        what += std::string(" (was unreadable: ") + e.what() + ")";
      }
    }
    if (what != "unchanged") {
      image::write_png(golden, *to_write, json, image::Overwrite::yes);
      ++written;
    }
    std::printf("[%2zu/%zu] %-28s %s\n", i + 1, files.size(), name.c_str(), what.c_str());
    std::fflush(stdout);
  }
  std::printf("golden update: %d of %zu goldens written in %s — look at each before committing it\n", written,
              files.size(), golden_dir.c_str());
  return cli::kExitOk;
}

}  // namespace

int run_golden(int argc, char** argv) {
  CLI::App app{"Golden-image regression: render every scene and compare it with its golden PNG.", "orientlab golden"};
  Options o;
  app.add_option("mode", o.mode, "check (compare, exit 1 on any failure) or update (rewrite new / failing goldens)")
      ->required()
      ->check(CLI::IsMember({"check", "update"}));
  app.add_option("names", o.names, "only these scenes (file names without .json)");
  app.add_option("--scenes", o.scenes, "folder of NAME.json scenes (default tests/golden/scenes)");
  app.add_option("--golden", o.golden, "folder of NAME.png goldens (default: the parent of --scenes)");
  app.add_option("--report", o.report, "where a failing check writes its report (default golden-report)");
  app.add_option("--backend", o.backend, "offscreen GL context: osmesa (default) or egl")
      ->check(CLI::IsMember({"osmesa", "egl"}));
  app.footer(
      "A pixel fails when a channel differs by more than 0.1 (of 1.0); a scene fails when more than 0.05 % of its\n"
      "pixels fail, or its size differs. On failure REPORT/index.html shows expected, actual and difference.\n");
  if (auto status = cli::parse_command_line(app, kSynopsis, argc, argv)) return *status;
  fs::path scenes_dir = o.scenes;
  if (!scenes_dir.has_filename()) scenes_dir = scenes_dir.parent_path();  // "tests/golden/scenes/"
  const fs::path golden_dir = o.golden.empty() ? scenes_dir.parent_path() : fs::path(o.golden);
  try {
    return o.mode == "check" ? check(o, golden_dir) : update(o, golden_dir);
  } catch (const scene::ParseError& e) {
    std::fprintf(stderr, "orientlab golden: %s\n", e.what());
    return cli::kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orientlab golden: %s\n", e.what());
    return cli::kExitUsage;
  }
}

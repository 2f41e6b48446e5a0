#pragma once
// The set-up the rotation sub-commands (compose, rotate, inverse, between, mean, align) share: the
// REP options, --degrees, --orthonormalize, --precision / --decimals, NUMBERS, the --help footer,
// parsing, the REPs resolved, and the output buffer with its reporter. Each sub-command's file then
// says only what is its own: its texts, its extra flags and what it does with a record.
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/number_io.hpp"
#include "cli/record_input.hpp"
#include "cli/rep_io.hpp"

namespace cli {

struct RotationCommandSpec {
  const char* name;          // "compose": `orientlab compose`, and the messages' prefix
  const char* summary;       // the first line of --help
  std::string synopsis;      // the usage line
  const char* details;       // the footer's first part: what a line holds, an example
  const char* numbers_help;  // what NUMBERS is, e.g. "one line's numbers (otherwise: read standard input)"
  bool has_from = true;      // --from REP (required): the rotations read
  bool has_to = true;        // --to REP
  const char* default_to = nullptr;  // --to's default; nullptr: the same as --from
  const char* degrees_help = "angles in degrees, in and out (also the rotvec length)";
};

class RotationCommand {
 public:
  explicit RotationCommand(const RotationCommandSpec& spec);
  RotationCommand(const RotationCommand&) = delete;
  RotationCommand& operator=(const RotationCommand&) = delete;

  // For a sub-command's own options, added before parse().
  CLI::App& app() { return app_; }
  // Parses argv and resolves the REPs. std::nullopt: go on; otherwise the exit status to return now.
  std::optional<int> parse(int argc, char** argv);

  const Rep& from() const { return *from_; }
  const Rep& to() const { return *to_; }
  const ReadOptions& read() const { return read_; }
  const std::vector<std::string>& numbers() const { return numbers_; }
  OutBuffer& out() { return out_; }
  const Reporter& report() const { return report_; }
  // The prompt on stderr when standard input is a terminal and no NUMBERS were given.
  void prompt(const std::string& what) const;
  // The exit status after the last answer: 1 if a write failed, else 0.
  int finish();

 private:
  RotationCommandSpec spec_;
  CLI::App app_;
  std::string from_name_, to_name_;
  ReadOptions read_;
  NumberFormat format_;
  std::vector<std::string> numbers_;
  std::optional<Rep> from_, to_;
  OutBuffer out_;
  Reporter report_;
};

}  // namespace cli

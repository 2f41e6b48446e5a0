#pragma once
// Command-line parsing for the calculator's sub-commands, on top of CLI11, with our conventions:
//  - `--help` prints the help on stdout and exits 0;
//  - a usage error prints the reason and the synopsis on stderr and exits 2 (cli::kExitUsage);
//  - negative numbers are numbers, also as positionals: "-0.7", "-1e-3", and "-.5" (which CLI11
//    alone would take for a short option '-.').
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace cli {

// Parses argv[1..argc) (argv[0] is the sub-command's name). std::nullopt: go on;
// otherwise the exit status the sub-command must return now.
std::optional<int> parse_command_line(CLI::App& app, const std::string& synopsis, int argc, char** argv);

// Reports a usage error found after parsing (e.g. an unknown REP) like CLI11's own: exit 2.
int usage_error(const CLI::App& app, const std::string& synopsis, const std::string& message);

// A finite double from an option value, or a usage error. Used where CLI11 would accept "nan".
bool parse_option_number(const std::string& text, double& out, std::string& error, const std::string& what);

}  // namespace cli

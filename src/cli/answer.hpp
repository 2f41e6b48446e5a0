#pragma once
// What the rotation-answering sub-commands (compose, inverse, between, mean, align) share: the
// REP options read into cli::Rep, and one answer written as a line of --to's numbers.
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/number_io.hpp"
#include "cli/record_input.hpp"
#include "cli/rep_io.hpp"

namespace cli {

// A REP named on the command line; a usage error (exit 2) in `status` if the name is unknown.
std::optional<Rep> rep_option(const CLI::App& app, const std::string& synopsis, const std::string& name,
                              const char* option, int& status);

// Writes `rotation` as `to` on one line; at gimbal lock, warns naming `where`.
void write_answer(const Rep& to, const Rotation& rotation, bool degrees, const Where& where, const Reporter& report,
                  OutBuffer& out);

// The prompt on stderr when standard input is a terminal and no NUMBERS were given.
void prompt_if_terminal(const std::vector<std::string>& numbers, const char* command, const std::string& what);

}  // namespace cli

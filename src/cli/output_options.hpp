#pragma once
// --precision N and --decimals N, the same on every calculator sub-command (cli::NumberFormat).
#include <CLI/CLI.hpp>

#include "cli/number_io.hpp"

namespace cli {

// Adds both options to `app`, writing into `format`; they exclude each other.
void add_output_options(CLI::App& app, NumberFormat& format);

// What --help says about them (for a sub-command's footer).
extern const char* const kOutputHelp;

}  // namespace cli

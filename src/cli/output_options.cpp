#include "cli/output_options.hpp"

namespace cli {

const char* const kOutputHelp =
    "Numbers are printed with 17 significant digits (the exact round trip of a double);\n"
    "--precision N prints N significant digits (1..17), --decimals N rounds to N digits after the\n"
    "point (0..17) and drops trailing zeros: --decimals 12 turns 6.1232339957367660e-17 into 0.\n"
    "A number that prints as zero is printed 0, never -0.\n";

void add_output_options(CLI::App& app, NumberFormat& format) {
  CLI::Option* precision = app.add_option("--precision", format.precision, "significant digits printed (1-17, default 17)")
                               ->check(CLI::Range(1, 17))
                               ->type_name("N");
  CLI::Option* decimals = app.add_option("--decimals", format.decimals, "fixed point: N digits after the point (0-17)")
                              ->check(CLI::Range(0, 17))
                              ->type_name("N");
  precision->excludes(decimals);
  decimals->excludes(precision);
}

}  // namespace cli

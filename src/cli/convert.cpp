// orientlab convert: one rotation from one representation to another.
#include <cstdio>
#include <string>
#include <unistd.h>
#include <vector>

#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "cli/number_io.hpp"
#include "cli/record_input.hpp"
#include "cli/rep_io.hpp"

namespace {

const std::string kSynopsis = "orientlab convert --from REP --to REP [--degrees] [--orthonormalize] [NUMBERS...]";

const char* const kExamples =
    "With NUMBERS, converts that one rotation; without, reads standard input: one rotation per line,\n"
    "numbers separated by spaces, tabs or commas; blank lines and '#' comments are skipped; one output\n"
    "line per input line, numbers with 17 significant digits. A bad line stops the run with a message\n"
    "naming it on stderr and exit status 2; the lines before it have been written.\n\n"
    "Examples:\n"
    "  orientlab convert --from axis-angle --to quat --degrees 0 0 1 90\n"
    "      0.70710678118654757 0 0 0.70710678118654757\n"
    "  orientlab convert --from quat --to euler-ZYX --degrees 0.7 -0.7 0 0\n"
    "      0 0 -90\n"
    "  printf '1 0 0 0\\n0,0,1,0\\n' | orientlab convert --from quat --to matrix\n";

}  // namespace

int run_convert(int argc, char** argv) {
  CLI::App app{"Convert rotations between representations.", "orientlab convert"};
  std::string from_name, to_name;
  cli::ReadOptions read;
  std::vector<std::string> numbers;
  app.add_option("--from", from_name, "representation of the input (see REP below)")->required()->type_name("REP");
  app.add_option("--to", to_name, "representation of the output")->required()->type_name("REP");
  app.add_flag("--degrees", read.degrees, "angles in degrees, in and out (also the rotvec length)");
  app.add_flag("--orthonormalize", read.orthonormalize,
               "matrix input: take the nearest rotation (polar factor); det < 0 stays an error");
  app.add_option("NUMBERS", numbers, "one rotation's numbers (otherwise: read standard input)")->type_name("NUMBER");
  app.footer(std::string(kExamples) + "\n" + cli::kRepHelp);
  if (auto status = cli::parse_command_line(app, kSynopsis, argc, argv)) return *status;

  const auto from = cli::parse_rep(from_name);
  if (!from) return cli::usage_error(app, kSynopsis, "unknown REP '" + from_name + "' for --from");
  const auto to = cli::parse_rep(to_name);
  if (!to) return cli::usage_error(app, kSynopsis, "unknown REP '" + to_name + "' for --to");

  cli::OutBuffer out;
  const cli::Reporter report("orientlab convert", out);
  const std::string to_label = cli::rep_name(*to);
  if (numbers.empty() && isatty(STDIN_FILENO))
    std::fprintf(stderr, "orientlab convert: reading rotations (%s) from standard input, one per line; Ctrl-D ends\n",
                 cli::number_layout(*from).c_str());
  const std::size_t n_out = cli::number_count(*to);
  return cli::for_each_record(
      numbers, {cli::number_count(*from), cli::number_layout(*from)}, report, out,
      [&](const double* values, const cli::Where& where) {
        const cli::Rotation rotation = cli::read_rotation(*from, values, read);
        double result[9];
        if (cli::write_rotation(*to, rotation, read.degrees, result))
          report.warning(where, cli::gimbal_lock_warning(to_label));
        out.line(result, n_out);
      });
}

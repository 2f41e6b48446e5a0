// orientlab convert: one rotation from one representation to another.
#include <cstdio>
#include <string>
#include <unistd.h>
#include <vector>

#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "cli/number_io.hpp"
#include "cli/output_options.hpp"
#include "cli/record_input.hpp"
#include "cli/rep_io.hpp"

namespace {

const std::string kSynopsis =
    "orientlab convert --from REP --to REP|all [--seq SEQ]... [--degrees] [--orthonormalize] "
    "[--precision N | --decimals N] [NUMBERS...]";

const char* const kExamples =
    "With NUMBERS, converts that one rotation; without, reads standard input: one rotation per line,\n"
    "numbers separated by spaces, tabs or commas; blank lines and '#' comments are skipped; one output\n"
    "line per input line. A bad line stops the run with a message naming it on stderr and exit\n"
    "status 2; the lines before it have been written.\n"
    "--to all prints, for each input, a block of every representation, each labelled: quat, matrix\n"
    "(three rows), axis-angle, rotvec, euler-ZYX, euler-XYZ and one more per --seq SEQ; blocks are\n"
    "separated by a blank line.\n\n"
    "Examples:\n"
    "  orientlab convert --from axis-angle --to quat --degrees 0 0 1 90\n"
    "      0.70710678118654757 0 0 0.70710678118654757\n"
    "  orientlab convert --from quat --to euler-ZYX --degrees 0.7 -0.7 0 0\n"
    "      0 0 -90\n"
    "  printf '1 0 0 0\\n0,0,1,0\\n' | orientlab convert --from quat --to matrix\n"
    "  orientlab convert --from quat --to matrix --decimals 12 0.70710678118654757 0 0 0.70710678118654757\n"
    "      0 -1 0 1 0 0 0 0 1\n";

// The blocks of --to all: every REP once, Euler ZYX and XYZ, then the --seq ones.
std::vector<cli::Rep> all_reps(const std::vector<orient::EulerSequence>& extra) {
  std::vector<cli::Rep> reps;
  for (const char* name : {"quat", "matrix", "axis-angle", "rotvec", "euler-ZYX", "euler-XYZ"})
    reps.push_back(*cli::parse_rep(name));
  for (const auto& seq : extra)
    if (seq != reps[4].seq && seq != reps[5].seq) reps.push_back({cli::RepKind::kEuler, seq});
  return reps;
}

// One labelled block: "quat        w x y z", the matrix as three rows under its label.
void write_block(const std::vector<cli::Rep>& reps, const cli::Rotation& rotation, bool degrees, bool first,
                 const cli::Where& where, const cli::Reporter& report, cli::OutBuffer& out) {
  if (!first) out.text("\n");
  for (const cli::Rep& rep : reps) {
    double result[9];
    const std::string label = cli::rep_name(rep);
    if (cli::write_rotation(rep, rotation, degrees, result)) report.warning(where, cli::gimbal_lock_warning(label));
    const std::string padded = label + std::string(label.size() < 12 ? 12 - label.size() : 1, ' ');
    if (rep.kind == cli::RepKind::kMatrix) {
      for (int r = 0; r < 3; ++r) {
        out.text(r == 0 ? padded : std::string(padded.size(), ' '));
        out.line(result + 3 * r, 3);
      }
    } else {
      out.text(padded);
      out.line(result, cli::number_count(rep));
    }
  }
}

}  // namespace

int run_convert(int argc, char** argv) {
  CLI::App app{"Convert rotations between representations.", "orientlab convert"};
  std::string from_name, to_name;
  cli::ReadOptions read;
  std::vector<std::string> numbers, seq_names;
  cli::NumberFormat format;
  app.add_option("--from", from_name, "representation of the input (see REP below)")->required()->type_name("REP");
  app.add_option("--to", to_name, "representation of the output, or all")->required()->type_name("REP");
  app.add_option("--seq", seq_names, "--to all: one more Euler sequence (repeatable)")
      ->type_name("SEQ")
      ->allow_extra_args(false);  // one SEQ per --seq: the numbers after it stay NUMBERS
  app.add_flag("--degrees", read.degrees, "angles in degrees, in and out (also the rotvec length)");
  app.add_flag("--orthonormalize", read.orthonormalize,
               "matrix input: take the nearest rotation (polar factor); det < 0 stays an error");
  cli::add_output_options(app, format);
  app.add_option("NUMBERS", numbers, "one rotation's numbers (otherwise: read standard input)")->type_name("NUMBER");
  app.footer(std::string(kExamples) + "\n" + cli::kOutputHelp + "\n" + cli::kRepHelp);
  if (auto status = cli::parse_command_line(app, kSynopsis, argc, argv)) return *status;

  const auto from = cli::parse_rep(from_name);
  if (!from) return cli::usage_error(app, kSynopsis, "unknown REP '" + from_name + "' for --from");
  const bool to_all = to_name == "all";
  const auto to = to_all ? cli::parse_rep("quat") : cli::parse_rep(to_name);
  if (!to) return cli::usage_error(app, kSynopsis, "unknown REP '" + to_name + "' for --to");
  std::vector<orient::EulerSequence> extra;
  for (const std::string& name : seq_names) {
    const auto seq = orient::parse_euler_sequence(name);
    if (!seq) return cli::usage_error(app, kSynopsis, "unknown Euler sequence '" + name + "' for --seq");
    extra.push_back(*seq);
  }
  if (!extra.empty() && !to_all) return cli::usage_error(app, kSynopsis, "--seq is only for --to all");

  cli::OutBuffer out;
  out.set_format(format);
  const cli::Reporter report("orientlab convert", out);
  const std::string to_label = cli::rep_name(*to);
  if (numbers.empty() && isatty(STDIN_FILENO))
    std::fprintf(stderr, "orientlab convert: reading rotations (%s) from standard input, one per line; Ctrl-D ends\n",
                 cli::number_layout(*from).c_str());
  const std::size_t n_out = cli::number_count(*to);
  if (to_all) {
    const std::vector<cli::Rep> reps = all_reps(extra);
    bool first = true;
    return cli::for_each_record(numbers, {cli::number_count(*from), cli::number_layout(*from)}, report, out,
                                [&](const double* values, const cli::Where& where) {
                                  const cli::Rotation rotation = cli::read_rotation(*from, values, read);
                                  write_block(reps, rotation, read.degrees, first, where, report, out);
                                  first = false;
                                });
  }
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

// orientlab inverse: the rotation undoing r (slide "Quaternion Inverse": q⁻¹ = (w, −v) for unit q;
// slide "Rotation Matrices": R⁻¹ = Rᵀ).
#include <string>
#include <vector>

#include "cli/answer.hpp"
#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "cli/output_options.hpp"

namespace {

const std::string kSynopsis =
    "orientlab inverse --from REP [--to REP] [--degrees] [--orthonormalize] [--precision N | --decimals N] "
    "[NUMBERS...]";

const char* const kDetails =
    "Each line holds one rotation of --from; prints its inverse as --to (default: --from): the\n"
    "conjugate quaternion (w, -x, -y, -z), or the transpose when --to is matrix.\n"
    "With NUMBERS, inverts that one rotation; without, reads standard input (blank lines and '#'\n"
    "comments skipped, numbers separated by spaces, tabs or commas). A bad line stops the run with a\n"
    "message naming it and exit status 2; the lines before it have been written.\n\n"
    "Example:\n"
    "  orientlab inverse --from euler-ZYX --degrees 90 0 0\n"
    "      -90 0 0\n";

}  // namespace

int run_inverse(int argc, char** argv) {
  CLI::App app{"Invert rotations.", "orientlab inverse"};
  std::string from_name, to_name;
  cli::ReadOptions read;
  cli::NumberFormat format;
  std::vector<std::string> numbers;
  app.add_option("--from", from_name, "representation of the input (see REP below)")->required()->type_name("REP");
  app.add_option("--to", to_name, "representation of the output (default: --from)")->type_name("REP");
  app.add_flag("--degrees", read.degrees, "angles in degrees, in and out (also the rotvec length)");
  app.add_flag("--orthonormalize", read.orthonormalize, "matrix input: take the nearest rotation (polar factor)");
  cli::add_output_options(app, format);
  app.add_option("NUMBERS", numbers, "one rotation's numbers (otherwise: read standard input)")->type_name("NUMBER");
  app.footer(std::string(kDetails) + "\n" + cli::kOutputHelp + "\n" + cli::kRepHelp);
  if (auto status = cli::parse_command_line(app, kSynopsis, argc, argv)) return *status;

  int status = 0;
  const auto from = cli::rep_option(app, kSynopsis, from_name, "--from", status);
  if (!from) return status;
  const auto to = to_name.empty() ? from : cli::rep_option(app, kSynopsis, to_name, "--to", status);
  if (!to) return status;

  cli::OutBuffer out;
  out.set_format(format);
  const cli::Reporter report("orientlab inverse", out);
  cli::prompt_if_terminal(numbers, "inverse", "rotations (" + cli::number_layout(*from) + ")");
  const bool by_matrix = to->kind == cli::RepKind::kMatrix;
  return cli::for_each_record(
      numbers, {cli::number_count(*from), cli::number_layout(*from)}, report, out,
      [&](const double* values, const cli::Where& where) {
        const cli::Rotation r = cli::read_rotation(*from, values, read);
        const cli::Rotation inverse =
            by_matrix ? cli::Rotation(orient::transpose(r.matrix())) : cli::Rotation(orient::conjugate(r.quat()));
        cli::write_answer(*to, inverse, read.degrees, where, report, out);
      });
}

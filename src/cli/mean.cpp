// orientlab mean: the chordal L2 mean of all input rotations (Markley et al. 2007; orient/mean.hpp).
#include <string>
#include <vector>

#include "cli/answer.hpp"
#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "cli/rotation_command.hpp"
#include "orient/mean.hpp"

namespace {

const std::string kSynopsis =
    "orientlab mean --from REP [--to REP] [--weighted] [--degrees] [--orthonormalize] "
    "[--precision N | --decimals N] [NUMBERS...]";

const char* const kDetails =
    "Reads every line (one rotation of --from each; with --weighted followed by a weight >= 0) and\n"
    "prints one rotation as --to (default: --from): the chordal L2 mean, the unit quaternion q\n"
    "maximizing q^T M q for M = sum of w_i q_i q_i^T — the eigenvector of M's largest eigenvalue\n"
    "(Markley, Cheng, Crassidis & Oshman 2007; scipy's Rotation.mean). It minimizes the weighted sum\n"
    "of squared Frobenius distances |R - R_i|^2, and q_i and -q_i count the same. If the two largest\n"
    "eigenvalues are equal (e.g. two rotations 180 deg apart) the mean is not unique: a warning.\n"
    "A bad line stops the run with a message naming it and exit status 2, and nothing is printed;\n"
    "so does an input without rotations or with all weights 0.\n\n"
    "Example (the mean of 0 and 90 deg about z is 45 deg about z):\n"
    "  printf '0 0 1 0\\n0 0 1 90\\n' | orientlab mean --from axis-angle --degrees\n"
    "      0 0 1 45.000000000000007\n";

}  // namespace

int run_mean(int argc, char** argv) {
  cli::RotationCommand cmd({"mean", "The mean of rotations (chordal L2, Markley 2007).", kSynopsis, kDetails,
                            "one rotation's numbers (otherwise: read standard input)"});
  bool weighted = false;
  cmd.app().add_flag("--weighted", weighted, "each line ends in a weight >= 0");
  if (auto status = cmd.parse(argc, argv)) return *status;
  const cli::Rep& from = cmd.from();
  const cli::Rep& to = cmd.to();
  const cli::ReadOptions& read = cmd.read();
  cli::OutBuffer& out = cmd.out();
  const cli::Reporter& report = cmd.report();
  const std::size_t n = cli::number_count(from);
  const std::string layout = cli::number_layout(from) + (weighted ? ", then a weight" : "");
  cmd.prompt("rotations (" + layout + ")");
  orient::ChordalMean<double> mean;
  const int status = cli::for_each_record(cmd.numbers(), {n + (weighted ? 1 : 0), layout}, report, out,
                                [&](const double* values, const cli::Where&) {
                                  const double w = weighted ? values[n] : 1.0;
                                  if (w < 0) throw cli::InputError("the weight " + cli::format_number(w) + " is < 0");
                                  mean.add(cli::read_rotation(from, values, read).quat(), w);
                                });
  if (status != cli::kExitOk) return status;
  if (mean.count() == 0) return report.error("no rotations in the input: the mean needs at least one");
  if (!(mean.total_weight() > 0)) return report.error("every weight is 0: the mean needs a positive one");
  const auto result = mean.result();
  if (result.gap <= 1e-12)
    report.warning("the mean is not unique: the two largest eigenvalues of sum w q q^T are equal");
  double line[9];
  if (cli::write_rotation(to, cli::Rotation(result.mean), read.degrees, line))
    report.warning(cli::gimbal_lock_warning(cli::rep_name(to)));
  out.line(line, cli::number_count(to));
  return cmd.finish();
}

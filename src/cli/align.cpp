// orientlab align: Wahba's problem, the rotation R minimizing Σ wᵢ ‖bᵢ − R aᵢ‖² (orient/align.hpp).
#include <cmath>
#include <string>
#include <vector>

#include "cli/answer.hpp"
#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "cli/rotation_command.hpp"
#include "orient/align.hpp"

namespace {

const std::string kSynopsis =
    "orientlab align [--to REP] [--weighted] [--rmsd] [--degrees] [--precision N | --decimals N] [NUMBERS...]";

const char* const kDetails =
    "Reads every line, a pair of vectors 'ax ay az bx by bz' (with --weighted followed by a weight\n"
    ">= 0), and prints the rotation R taking the a's onto the b's as --to (default quat): the R\n"
    "minimizing sum w_i |b_i - R a_i|^2 (Wahba's problem; scipy's align_vectors(b, a)), from the SVD\n"
    "B = sum w_i b_i a_i^T = U S V^T as R = U diag(1, 1, det U det V) V^T. The vectors are used as\n"
    "given (not normalized): longer vectors weigh more. --rmsd adds a line with the root-mean-square\n"
    "residual sqrt(sum w_i |b_i - R a_i|^2 / sum w_i). Fewer than two non-parallel pairs leave R not\n"
    "unique: a warning (R is then one of the rotations that fit). A bad line stops the run with a\n"
    "message naming it and exit status 2, and nothing is printed; so does an input without pairs or\n"
    "with all weights 0.\n\n"
    "Example (x onto y and y onto -x: 90 deg about z):\n"
    "  printf '1 0 0 0 1 0\\n0 1 0 -1 0 0\\n' | orientlab align --to axis-angle --degrees\n"
    "      0 0 1 90\n";

}  // namespace

int run_align(int argc, char** argv) {
  cli::RotationCommand cmd({"align", "The rotation taking vectors a onto vectors b (Wahba's problem).", kSynopsis,
                            kDetails, "one pair's numbers (otherwise: read standard input)", false, true, "quat",
                            "output angles in degrees (also the rotvec length)"});
  bool weighted = false, rmsd = false;
  cmd.app().add_flag("--weighted", weighted, "each line ends in a weight >= 0");
  cmd.app().add_flag("--rmsd", rmsd, "also print the root-mean-square residual");
  if (auto status = cmd.parse(argc, argv)) return *status;
  const cli::Rep& to = cmd.to();
  const bool degrees = cmd.read().degrees;
  cli::OutBuffer& out = cmd.out();
  const cli::Reporter& report = cmd.report();
  const std::string layout = weighted ? "ax ay az bx by bz w" : "ax ay az bx by bz";
  cmd.prompt("pairs of vectors (" + layout + ")");
  struct Pair {
    orient::Vec3<double> a, b;
    double w;
  };
  std::vector<Pair> pairs;  // kept for the residual, which sums cannot give without cancellation
  orient::WahbaSolver<double> solver;
  const int status = cli::for_each_record(cmd.numbers(), {weighted ? 7u : 6u, layout}, report, out,
                                [&](const double* v, const cli::Where&) {
                                  const double w = weighted ? v[6] : 1.0;
                                  if (w < 0) throw cli::InputError("the weight " + cli::format_number(w) + " is < 0");
                                  const Pair p{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, w};
                                  solver.add(p.a, p.b, p.w);
                                  if (rmsd) pairs.push_back(p);
                                });
  if (status != cli::kExitOk) return status;
  if (!(solver.total_weight() > 0))
    return report.error("no pairs with a positive weight in the input: align needs at least one");
  const orient::Alignment<double> a = solver.solve();
  if (!a.unique)
    report.warning("fewer than two non-parallel pairs: the rotation is not unique (this is one that fits)");
  double line[9];
  if (cli::write_rotation(to, cli::Rotation(a.rotation), degrees, line))
    report.warning(cli::gimbal_lock_warning(cli::rep_name(to)));
  out.line(line, cli::number_count(to));
  if (rmsd) {
    double sum = 0;
    for (const Pair& p : pairs) {
      const orient::Vec3<double> d = p.b - a.rotation * p.a;
      sum += p.w * orient::detail::dot3(d, d);
    }
    const double value = std::sqrt(sum / solver.total_weight());
    out.line(&value, 1);
  }
  return cmd.finish();
}

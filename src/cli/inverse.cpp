// orientlab inverse: the rotation undoing r (slide "Quaternion Inverse": q⁻¹ = (w, −v) for unit q;
// slide "Rotation Matrices": R⁻¹ = Rᵀ).
#include <string>
#include <vector>

#include "cli/answer.hpp"
#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "cli/rotation_command.hpp"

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
  cli::RotationCommand cmd({"inverse", "Invert rotations.", kSynopsis, kDetails,
                            "one rotation's numbers (otherwise: read standard input)"});
  if (auto status = cmd.parse(argc, argv)) return *status;
  const cli::Rep& from = cmd.from();
  const cli::Rep& to = cmd.to();
  cmd.prompt("rotations (" + cli::number_layout(from) + ")");
  const bool by_matrix = to.kind == cli::RepKind::kMatrix;
  return cli::for_each_record(
      cmd.numbers(), {cli::number_count(from), cli::number_layout(from)}, cmd.report(), cmd.out(),
      [&](const double* values, const cli::Where& where) {
        const cli::Rotation r = cli::read_rotation(from, values, cmd.read());
        const cli::Rotation inverse =
            by_matrix ? cli::Rotation(orient::transpose(r.matrix())) : cli::Rotation(orient::conjugate(r.quat()));
        cli::write_answer(to, inverse, cmd.read().degrees, where, cmd.report(), cmd.out());
      });
}

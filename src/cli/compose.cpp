// orientlab compose: "first r₁, then r₂, …" = r_k ⋯ r₂ r₁ (slide "Quaternion Composition": q₂q₁).
#include <string>
#include <vector>

#include "cli/answer.hpp"
#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "cli/rotation_command.hpp"

namespace {

const std::string kSynopsis =
    "orientlab compose --from REP [--to REP] [--degrees] [--orthonormalize] [--precision N | --decimals N] "
    "[NUMBERS...]";

const char* const kDetails =
    "Each line holds k >= 2 rotations of --from, in the order they are applied; prints the rotation\n"
    "'first r1, then r2, ...' = rk ... r2 r1 as --to (default: --from). Quaternions multiply as\n"
    "q2 q1 (Hamilton product), matrices as R2 R1 (used when --to is matrix, so exact matrices stay exact).\n"
    "With NUMBERS, composes that one line; without, reads standard input (blank lines and '#'\n"
    "comments skipped, numbers separated by spaces, tabs or commas). A bad line stops the run with a\n"
    "message naming it and exit status 2; the lines before it have been written.\n\n"
    "Example (the slide's q2 q1: first 90 deg about x, then 90 deg about y):\n"
    "  orientlab compose --from axis-angle --degrees 1 0 0 90  0 1 0 90\n"
    "      0.57735026918962584 0.57735026918962584 -0.57735026918962584 120\n";

}  // namespace

int run_compose(int argc, char** argv) {
  cli::RotationCommand cmd({"compose", "Compose rotations: first r1, then r2, ...", kSynopsis, kDetails,
                            "one line's numbers (otherwise: read standard input)"});
  if (auto status = cmd.parse(argc, argv)) return *status;
  const cli::Rep& from = cmd.from();
  const cli::Rep& to = cmd.to();
  const std::size_t n = cli::number_count(from);
  const std::string layout = cli::number_layout(from);
  cmd.prompt("lines of rotations (" + layout + " each)");
  const bool by_matrix = to.kind == cli::RepKind::kMatrix;
  return cli::for_each_variable_record(
      cmd.numbers(), {2 * n, "two or more rotations of " + layout, n}, cmd.report(), cmd.out(),
      [&](const double* values, std::size_t count, const cli::Where& where) {
        if (by_matrix) {
          cli::Mat3 m = cli::read_rotation(from, values, cmd.read()).matrix();
          for (std::size_t i = n; i < count; i += n) m = cli::read_rotation(from, values + i, cmd.read()).matrix() * m;
          cli::write_answer(to, cli::Rotation(m), cmd.read().degrees, where, cmd.report(), cmd.out());
        } else {
          cli::Quat q = cli::read_quat(from, values, cmd.read());
          for (std::size_t i = n; i < count; i += n) q = orient::compose(cli::read_quat(from, values + i, cmd.read()), q);
          cli::write_answer(to, cli::Rotation(q), cmd.read().degrees, where, cmd.report(), cmd.out());
        }
      });
}

// orientlab rotate: v' = q v q⁻¹ = R v (slides "Rotating Vectors with Quaternions", "Rotation Matrices").
#include <string>
#include <vector>

#include "cli/answer.hpp"
#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "cli/rotation_command.hpp"

namespace {

const std::string kSynopsis =
    "orientlab rotate --from REP [--degrees] [--orthonormalize] [--precision N | --decimals N] [NUMBERS...]";

const char* const kDetails =
    "Each line holds one rotation of --from, then one or more vectors (x y z each); prints the rotated\n"
    "vectors v' = q v q^-1 = R v on one line. The rotation is turned into its matrix once per line\n"
    "(9 multiplications per vector instead of the quaternion sandwich's 15).\n"
    "With NUMBERS, rotates that one line; without, reads standard input (blank lines and '#' comments\n"
    "skipped, numbers separated by spaces, tabs or commas). A bad line stops the run with a message\n"
    "naming it and exit status 2; the lines before it have been written.\n\n"
    "Example (90 deg about z takes x to y and y to -x):\n"
    "  orientlab rotate --from axis-angle --degrees 0 0 1 90  1 0 0  0 1 0\n"
    "      0 1 0 -1 0 0\n";

}  // namespace

int run_rotate(int argc, char** argv) {
  cli::RotationCommand cmd({"rotate", "Rotate vectors by a rotation.", kSynopsis, kDetails,
                            "one line's numbers (otherwise: read standard input)", true, false, nullptr,
                            "angles in degrees (also the rotvec length)"});
  if (auto status = cmd.parse(argc, argv)) return *status;
  const cli::Rep& from = cmd.from();
  const cli::ReadOptions& read = cmd.read();
  cli::OutBuffer& out = cmd.out();
  const std::size_t n = cli::number_count(from);
  const std::string layout = cli::number_layout(from) + ", then x y z per vector";
  cmd.prompt("lines of a rotation and vectors (" + layout + ")");
  return cli::for_each_variable_record(
      cmd.numbers(), {n + 3, layout, 3}, cmd.report(), out, [&](const double* values, std::size_t count, const cli::Where&) {
        const cli::Mat3 r = cli::read_rotation(from, values, read).matrix();
        double rotated[cli::Fields::kMax];
        for (std::size_t i = n; i < count; i += 3) {
          const orient::Vec3<double> v = r * orient::Vec3<double>(values[i], values[i + 1], values[i + 2]);
          rotated[i - n] = v.x, rotated[i - n + 1] = v.y, rotated[i - n + 2] = v.z;
        }
        out.line(rotated, count - n);
      });
}

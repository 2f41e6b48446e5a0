// orientlab between: the rotation taking direction v to direction w (slide "Axis-Angle
// Representation": r = v̂ × ŵ normalized, θ = arccos(v̂ · ŵ); orient/rotation_between.hpp).
#include <string>
#include <vector>

#include "cli/answer.hpp"
#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "cli/rotation_command.hpp"

namespace {

const std::string kSynopsis =
    "orientlab between [--to REP] [--degrees] [--precision N | --decimals N] [NUMBERS...]";

const char* const kDetails =
    "Each line holds two vectors 'vx vy vz wx wy wz' of any non-zero length; prints the rotation\n"
    "taking the direction of v to that of w about their common normal, as --to (default axis-angle):\n"
    "axis v x w normalized, angle arccos(v.w / |v||w|) (computed as atan2(|v x w|, v.w), accurate\n"
    "at every angle). Parallel vectors: the identity. Antiparallel vectors (|v x w| within 64 ulps of\n"
    "0): angle pi about v x e normalized, e the coordinate axis of v's smallest |component| (x before y\n"
    "before z on ties), with a warning naming the line, since every axis perpendicular to v would do.\n"
    "A zero vector is an error (exit status 2), as is any bad line; the lines before it have been written.\n\n"
    "Example (the slide's v = x, w = y: 90 deg about z):\n"
    "  orientlab between --degrees 1 0 0  0 1 0\n"
    "      0 0 1 90\n";

}  // namespace

int run_between(int argc, char** argv) {
  cli::RotationCommand cmd({"between", "The rotation taking one direction to another.", kSynopsis, kDetails,
                            "one line's numbers (otherwise: read standard input)", false, true, "axis-angle",
                            "output angles in degrees (also the rotvec length)"});
  if (auto status = cmd.parse(argc, argv)) return *status;
  const cli::Rep& to = cmd.to();
  const bool degrees = cmd.read().degrees;
  cli::OutBuffer& out = cmd.out();
  const cli::Reporter& report = cmd.report();
  cmd.prompt("pairs of vectors (vx vy vz wx wy wz)");
  const auto angle = [degrees](double a) { return degrees ? cli::radians_to_degrees(a) : a; };
  return cli::for_each_record(
      cmd.numbers(), {6, "vx vy vz wx wy wz"}, report, out, [&](const double* v, const cli::Where& where) {
        const orient::Vec3<double> from(v[0], v[1], v[2]), to_dir(v[3], v[4], v[5]);
        if (from == orient::Vec3<double>(0.0)) throw cli::InputError("v is the zero vector: it has no direction");
        if (to_dir == orient::Vec3<double>(0.0)) throw cli::InputError("w is the zero vector: it has no direction");
        const orient::Between<double> b = orient::between(from, to_dir);
        if (b.antiparallel)
          report.warning(where, "v and w are antiparallel: the rotation is not unique; printed pi about v x e "
                                "(e the coordinate axis of v's smallest component)");
        const orient::AxisAngle<double>& aa = b.rotation;
        // The axis and angle as computed (canonical already), not a quaternion's round trip.
        if (to.kind == cli::RepKind::kAxisAngle) {
          const double line[4] = {aa.axis.x, aa.axis.y, aa.axis.z, angle(aa.angle)};
          out.line(line, 4);
        } else if (to.kind == cli::RepKind::kRotvec) {
          const orient::Vec3<double> r = aa.axis * angle(aa.angle);
          const double line[3] = {r.x, r.y, r.z};
          out.line(line, 3);
        } else {
          cli::write_answer(to, cli::Rotation(b.quat), degrees, where, report, out);
        }
      });
}

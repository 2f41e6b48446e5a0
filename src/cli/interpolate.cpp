// orientlab interpolate: the lecture's interpolation methods side by side (slides "Interpolating
// Rotations", "Quaternion Interpolations"): stdin lines "wA xA yA zA wB xB yB zB t".
#include <cstdio>
#include <algorithm>
#include <cctype>
#include <map>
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
    "orientlab interpolate --method slerp|nlerp|lerp|matrix-lerp|euler-lerp [--seq SEQ] [--no-shortest] "
    "[--to REP] [--degrees] [--precision N | --decimals N]";

const char* const kDetails =
    "Reads standard input: one line per interpolation, 'wA xA yA zA wB xB yB zB t' (quaternions of any\n"
    "non-zero norm, normalized first; t in [0, 1]); writes one line each.\n"
    "  slerp        spherical linear interpolation: the great arc, constant angular speed\n"
    "  nlerp        (1-t)A + tB normalized: the same path, speed faster in the middle\n"
    "  lerp         (1-t)A + tB raw, not normalized (4 numbers, w x y z; no --to)\n"
    "  matrix-lerp  (1-t)M_A + tM_B raw: 9 numbers row-major, not a rotation (the slide's \"NO!\"; no --to)\n"
    "  euler-lerp   lerp of the canonical Euler angles of --seq (default ZYX)\n"
    "slerp and nlerp take the shorter arc (flip B if A.B < 0) unless --no-shortest.\n\n"
    "Example:\n"
    "  echo '1 0 0 0  0.70710678118654757 0 0 0.70710678118654757  0.5' | orientlab interpolate --method slerp\n"
    "      0.92387953251128663 0 0 0.38268343236508973\n";

enum class Method { kSlerp, kNlerp, kLerp, kMatrixLerp, kEulerLerp };

}  // namespace

int run_interpolate(int argc, char** argv) {
  CLI::App app{"Interpolate between two rotations.", "orientlab interpolate"};
  std::string method_name;
  std::string seq_name = "ZYX", to_name = "quat";
  bool no_shortest = false, degrees = false;
  const std::map<std::string, Method> methods = {{"slerp", Method::kSlerp},
                                                 {"nlerp", Method::kNlerp},
                                                 {"lerp", Method::kLerp},
                                                 {"matrix-lerp", Method::kMatrixLerp},
                                                 {"euler-lerp", Method::kEulerLerp}};
  app.add_option("--method", method_name, "slerp, nlerp, lerp, matrix-lerp or euler-lerp")->required()->type_name("METHOD");
  app.add_option("--seq", seq_name, "Euler sequence for euler-lerp (default ZYX)")->type_name("SEQ");
  app.add_flag("--no-shortest", no_shortest, "slerp/nlerp: do not flip B to the shorter arc");
  app.add_option("--to", to_name, "representation of the output (default quat)")->type_name("REP");
  app.add_flag("--degrees", degrees, "output angles in degrees (for --to axis-angle, rotvec, euler-SEQ)");
  cli::NumberFormat format;
  cli::add_output_options(app, format);
  app.footer(std::string(kDetails) + "\n" + cli::kOutputHelp + "\n" + cli::kRepHelp);
  if (auto status = cli::parse_command_line(app, kSynopsis, argc, argv)) return *status;

  std::string lower = method_name;  // SLERP or slerp, as the slides write it
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  const auto found = methods.find(lower);
  if (found == methods.end())
    return cli::usage_error(app, kSynopsis,
                            "unknown method '" + method_name + "' for --method (slerp, nlerp, lerp, matrix-lerp or "
                            "euler-lerp)");
  const Method method = found->second;
  // lerp and matrix-lerp print raw numbers (not a rotation), which no REP can stand for.
  if ((method == Method::kLerp || method == Method::kMatrixLerp) && app.count("--to"))
    return cli::usage_error(app, kSynopsis,
                            "--to cannot be used with --method " + lower + ": its result is not a rotation, so it "
                            "is printed raw (" + (method == Method::kLerp ? "w x y z" : "9 numbers, row-major") + ")");
  const auto seq = orient::parse_euler_sequence(seq_name);
  if (!seq) return cli::usage_error(app, kSynopsis, "unknown Euler sequence '" + seq_name + "' for --seq");
  const auto to = cli::parse_rep(to_name);
  if (!to) return cli::usage_error(app, kSynopsis, "unknown REP '" + to_name + "' for --to");
  const bool shortest = !no_shortest;

  cli::OutBuffer out;
  out.set_format(format);
  const cli::Reporter report("orientlab interpolate", out);
  if (isatty(STDIN_FILENO))
    std::fputs("orientlab interpolate: reading 'wA xA yA zA wB xB yB zB t' lines from standard input; Ctrl-D ends\n",
               stderr);
  const cli::Rep quat_rep{cli::RepKind::kQuat, {}};
  const std::string seq_label = "euler-" + orient::to_string(*seq);
  return cli::for_each_record(
      {}, {9, "wA xA yA zA wB xB yB zB t"}, report, out, [&](const double* v, const cli::Where& where) {
        const double t = v[8];
        if (t < 0 || t > 1) throw cli::InputError("t = " + cli::format_number(t) + " is outside [0, 1]");
        const cli::Quat a = cli::read_rotation(quat_rep, v, {}).quat();
        const cli::Quat b = cli::read_rotation(quat_rep, v + 4, {}).quat();
        double result[9];
        cli::Quat q{};
        switch (method) {
          case Method::kLerp: {
            const cli::Quat raw = orient::lerp(a, b, t);
            result[0] = raw.w, result[1] = raw.x, result[2] = raw.y, result[3] = raw.z;
            out.line(result, 4);
            return;
          }
          case Method::kMatrixLerp: {
            const cli::Mat3 m = orient::matrix_lerp(orient::matrix_from_quat(a), orient::matrix_from_quat(b), t);
            for (int r = 0; r < 3; ++r)
              for (int c = 0; c < 3; ++c) result[3 * r + c] = m[c][r];
            out.line(result, 9);
            return;
          }
          case Method::kSlerp: q = orient::slerp(a, b, t, shortest); break;
          case Method::kNlerp: q = orient::nlerp(a, b, t, shortest); break;
          case Method::kEulerLerp: {
            const auto ea = orient::euler_from_quat(a, *seq);
            const auto eb = orient::euler_from_quat(b, *seq);
            if (ea.gimbal_lock) report.warning(where, "A: " + cli::gimbal_lock_warning(seq_label));
            if (eb.gimbal_lock) report.warning(where, "B: " + cli::gimbal_lock_warning(seq_label));
            const cli::Euler e = orient::euler_lerp(ea.euler, eb.euler, t);
            if (cli::write_rotation(*to, cli::Rotation(e), degrees, result))
              report.warning(where, cli::gimbal_lock_warning(cli::rep_name(*to)));
            out.line(result, cli::number_count(*to));
            return;
          }
        }
        if (cli::write_rotation(*to, cli::Rotation(q), degrees, result))
          report.warning(where, cli::gimbal_lock_warning(cli::rep_name(*to)));
        out.line(result, cli::number_count(*to));
      });
}

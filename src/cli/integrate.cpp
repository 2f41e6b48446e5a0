// orientlab integrate: N explicit first-order steps of a constant angular velocity from the identity,
// in one representation, against the exact exponential map (slide "Criteria for Orientation
// Formats": "How suitable for numeric integration?").
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "cli/number_io.hpp"
#include "sys/option_checks.hpp"
#include "cli/output_options.hpp"
#include "cli/rep_io.hpp"

namespace {

const std::string kSynopsis =
    "orientlab integrate --rep quat|matrix|euler-SEQ --omega WX WY WZ --dt DT --steps N [--frame world|body] "
    "[--renormalize] [--degrees] [--header] [--precision N | --decimals N]";

const char* const kDetails =
    "Starts at the identity and takes N explicit first-order (forward Euler) steps of the constant\n"
    "angular velocity omega (rad/s, or deg/s with --degrees):\n"
    "  quat       q <- q + dt/2 (0, omega) q     (world frame; body: q (0, omega))\n"
    "  matrix     R <- R + dt [omega]x R        (world frame; body: R [omega]x)\n"
    "  euler-SEQ  angles <- angles + dt E(angles)^-1 omega   (E: the Euler-rate matrix)\n"
    "--renormalize normalizes the quaternion / re-orthonormalizes the matrix after every step\n"
    "(Euler angles are always a rotation: nothing to renormalize).\n"
    "Prints one line: w x y z angle_error drift (--header: after a line naming the columns,\n"
    "'# w x y z angle_error drift')\n"
    "  w x y z      the final orientation as a unit quaternion, w >= 0\n"
    "  angle_error  the angle in radians between it and the exact exp(N dt omega)\n"
    "  drift        how far the raw state left the rotations: | |q| - 1 | for quat,\n"
    "               |R^T R - I|_F for matrix, 0 for Euler angles\n\n"
    "Example (a quarter turn about z in 100 steps, with and without renormalization):\n"
    "  orientlab integrate --rep quat --omega 0 0 90 --degrees --dt 0.01 --steps 100\n"
    "  orientlab integrate --rep quat --omega 0 0 90 --degrees --dt 0.01 --steps 100 --renormalize\n";

}  // namespace

int run_integrate(int argc, char** argv) {
  CLI::App app{"Integrate a constant angular velocity, step by step, in one representation.",
               "orientlab integrate"};
  std::string rep_name, dt_text, frame_name = "world";
  std::vector<std::string> omega_text;
  long long steps = 0;
  bool renormalize = false, degrees = false;
  app.add_option("--rep", rep_name, "quat, matrix or euler-SEQ (e.g. euler-ZYX)")->required()->type_name("REP");
  app.add_option("--omega", omega_text, "angular velocity WX WY WZ (rad/s; deg/s with --degrees)")
      ->required()
      ->expected(3)
      ->type_name("W");
  app.add_option("--dt", dt_text, "time step (s)")->required()->type_name("DT");
  app.add_option("--steps", steps, "number of steps N (>= 0)")
      ->required()
      ->check(sys::integer_in(0, std::numeric_limits<int>::max()));
  app.add_option("--frame", frame_name, "omega in the world (fixed) or body (moving) frame")
      ->check(CLI::IsMember({"world", "body"}));
  app.add_flag("--renormalize", renormalize, "normalize / re-orthonormalize after every step");
  app.add_flag("--degrees", degrees, "omega in degrees per second");
  bool header = false;
  app.add_flag("--header", header, "first print the line '# w x y z angle_error drift'");
  cli::NumberFormat format;
  cli::add_output_options(app, format);
  app.footer(std::string(kDetails) + "\n" + cli::kOutputHelp);
  if (auto status = cli::parse_command_line(app, kSynopsis, argc, argv)) return *status;

  const auto rep = cli::parse_rep(rep_name);
  if (!rep || (rep->kind != cli::RepKind::kQuat && rep->kind != cli::RepKind::kMatrix &&
               rep->kind != cli::RepKind::kEuler))
    return cli::usage_error(app, kSynopsis, "--rep must be quat, matrix or euler-SEQ, not '" + rep_name + "'");
  double omega[3] = {}, dt = 0;
  std::string error;
  for (int i = 0; i < 3; ++i)
    if (!cli::parse_option_number(omega_text[static_cast<std::size_t>(i)], omega[i], error, "--omega value"))
      return cli::usage_error(app, kSynopsis, error);
  if (!cli::parse_option_number(dt_text, dt, error, "--dt")) return cli::usage_error(app, kSynopsis, error);
  if (steps > std::numeric_limits<int>::max())
    return cli::usage_error(app, kSynopsis, "--steps is too large (at most " +
                                                std::to_string(std::numeric_limits<int>::max()) + ")");
  if (degrees)
    for (double& w : omega) w = cli::degrees_to_radians(w);

  orient::IntegrationSettings settings;
  settings.dt = dt;
  settings.steps = static_cast<int>(steps);
  settings.frame = frame_name == "body" ? orient::Frame::Body : orient::Frame::World;
  settings.renormalize = renormalize;
  const orient::Vec3<double> w(omega[0], omega[1], omega[2]);
  const auto omega_fn = orient::constant_omega(w);

  orient::IntegrationResult result;
  try {
    switch (rep->kind) {
      case cli::RepKind::kQuat: result = orient::integrate_quat(omega_fn, settings); break;
      case cli::RepKind::kMatrix: result = orient::integrate_matrix(omega_fn, settings); break;
      default:
        result = orient::integrate_euler(omega_fn, settings, cli::Euler{rep->seq, orient::Vec3<double>(0, 0, 0)});
    }
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "orientlab integrate: %s%s\n", e.what(),
                 rep->kind == cli::RepKind::kEuler && orient::is_proper_euler(rep->seq)
                     ? " (a proper Euler sequence starts at its singularity: the identity has a2 = 0)"
                     : "");
    return cli::kExitFailure;
  }
  const cli::Quat exact = orient::exact_rotation(w, settings.steps * dt);
  const cli::Quat q = orient::canonical(result.orientation);
  const double line[6] = {q.w, q.x, q.y, q.z, orient::angle_between(q, exact), result.drift};
  cli::OutBuffer out;
  out.set_format(format);
  if (header) out.text("# w x y z angle_error drift\n");
  out.line(line, 6);
  out.flush();
  if (out.failed()) {
    std::perror("writing standard output");
    return cli::kExitFailure;
  }
  return cli::kExitOk;
}

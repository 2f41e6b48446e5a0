// orientlab: sub-command dispatch only. Each sub-command lives in src/cli/ (or src/app/ for the window);
// the window, render and golden run inside the module orientlab-gl.so (src/gl_module), loaded when used.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <new>

#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "gl_module/loader.hpp"
#include "orientlab_version.h"

namespace {

// The table of sub-commands. Add one line per sub-command, nothing else here.
constexpr cli::Command kCommands[] = {
    {"help", "show this list", nullptr},
    {"convert", "convert rotations between representations (stdin → stdout)", run_convert},
    {"interpolate", "slerp, nlerp, lerp, matrix-lerp, euler-lerp between two rotations", run_interpolate},
    {"integrate", "integrate a constant angular velocity step by step, with its error", run_integrate},
    {"compare", "the lecture's comparison table of the four representations", run_compare},
    {"compose", "compose rotations: first r1, then r2, ... (q2 q1)", run_compose},
    {"rotate", "rotate vectors: v' = q v q^-1 = R v", run_rotate},
    {"inverse", "invert rotations", run_inverse},
    {"between", "the rotation taking direction v to direction w", run_between},
    {"mean", "the mean of rotations (chordal L2, Markley 2007)", run_mean},
    {"align", "the rotation taking vectors a onto b (Wahba's problem, SVD)", run_align},
    {"render", "render a scene offscreen to PNG (no display needed)", gl_module::run_render},
    {"golden", "golden-image regression: check or update against tests/golden", gl_module::run_golden},
    {"window", "the interactive demo (the default): drag the airplane, pick the representation", gl_module::run_window},
};

int print_usage(std::FILE* out) {
  std::fprintf(out,
               "orientlab — orientation representations, shown live and computed exactly\n\n"
               "usage: orientlab [SUB-COMMAND] [OPTIONS]   (each sub-command has --help; --version)\n\n");
  for (const cli::Command& c : kCommands) std::fprintf(out, "  %-12s %s\n", c.name, c.summary);
  return out == stdout ? cli::kExitOk : cli::kExitUsage;
}

const cli::Command* find_command(const char* name) {
  for (const cli::Command& c : kCommands)
    if (std::strcmp(c.name, name) == 0 && c.run) return &c;
  return nullptr;
}

// Output that never arrived is a failure that says why (`orientlab convert ... > /dev/full`, a closed stdout),
// not a silent exit status.
int checked_output(int status) {
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0;
  const int reason = errno;
  if (flushed && !std::ferror(stdout)) return status;
  std::fprintf(stderr, "orientlab: cannot write the output to standard output%s%s\n", reason != 0 ? ": " : "",
               reason != 0 ? std::strerror(reason) : "");
  return status == cli::kExitOk ? cli::kExitFailure : status;
}

int run(const cli::Command& c, int argc, char** argv) {
  try {
    return checked_output(c.run(argc, argv));
  } catch (const std::bad_alloc&) {  // never the bare "std::bad_alloc": inputs are bounded, so this is the machine
    std::fprintf(stderr, "orientlab: out of memory\n");
    return cli::kExitFailure;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    // No sub-command: the interactive demo once it exists ("window" in the table).
    if (const cli::Command* window = find_command("window")) return run(*window, argc, argv);
    return print_usage(stdout);
  }
  const char* name = argv[1];
  if (std::strcmp(name, "--version") == 0 || std::strcmp(name, "version") == 0) {
    std::printf("orientlab %s (commit %s)\n", ORIENTLAB_VERSION, ORIENTLAB_GIT_COMMIT);
    return cli::kExitOk;
  }
  if (std::strcmp(name, "--help") == 0 || std::strcmp(name, "-h") == 0 || std::strcmp(name, "help") == 0)
    return print_usage(stdout);
  if (const cli::Command* c = find_command(name)) return run(*c, argc - 1, argv + 1);
  // Options without a sub-command (e.g. `orientlab --scene F.json`) go to the window.
  if (name[0] == '-')
    if (const cli::Command* window = find_command("window")) return run(*window, argc, argv);
  std::fprintf(stderr, "orientlab: unknown sub-command '%s'\n\n", name);
  return print_usage(stderr);
}

// orientlab: sub-command dispatch only. Each sub-command lives in src/cli/ (or src/app/ for the window);
// the window, render and golden run inside the module orientlab-gl.so (src/gl_module), loaded when used.
#include <cstdio>
#include <cstring>

#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "gl_module/loader.hpp"

namespace {

// The table of sub-commands. Add one line per sub-command, nothing else here.
constexpr cli::Command kCommands[] = {
    {"help", "show this list", nullptr},
    {"convert", "convert rotations between representations (stdin → stdout)", run_convert},
    {"interpolate", "slerp, nlerp, lerp, matrix-lerp, euler-lerp between two rotations", run_interpolate},
    {"integrate", "integrate a constant angular velocity step by step, with its error", run_integrate},
    {"compare", "the lecture's comparison table of the four representations", run_compare},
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

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    // No sub-command: the interactive demo once it exists ("window" in the table).
    if (const cli::Command* window = find_command("window")) return window->run(argc, argv);
    return print_usage(stdout);
  }
  const char* name = argv[1];
  if (std::strcmp(name, "--version") == 0 || std::strcmp(name, "version") == 0) {
    std::printf("orientlab %s\n", ORIENTLAB_VERSION);
    return cli::kExitOk;
  }
  if (std::strcmp(name, "--help") == 0 || std::strcmp(name, "-h") == 0 || std::strcmp(name, "help") == 0)
    return print_usage(stdout);
  if (const cli::Command* c = find_command(name)) return c->run(argc - 1, argv + 1);
  // Options without a sub-command (e.g. `orientlab --scene F.json`) go to the window.
  if (name[0] == '-')
    if (const cli::Command* window = find_command("window")) return window->run(argc, argv);
  std::fprintf(stderr, "orientlab: unknown sub-command '%s'\n\n", name);
  return print_usage(stderr);
}

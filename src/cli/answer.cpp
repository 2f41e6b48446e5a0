#include "cli/answer.hpp"

#include <cstdio>
#include <unistd.h>

#include "cli/args.hpp"

namespace cli {

std::optional<Rep> rep_option(const CLI::App& app, const std::string& synopsis, const std::string& name,
                              const char* option, int& status) {
  std::optional<Rep> rep = parse_rep(name);
  if (!rep) status = usage_error(app, synopsis, "unknown REP '" + name + "' for " + option);
  return rep;
}

void write_answer(const Rep& to, const Rotation& rotation, bool degrees, const Where& where, const Reporter& report,
                  OutBuffer& out) {
  double result[9];
  if (write_rotation(to, rotation, degrees, result)) report.warning(where, gimbal_lock_warning(rep_name(to)));
  out.line(result, number_count(to));
}

void prompt_if_terminal(const std::vector<std::string>& numbers, const char* command, const std::string& what) {
  if (numbers.empty() && isatty(STDIN_FILENO))
    std::fprintf(stderr, "orientlab %s: reading %s from standard input, one per line; Ctrl-D ends\n", command,
                 what.c_str());
}

}  // namespace cli

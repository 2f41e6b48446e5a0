#include "cli/args.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <vector>

#include "cli/command.hpp"
#include "cli/number_io.hpp"

namespace cli {

namespace {

// "-.5" → "-0.5": same number, but CLI11 now sees a negative number, not an option.
std::string as_cli11_argument(std::string arg) {
  if (arg.size() >= 3 && arg[0] == '-' && arg[1] == '.' && arg[2] >= '0' && arg[2] <= '9') arg.insert(1, "0");
  return arg;
}

// "-inf", "-nan": CLI11 would call them unknown options. With a leading blank CLI11 takes them for
// values, and the number parser then says what they really are ("... is not finite").
bool is_negative_non_finite(const std::string& arg) {
  std::string lower = arg;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  return lower == "-inf" || lower == "-infinity" || lower == "-nan";
}

}  // namespace

int usage_error(const CLI::App& app, const std::string& synopsis, const std::string& message) {
  std::fprintf(stderr, "%s: %s\nusage: %s\nRun '%s --help' for details.\n", app.get_name().c_str(), message.c_str(),
               synopsis.c_str(), app.get_name().c_str());
  return kExitUsage;
}

std::optional<int> parse_command_line(CLI::App& app, const std::string& synopsis, int argc, char** argv) {
  std::vector<std::string> args;
  args.reserve(static_cast<std::size_t>(argc > 1 ? argc - 1 : 0));
  for (int i = argc - 1; i >= 1; --i) {  // CLI11 takes the arguments in reverse order
    args.push_back(is_negative_non_finite(argv[i]) ? std::string(" ") + argv[i] : as_cli11_argument(argv[i]));
  }
  try {
    app.parse(args);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    return usage_error(app, synopsis, e.what());
  }
  return std::nullopt;
}

bool parse_option_number(const std::string& text_in, double& out, std::string& error, const std::string& what) {
  std::string_view text = text_in;
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  if (const char* why = parse_number(text, out)) {
    error = what + " '" + std::string(text) + "' " + why;
    return false;
  }
  return true;
}

}  // namespace cli

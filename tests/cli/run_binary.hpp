#pragma once
// Runs build/orientlab as a user would: arguments, a text on stdin, stdout and stderr captured
// separately, the exit status returned. posix_spawn with files, no shell: no quoting surprises.
#include <string>
#include <string_view>
#include <vector>

namespace clitest {

struct RunResult {
  int status = -1;  // exit status, or -signal if killed by a signal
  std::string out;
  std::string err;
};

// args exclude the program itself: run({"convert", "--from", "quat", ...}, "1 0 0 0\n").
RunResult run(const std::vector<std::string>& args, std::string_view stdin_text = {});

// The whitespace-separated numbers of every line of `text`.
std::vector<std::vector<double>> parse_lines(const std::string& text);
std::vector<std::string> split_lines(const std::string& text);
std::vector<std::string> split_words(const std::string& text);
// x with 17 significant digits, as the calculator prints it.
std::string format17(double x);

}  // namespace clitest

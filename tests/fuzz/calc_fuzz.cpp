// The calculator in-process: the input's first line is a command line (`convert --from quat --to
// matrix`, `interpolate …`, `integrate …`), the rest is its standard input. Whatever the bytes, a
// sub-command returns an exit status — 0, 1 or 2 (cli/command.hpp) — and neither crashes nor throws.
#include <sys/mman.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "cli/commands.hpp"
#include "fuzz_check.hpp"

namespace {

int g_stdin = -1;  // a memory file standing in for standard input

void set_stdin(std::string_view text) {
  if (ftruncate(g_stdin, 0) != 0 || pwrite(g_stdin, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()))
    fuzz::fail("cannot write the memory file");
  if (lseek(g_stdin, 0, SEEK_SET) != 0) fuzz::fail("cannot rewind the memory file");
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  g_stdin = memfd_create("orientlab-fuzz-stdin", 0);
  const int null = open("/dev/null", O_WRONLY);
  if (g_stdin < 0 || null < 0 || dup2(g_stdin, STDIN_FILENO) < 0 || dup2(null, STDOUT_FILENO) < 0)
    fuzz::fail("cannot set up standard input and output");
  close(null);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const std::size_t eol = all.find('\n');
  const std::string_view line = all.substr(0, eol);
  std::vector<std::string> words;
  for (std::size_t i = 0; i < line.size();) {
    const std::size_t end = std::min(line.find(' ', i), line.size());
    if (end > i) words.emplace_back(line.substr(i, end - i));
    i = end + 1;
  }
  if (words.empty()) return 0;
  int (*run)(int, char**) = nullptr;
  if (words[0] == "convert") run = run_convert;
  else if (words[0] == "interpolate") run = run_interpolate;
  else if (words[0] == "integrate") run = run_integrate;
  else return 0;
  set_stdin(eol == std::string_view::npos ? std::string_view() : all.substr(eol + 1));
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const int status = run(static_cast<int>(words.size()), argv.data());
  fuzz::check(status == 0 || status == 1 || status == 2, "exit status " + std::to_string(status));
  return 0;
}

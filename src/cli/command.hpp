#pragma once
// A sub-command of the one `orientlab` binary. main.cpp holds the table of them.
namespace cli {

struct Command {
  const char* name;     // what the user types: `orientlab NAME ...`
  const char* summary;  // one line for `orientlab --help`
  int (*run)(int argc, char** argv);  // argv[0] is the sub-command's name; returns the exit status
};

// Exit statuses shared by every sub-command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  // the operation ran and found a failure (e.g. a golden mismatch)
inline constexpr int kExitUsage = 2;    // bad input: usage error, invalid line, invalid file

}  // namespace cli

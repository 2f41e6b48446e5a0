#pragma once
// The calculator's input loop, shared by `convert` and `interpolate`: one record of numbers from the
// command line, or one per stdin line (blank and '#' lines skipped), each handed to a handler that
// writes its answer; the first bad record stops everything with a message naming its line, exit 2,
// after every answer before it has been written.
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "cli/number_io.hpp"

namespace cli {

// A record the handler cannot use: the message says why (the caller adds where).
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Where a record came from: stdin line N (1-based), or the command line (0).
struct Where {
  std::size_t line = 0;
  std::string str() const { return line ? "line " + std::to_string(line) : "command line"; }
};

// Messages on stderr, "orientlab convert: line 7: reason", after flushing stdout so that on a
// terminal they appear right after the last good answer.
class Reporter {
 public:
  Reporter(std::string command, OutBuffer& out) : command_(std::move(command)), out_(out) {}
  void warning(const Where& where, const std::string& message) const;
  void warning(const std::string& message) const;  // about the whole input, no one line
  int error(const std::string& message) const;     // likewise; returns kExitUsage
  int error(const Where& where, const std::string& message) const;  // returns kExitUsage

 private:
  std::string command_;
  OutBuffer& out_;
};

struct RecordFormat {
  std::size_t count;       // numbers per record (the least, when repeat > 0)
  std::string layout;      // what they are, for the message when the count is wrong: "w x y z"
  std::size_t repeat = 0;  // > 0: count + k·repeat numbers are accepted too, k ≥ 0 (up to Fields::kMax)
};

// values[0..format.count) of one record; throws InputError or std::invalid_argument
// (orient::InvalidRotation) for a record it cannot use.
using RecordHandler = std::function<void(const double* values, const Where& where)>;

// The same for records of varying length (RecordFormat::repeat): also told how many numbers.
using VariableRecordHandler = std::function<void(const double* values, std::size_t count, const Where& where)>;

// Runs the handler on `positionals` joined as one record if there are any, else on every data
// line of standard input. Returns the exit status.
int for_each_record(const std::vector<std::string>& positionals, const RecordFormat& format,
                    const Reporter& report, OutBuffer& out, const RecordHandler& handle);
int for_each_variable_record(const std::vector<std::string>& positionals, const RecordFormat& format,
                             const Reporter& report, OutBuffer& out, const VariableRecordHandler& handle);

}  // namespace cli

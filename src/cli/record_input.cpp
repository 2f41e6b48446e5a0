#include "cli/record_input.hpp"

#include <cstdio>
#include <system_error>
#include <unistd.h>

#include "cli/command.hpp"
#include "cli/line_input.hpp"

namespace cli {

void Reporter::warning(const Where& where, const std::string& message) const {
  out_.flush();
  std::fprintf(stderr, "%s: %s: warning: %s\n", command_.c_str(), where.str().c_str(), message.c_str());
}

void Reporter::warning(const std::string& message) const {
  out_.flush();
  std::fprintf(stderr, "%s: warning: %s\n", command_.c_str(), message.c_str());
}

int Reporter::error(const std::string& message) const {
  out_.flush();
  std::fprintf(stderr, "%s: %s\n", command_.c_str(), message.c_str());
  return kExitUsage;
}

int Reporter::error(const Where& where, const std::string& message) const {
  out_.flush();
  std::fprintf(stderr, "%s: %s: %s\n", command_.c_str(), where.str().c_str(), message.c_str());
  return kExitUsage;
}

namespace {

// Whether a record of `count` numbers fits `format` (asked once per line, so no text is built).
bool count_fits(const RecordFormat& format, std::size_t count) {
  if (format.repeat == 0) return count == format.count;
  return count <= Fields::kMax && count >= format.count && (count - format.count) % format.repeat == 0;
}

// Why a record of `count` numbers does not fit `format`, or empty.
std::string count_error(const RecordFormat& format, std::size_t count) {
  if (count_fits(format, count)) return {};
  const std::string got = ", got " + std::to_string(count);
  if (format.repeat == 0)
    return "expected " + std::to_string(format.count) + " numbers (" + format.layout + ")" + got;
  if (count > Fields::kMax)
    return "too many numbers on one line (at most " + std::to_string(Fields::kMax) + ")" + got;
  return "expected " + std::to_string(format.count) + ", " + std::to_string(format.count + format.repeat) + ", " +
         std::to_string(format.count + 2 * format.repeat) + ", ... numbers (" + format.layout + ")" + got;
}

// Parses one record and runs the handler on it; an error message, or empty.
std::string handle_record(std::string_view text, const RecordFormat& format, const Where& where,
                          const VariableRecordHandler& handle, Fields& fields) {
  parse_fields(text, fields);
  if (!fields.error.empty()) return fields.error;
  if (!count_fits(format, fields.count)) return count_error(format, fields.count);
  try {
    handle(fields.values, fields.count, where);
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::invalid_argument& e) {  // orient::InvalidRotation
    return e.what();
  }
  return {};
}

}  // namespace

int for_each_record(const std::vector<std::string>& positionals, const RecordFormat& format,
                    const Reporter& report, OutBuffer& out, const RecordHandler& handle) {
  return for_each_variable_record(positionals, format, report, out,
                                  [&handle](const double* values, std::size_t, const Where& where) {
                                    handle(values, where);
                                  });
}

int for_each_variable_record(const std::vector<std::string>& positionals, const RecordFormat& format,
                             const Reporter& report, OutBuffer& out, const VariableRecordHandler& handle) {
  Fields fields;
  if (!positionals.empty()) {
    std::string joined;
    for (const std::string& p : positionals) joined.append(p).push_back(' ');
    const Where where{0};
    if (std::string error = handle_record(joined, format, where, handle, fields); !error.empty())
      return report.error(where, error);
    out.flush();
    return out.failed() ? kExitFailure : kExitOk;
  }
  LineReader reader(STDIN_FILENO);
  reader.on_before_read([&out] { out.flush(); });  // about to wait for input: show what we have
  std::string_view line;
  try {
    while (reader.next(line)) {
      if (is_blank_or_comment(line)) continue;
      const Where where{reader.line_number()};
      if (std::string error = handle_record(line, format, where, handle, fields); !error.empty())
        return report.error(where, error);
    }
  } catch (const std::system_error& e) {
    return report.error(Where{reader.line_number() + 1}, e.what());
  }
  out.flush();
  return out.failed() ? kExitFailure : kExitOk;  // the buffer has said why
}

}  // namespace cli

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

int Reporter::error(const Where& where, const std::string& message) const {
  out_.flush();
  std::fprintf(stderr, "%s: %s: %s\n", command_.c_str(), where.str().c_str(), message.c_str());
  return kExitUsage;
}

namespace {

// Parses one record and runs the handler on it; an error message, or empty.
std::string handle_record(std::string_view text, const RecordFormat& format, const Where& where,
                          const RecordHandler& handle, Fields& fields) {
  parse_fields(text, fields);
  if (!fields.error.empty()) return fields.error;
  if (fields.count != format.count)
    return "expected " + std::to_string(format.count) + " numbers (" + format.layout + "), got " +
           std::to_string(fields.count);
  try {
    handle(fields.values, where);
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

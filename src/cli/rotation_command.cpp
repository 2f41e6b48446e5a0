#include "cli/rotation_command.hpp"

#include "cli/answer.hpp"
#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cli/output_options.hpp"

namespace cli {

RotationCommand::RotationCommand(const RotationCommandSpec& spec)
    : spec_(spec),
      app_(spec.summary, std::string("orientlab ") + spec.name),
      to_name_(spec.default_to ? spec.default_to : ""),
      report_(std::string("orientlab ") + spec.name, out_) {
  if (spec.has_from)
    app_.add_option("--from", from_name_, "representation of the inputs (see REP below)")->required()->type_name("REP");
  if (spec.has_to) {
    const std::string to_help = spec.default_to ? std::string("representation of the output (default ") + spec.default_to + ")"
                                                : std::string("representation of the output (default: --from)");
    app_.add_option("--to", to_name_, to_help)->type_name("REP");
  }
  app_.add_flag("--degrees", read_.degrees, spec.degrees_help);
  if (spec.has_from)
    app_.add_flag("--orthonormalize", read_.orthonormalize, "matrix input: take the nearest rotation (polar factor)");
  add_output_options(app_, format_);
  app_.add_option("NUMBERS", numbers_, spec.numbers_help)->type_name("NUMBER");
  app_.footer(std::string(spec.details) + "\n" + kOutputHelp + "\n" + kRepHelp);
}

std::optional<int> RotationCommand::parse(int argc, char** argv) {
  if (auto status = parse_command_line(app_, spec_.synopsis, argc, argv)) return status;
  int status = 0;
  if (spec_.has_from) {
    from_ = rep_option(app_, spec_.synopsis, from_name_, "--from", status);
    if (!from_) return status;
  }
  if (spec_.has_to) {
    to_ = to_name_.empty() ? from_ : rep_option(app_, spec_.synopsis, to_name_, "--to", status);
    if (!to_) return status;
  }
  out_.set_format(format_);
  return std::nullopt;
}

void RotationCommand::prompt(const std::string& what) const { prompt_if_terminal(numbers_, spec_.name, what); }

int RotationCommand::finish() {
  out_.flush();
  return out_.failed() ? kExitFailure : kExitOk;
}

}  // namespace cli

#include "cli/command.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <system_error>
#include <utility>

namespace mcsp::cli {
namespace {

// The help as mcsp's programs always printed it: the usage lines first, then what the program
// does, the arguments, and the notes (CLI11 puts the description above the usage).
class Formatter : public CLI::Formatter {
 public:
  explicit Formatter(std::string synopsis) : synopsis_(std::move(synopsis)) { column_width(30); }

  std::string make_usage(const CLI::App*, std::string) const override {
    return "usage: " + synopsis_ + "\n";
  }

  std::string make_help(const CLI::App* app, std::string name,
                        CLI::AppFormatMode mode) const override {
    std::stringstream out;
    out << make_usage(app, name);
    const std::string description = make_description(app);
    if (!description.empty()) out << description;
    out << make_positionals(app) << make_groups(app, mode);
    const std::string footer = make_footer(app);
    if (!footer.empty()) out << "\n" << footer;
    return out.str();
  }

 private:
  std::string synopsis_;
};

// A number for a message: whole numbers without a fraction or exponent (864000, not 864000.0
// or 8.64e+05).
std::string Number(double v) {
  char buf[64];
  if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
  } else {
    std::snprintf(buf, sizeof buf, "%g", v);
  }
  return buf;
}

// CLI11's "--out: 1 required PLAN missing" (ArgumentMismatch) as "--out needs a value"; other
// messages of CLI11 (a required option, a flag given a value) are clear as they are.
std::string Reword(const CLI::ParseError& e) {
  const std::string what = e.what();
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) != nullptr) {
    const size_t colon = what.find(": ");
    const std::string missing = " missing";
    if (colon != std::string::npos && what.find(" required ", colon) != std::string::npos &&
        what.size() > missing.size() &&
        what.compare(what.size() - missing.size(), missing.size(), missing) == 0)
      return what.substr(0, colon) + " needs a value";
  }
  return what;
}

}  // namespace

Command::Command(std::string program, std::string synopsis, std::string description)
    : program_(std::move(program)), app_(std::move(description), program_) {
  app_.formatter(std::make_shared<Formatter>(std::move(synopsis)));
  app_.set_help_flag("-h,--help", "print this help and exit");
  app_.set_version_flag("--version", program_ + " " + MCSP_VERSION,
                        "print \"" + program_ + " <version>\" and exit");
  // A flag given twice: the last one counts, as the hand-written parsers had it (a wrapper
  // script may append an override to a fixed command line).
  app_.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

std::optional<int> Command::Parse(int argc, const char* const* argv) {
  try {
    app_.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {
      app_.exit(e);  // --help or --version, on stdout
      return 0;
    }
    // An argument CLI11 did not take: an unknown option, or one positional too many.
    const std::vector<std::string> extras = app_.remaining();
    if (!extras.empty()) {
      const std::string& first = extras.front();
      return Refuse(first.size() > 1 && first[0] == '-' ? "unknown option " + first
                                                        : "unexpected argument '" + first + "'");
    }
    return Refuse(Reword(e));
  }
}

int Command::Refuse(const std::string& what) const {
  std::cerr << program_ << ": " << what << "\n"
            << "Try '" << program_ << " --help' for more information.\n";
  return kBadInput;
}

RealRange PositiveSeconds(double max) { return {0.0, max, true, false, "seconds"}; }
RealRange NonNegativeSeconds(double max) { return {0.0, max, false, false, "seconds"}; }

double ParseReal(const std::string& flag, const std::string& text, const RealRange& range) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  const bool in_range = (range.min_excluded ? v > range.min : v >= range.min) &&
                        (range.max_excluded ? v < range.max : v <= range.max);
  // from_chars reads "inf" and "nan" too; the range, being finite, refuses them.
  if (text.empty() || ec != std::errc() || ptr != end || !in_range) {
    throw CLI::ValidationError(flag + " wants " + range.what + " in " +
                               (range.min_excluded ? "(" : "[") + Number(range.min) + ", " +
                               Number(range.max) + (range.max_excluded ? ")" : "]") + ", got '" +
                               text + "'");
  }
  return v;
}

long ParseInteger(const std::string& flag, const std::string& text, long min, long max,
                  const std::string& what) {
  long v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end || v < min || v > max) {
    throw CLI::ValidationError(flag + " wants " + what + " in " + std::to_string(min) + ".." +
                               std::to_string(max) + ", got '" + text + "'");
  }
  return v;
}

CLI::Option* AddReal(CLI::App& app, const std::string& flag, double* out, const RealRange& range,
                     const std::string& help) {
  // The value is taken as text and checked here: CLI11's own conversion reads "" as 0.
  return app.add_option_function<std::string>(
      flag, [flag, out, range](const std::string& text) { *out = ParseReal(flag, text, range); },
      help);
}

CLI::Option* AddInteger(CLI::App& app, const std::string& flag, int* out, int min, int max,
                        const std::string& help, const std::string& what) {
  return app.add_option_function<std::string>(
      flag,
      [flag, out, min, max, what](const std::string& text) {
        *out = static_cast<int>(ParseInteger(flag, text, min, max, what));
      },
      help);
}

}  // namespace mcsp::cli

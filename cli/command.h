// What every mcsp program's command line does alike, on CLI11: -h/--help prints the usage on
// stdout and exits 0; --version prints "<program> <version>" and exits 0; a bad or missing
// argument prints one line naming the flag and what is wrong, and a hint to --help, on stderr
// and exits 2 — bad input, as everywhere in mcsp (CLI11's own exit codes are not used, so that
// scripts and systemd's RestartPreventExitStatus=2 see one code for every such mistake). Nothing
// here exits the process: Parse returns the status and the program's main returns it.
//
// Numbers are read from the text given, whole and within their range, so "", "5x", "inf" or
// "nan" is refused with the flag named instead of being read as 0 or as no limit.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace mcsp::cli {

// The exit status for bad input: arguments, files, environment.
inline constexpr int kBadInput = 2;

class Command {
 public:
  // program: the name the user types; synopsis: the usage lines, the first after "usage: ",
  // each further one (another form, or a continuation) as it is to be printed; description:
  // what the program does, under the synopsis. Declares -h/--help and --version.
  Command(std::string program, std::string synopsis, std::string description);

  // Options and positionals are declared on the app; app().footer(...) adds text at the end of
  // the help (notes, exit statuses).
  CLI::App& app() { return app_; }
  const std::string& program() const { return program_; }

  // Parses the command line. Empty: run on. 0: --help or --version was printed. kBadInput: a bad
  // or missing argument, reported as Refuse does. An unknown option is the one named when there
  // are several faults, as it is the likeliest cause of the others (a misspelt flag leaves its
  // value as a stray positional).
  std::optional<int> Parse(int argc, const char* const* argv);

  // Reports a bad argument found after Parse ("--end is before --start"): "<program>: <what>"
  // and the hint to --help on stderr. Returns kBadInput, for `return command.Refuse(...)`.
  int Refuse(const std::string& what) const;

 private:
  std::string program_;
  CLI::App app_;
};

// A bounded range of real numbers; an end is excluded when its flag says so. `what` names the
// unit in messages: "--time-limit wants seconds in (0, 864000], got 'inf'".
struct RealRange {
  double min = 0.0;
  double max = 0.0;
  bool min_excluded = false;
  bool max_excluded = false;
  std::string what = "a number";
};
// Seconds in (0, max] and [0, max]: a time limit or timeout, and a wait or offset that may be
// none. The upper bound is part of the check: "inf" or "1e308" would be no limit said by
// accident, and overflows a deadline.
RealRange PositiveSeconds(double max);
RealRange NonNegativeSeconds(double max);

// An option holding one real number in `range` (refused otherwise, with the flag named); the
// value is stored in *out after the check, so *out keeps its default unless the flag is given.
// Given twice, the last one counts.
CLI::Option* AddReal(CLI::App& app, const std::string& flag, double* out, const RealRange& range,
                     const std::string& help);

// An option holding one whole number in min..max: "--workers wants a number in 0..64, got 'x'";
// `what` replaces "a number".
CLI::Option* AddInteger(CLI::App& app, const std::string& flag, int* out, int min, int max,
                        const std::string& help, const std::string& what = "a number");

// The same checks on a text already in hand (a positional, or a value a program splits). They
// throw CLI::ValidationError with the message above; Parse reports it.
double ParseReal(const std::string& flag, const std::string& text, const RealRange& range);
long ParseInteger(const std::string& flag, const std::string& text, long min, long max,
                  const std::string& what = "a number");

}  // namespace mcsp::cli

// cli/command.h and cli/dds_options.h without a process: what Parse returns and prints, and
// which numbers and tags the checked options take.
#include "cli/command.h"

#include <gtest/gtest.h>

#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/dds_options.h"

namespace mcsp::cli {
namespace {

// Runs Parse on args (after the program name) with stdout and stderr captured.
struct Outcome {
  std::optional<int> exit;
  std::string out, err;
};

Outcome ParseCaptured(Command* cmd, std::vector<std::string> args) {
  args.insert(args.begin(), cmd->program());
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  std::streambuf* old_out = std::cout.rdbuf(out.rdbuf());
  std::streambuf* old_err = std::cerr.rdbuf(err.rdbuf());
  Outcome o;
  o.exit = cmd->Parse(static_cast<int>(argv.size()), argv.data());
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  o.out = out.str();
  o.err = err.str();
  return o;
}

struct Values {
  double seconds = 7.0;
  int count = 3;
  uint32_t domain = 0;
  std::string tag = "before";
  std::string file;
};

// A command with one option of each kind and a required positional.
struct Fixture {
  Command cmd{"mcsp-test", "mcsp-test FILE [--wait S] [--count N]", "  A test."};
  Values v;
  Fixture() {
    cmd.app().add_option("FILE", v.file, "a file")->required();
    AddReal(cmd.app(), "--wait", &v.seconds, PositiveSeconds(100), "seconds");
    AddInteger(cmd.app(), "--count", &v.count, 0, 64, "a count");
    AddDomain(cmd.app(), &v.domain);
    AddTag(cmd.app(), &v.tag);
  }
};

TEST(Command, HelpAndVersionPrintOnStdoutAndExitZero) {
  Fixture f;
  const Outcome help = ParseCaptured(&f.cmd, {"--help"});
  ASSERT_TRUE(help.exit);
  EXPECT_EQ(*help.exit, 0);
  EXPECT_EQ(help.out.rfind("usage: mcsp-test FILE [--wait S] [--count N]\n  A test.\n", 0), 0u)
      << help.out;
  EXPECT_NE(help.out.find("--version"), std::string::npos) << help.out;
  EXPECT_EQ(help.err, "");
  // Help comes before the missing FILE is noticed.
  EXPECT_EQ(ParseCaptured(&f.cmd, {"-h"}).exit, 0);

  Fixture g;
  const Outcome version = ParseCaptured(&g.cmd, {"--version"});
  EXPECT_EQ(version.exit, 0);
  EXPECT_EQ(version.out, std::string("mcsp-test ") + MCSP_VERSION + "\n");
}

TEST(Command, GoodArgumentsRunOn) {
  Fixture f;
  const Outcome o = ParseCaptured(
      &f.cmd, {"plan.pb", "--wait", "2.5", "--count=0", "--domain", "232", "--tag", "a.b_c-1"});
  EXPECT_FALSE(o.exit) << o.err;
  EXPECT_EQ(f.v.file, "plan.pb");
  EXPECT_EQ(f.v.seconds, 2.5);
  EXPECT_EQ(f.v.count, 0);
  EXPECT_EQ(f.v.domain, 232u);
  EXPECT_EQ(f.v.tag, "a.b_c-1");
}

TEST(Command, DefaultsStayWhenNotGivenAndTheLastOneCounts) {
  Fixture f;
  EXPECT_FALSE(ParseCaptured(&f.cmd, {"x", "--count", "1", "--count", "2"}).exit);
  EXPECT_EQ(f.v.count, 2);
  EXPECT_EQ(f.v.seconds, 7.0);
  EXPECT_EQ(f.v.tag, "before");
}

// The first line of the refusal, and that there is a hint after it.
std::string Refusal(const std::vector<std::string>& args) {
  Fixture f;
  const Outcome o = ParseCaptured(&f.cmd, args);
  EXPECT_EQ(o.exit, kBadInput);
  EXPECT_EQ(o.out, "");
  const size_t eol = o.err.find('\n');
  EXPECT_EQ(o.err.substr(eol + 1), "Try 'mcsp-test --help' for more information.\n");
  return o.err.substr(0, eol);
}

TEST(Command, BadNumbersAreRefusedWithTheFlagNamed) {
  for (const char* bad : {"", "0", "-1", "100.5", "inf", "nan", "1e309", "5x", " 5", "0x10"})
    EXPECT_EQ(Refusal({"x", "--wait", bad}),
              std::string("mcsp-test: --wait wants seconds in (0, 100], got '") + bad + "'");
  for (const char* bad : {"", "-1", "65", "1.0", "x", "99999999999999999999"})
    EXPECT_EQ(Refusal({"x", "--count", bad}),
              std::string("mcsp-test: --count wants a number in 0..64, got '") + bad + "'");
  // "" was once read as domain 0 (strtol of an empty string).
  EXPECT_EQ(Refusal({"x", "--domain", ""}),
            "mcsp-test: --domain wants a domain id in 0..232, got ''");
  EXPECT_EQ(Refusal({"x", "--domain", "233"}),
            "mcsp-test: --domain wants a domain id in 0..232, got '233'");
}

TEST(Command, BadTagsGetTheTagChecksReason) {
  EXPECT_EQ(Refusal({"x", "--tag", "a<b"}).rfind("mcsp-test: --tag: a tag may hold only", 0), 0u);
  EXPECT_EQ(Refusal({"x", "--tag", std::string(129, 't')}),
            "mcsp-test: --tag: a tag of 129 characters; at most 128 are accepted");
  Fixture f;
  EXPECT_FALSE(ParseCaptured(&f.cmd, {"x", "--tag", ""}).exit) << "empty: no tag";
  EXPECT_EQ(f.v.tag, "");
}

TEST(Command, UnknownMissingAndStrayArguments) {
  EXPECT_EQ(Refusal({"x", "--bogus"}), "mcsp-test: unknown option --bogus");
  // The unknown option is named even though FILE is missing too (its value took FILE's place).
  EXPECT_EQ(Refusal({"--bogus", "3"}), "mcsp-test: unknown option --bogus");
  EXPECT_EQ(Refusal({"x", "--wait"}), "mcsp-test: --wait needs a value");
  EXPECT_EQ(Refusal({}), "mcsp-test: FILE is required");
  EXPECT_EQ(Refusal({"x", "y"}), "mcsp-test: unexpected argument 'y'");
}

TEST(Command, RefuseReportsLikeParse) {
  Fixture f;
  std::ostringstream err;
  std::streambuf* old_err = std::cerr.rdbuf(err.rdbuf());
  const int rc = f.cmd.Refuse("--end is before --start");
  std::cerr.rdbuf(old_err);
  EXPECT_EQ(rc, kBadInput);
  EXPECT_EQ(err.str(),
            "mcsp-test: --end is before --start\nTry 'mcsp-test --help' for more information.\n");
}

TEST(Numbers, RangesWithExcludedEnds) {
  const RealRange degrees{0.0, 90.0, false, true, "degrees"};
  EXPECT_EQ(ParseReal("--up-angle", "0", degrees), 0.0);
  EXPECT_EQ(ParseReal("--up-angle", "89.5", degrees), 89.5);
  EXPECT_THROW(ParseReal("--up-angle", "90", degrees), CLI::ValidationError);
  EXPECT_EQ(ParseReal("--wait", "0", NonNegativeSeconds(10)), 0.0);
  EXPECT_THROW(ParseReal("--wait", "0", PositiveSeconds(10)), CLI::ValidationError);
  EXPECT_EQ(ParseInteger("--n", "-3", -5, 5), -3);
  try {
    ParseReal("--rate", "0", {0.0, 1e6, true, false, "a rate"});
    FAIL() << "0 accepted";
  } catch (const CLI::ValidationError& e) {
    EXPECT_STREQ(e.what(), "--rate wants a rate in (0, 1000000], got '0'");
  }
}

}  // namespace
}  // namespace mcsp::cli

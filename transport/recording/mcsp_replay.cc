// mcsp-replay: publishes a recording made by mcsp-record into a DDS domain, or describes it.
//   mcsp-replay FILE.mcap [--domain D] [--tag T] [--rate R] [--start S] [--end S]
//               [--topics GLOB...] [--wait-for-readers S] [--min-readers N] [--force]
//   mcsp-replay --info FILE.mcap [--samples]
// Without --domain and --tag the samples go to the recorded domain under the tag
// "<recorded tag>-replay", never into the run that was recorded; into a domain and tag where a
// fleet is live (a coordinator or worker writes there) only with --force.
// Exit codes: 0 done, 1 samples were refused, 2 bad arguments or a bad file, 3 DDS failure.
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "transport/dds_configuration.h"
#include "transport/mcap/bytes.h"
#include "transport/mcap/recording_file.h"
#include "transport/mcap/recording_info.h"
#include "transport/process_lifetime.h"
#include "transport/recording/command_line.h"
#include "transport/recording/replayer.h"

namespace {

const char* kUsage =
    "usage: mcsp-replay FILE.mcap [--domain D] [--tag T] [--rate R] [--start S] [--end S]\n"
    "                   [--topics GLOB...] [--wait-for-readers S] [--min-readers N] [--force]\n"
    "  --force   publish even where a fleet is live (its workers would solve again)\n"
    "       mcsp-replay --info FILE.mcap [--samples]\n";

int Usage(const std::string& why) {
  std::cerr << "mcsp-replay: " << why << "\n" << kUsage;
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  mcsp::transport::ReplayOptions options;
  bool info = false, samples = false;
  std::vector<std::string> args(argv + 1, argv + argc);
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto number = [&](double* out) {
      return i + 1 < args.size() && mcsp::transport::ParseNonNegative(args[++i], out);
    };
    double x = 0;
    if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--info") {
      info = true;
    } else if (a == "--force") {
      options.force = true;
    } else if (a == "--samples") {
      samples = true;
    } else if (a == "--domain") {
      if (!number(&x) || x != static_cast<uint32_t>(x)) return Usage("--domain needs a domain id");
      options.domain.domain_id = static_cast<uint32_t>(x);
      options.domain_given = true;
    } else if (a == "--tag") {
      if (i + 1 >= args.size()) return Usage("--tag needs a tag");
      options.domain.tag = args[++i];
      options.tag_given = true;
    } else if (a == "--rate") {
      if (!number(&options.rate) || options.rate <= 0) return Usage("--rate needs a number > 0");
    } else if (a == "--start") {
      if (!number(&options.start_s)) return Usage("--start needs seconds");
    } else if (a == "--end") {
      if (!number(&options.end_s)) return Usage("--end needs seconds");
    } else if (a == "--min-readers") {
      if (!number(&x) || x < 1 || x != static_cast<int>(x))
        return Usage("--min-readers needs a count of at least 1");
      options.min_readers = static_cast<int>(x);
    } else if (a == "--wait-for-readers") {
      if (!number(&options.wait_for_readers_s)) return Usage("--wait-for-readers needs seconds");
    } else if (a == "--topics") {
      options.topic_globs = mcsp::transport::TakeValues(args, &i);
      if (options.topic_globs.empty()) return Usage("--topics needs at least one pattern");
    } else if (a.rfind("-", 0) == 0) {
      return Usage("unknown option '" + a + "'");
    } else if (options.input.empty()) {
      options.input = a;
    } else {
      return Usage("one recording at a time ('" + a + "')");
    }
  }
  if (options.input.empty()) return Usage("which recording?");
  if (options.end_s < options.start_s) return Usage("--end is before --start");

  if (info) {
    try {
      const mcsp::mcap::Recording rec = mcsp::mcap::LoadRecording(options.input);
      mcsp::mcap::PrintRecordingInfo(rec, std::cout);
      if (samples) mcsp::mcap::PrintSamples(rec, std::cout);
      return 0;
    } catch (const mcsp::mcap::McapError& e) {
      std::cerr << "mcsp-replay: " << e.what() << "\n";
      return 2;
    }
  }

  if (const mcsp::transport::ConfigurationCheck check =
          mcsp::transport::CheckDomain(options.domain);
      !check.accepted())
    return Usage(check.message);
  const std::atomic<bool>* stop = mcsp::transport::InstallStopSignals({10});
  try {
    mcsp::transport::Replayer replayer(options, std::cerr);
    const auto totals = replayer.Run(stop);
    return totals.refused > 0 ? 1 : 0;
  } catch (const mcsp::mcap::McapError& e) {
    std::cerr << "mcsp-replay: " << e.what() << "\n";
    return 2;
  } catch (const mcsp::transport::TransportError& e) {
    std::cerr << "mcsp-replay: DDS: " << e.what() << "\n";
    return 3;
  } catch (const std::runtime_error& e) {
    std::cerr << "mcsp-replay: " << e.what() << "\n";
    return 2;
  }
}

// mcsp-replay: publishes a recording made by mcsp-record into a DDS domain, or describes it.
//   mcsp-replay FILE.mcap [--domain D] [--tag T] [--rate R] [--start S] [--end S]
//               [--topics GLOB...] [--wait-for-readers S] [--min-readers N] [--force]
//   mcsp-replay --info FILE.mcap [--samples]
// Without --domain and --tag the samples go to the recorded domain under the tag
// "<recorded tag>-replay", never into the run that was recorded; into a domain and tag where a
// fleet is live (a coordinator or worker writes there) only with --force.
// Exit codes: 0 done, 1 samples were refused, 2 bad arguments or a bad file, 3 DDS failure.
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cli/command.h"
#include "cli/dds_options.h"
#include "core/scenario.h"
#include "transport/dds_configuration.h"
#include "transport/mcap/bytes.h"
#include "transport/mcap/recording_file.h"
#include "transport/mcap/recording_info.h"
#include "transport/process_lifetime.h"
#include "transport/recording/replayer.h"

int main(int argc, char** argv) {
  mcsp::transport::ReplayOptions options;
  bool info = false, samples = false;
  mcsp::cli::Command cmd(
      "mcsp-replay",
      "mcsp-replay FILE.mcap [--domain D] [--tag T] [--rate R] [--start S] [--end S]\n"
      "                   [--topics GLOB...] [--wait-for-readers S] [--min-readers N] [--force]\n"
      "       mcsp-replay --info FILE.mcap [--samples]",
      "  Publishes a recording made by mcsp-record again, with its recorded QoS, bytes and\n"
      "  source timestamps, at the recorded pace times R; or describes it (--info).\n"
      "  Without --domain and --tag the samples go to the recorded domain under the tag\n"
      "  \"<recorded tag>-replay\", never into the run that was recorded.");
  CLI::App& app = cmd.app();
  app.add_option("FILE.mcap", options.input, "the recording")->required()->type_name("");
  app.add_flag("--info", info,
               "print what the recording holds (where and when it was made, topics,\n"
               "counts, QoS, schemas) instead of publishing it");
  app.add_flag("--samples", samples, "with --info: list every sample");
  const CLI::Option* domain = mcsp::cli::AddDomain(app, &options.domain.domain_id,
                                                   "DDS domain id (default: the recorded one)");
  const CLI::Option* tag =
      mcsp::cli::AddTag(app, &options.domain.tag,
                        "Discovery/Tag to publish under (default \"<recorded tag>-replay\")");
  mcsp::cli::AddReal(app, "--rate", &options.rate, {0.0, 1e6, true, false, "a rate"},
                     "the recorded pace times R (default 1; 2: twice as fast)")
      ->type_name("R");
  // Offsets into a recording are bounded like every duration: the longest a recorder runs.
  mcsp::cli::AddReal(app, "--start", &options.start_s,
                     mcsp::cli::NonNegativeSeconds(mcsp::kMaxTimeLimitS),
                     "begin S seconds after the recording's first sample")
      ->type_name("S");
  mcsp::cli::AddReal(app, "--end", &options.end_s,
                     mcsp::cli::NonNegativeSeconds(mcsp::kMaxTimeLimitS),
                     "end S seconds after the recording's first sample (default: its end)")
      ->type_name("S");
  app.add_option("--topics", options.topic_globs,
                 "publish only the topics matching one of these shell patterns\n"
                 "('*' also matches '/'; default every topic)")
      ->type_name("GLOB")
      ->expected(1, -1);
  mcsp::cli::AddReal(app, "--wait-for-readers", &options.wait_for_readers_s,
                     mcsp::cli::NonNegativeSeconds(mcsp::kMaxTimeLimitS),
                     "before the first sample, wait up to S s for every writer to have\n"
                     "--min-readers readers (default 2)")
      ->type_name("S");
  mcsp::cli::AddInteger(app, "--min-readers", &options.min_readers, 1, 10000,
                        "readers each writer waits for (default 1)")
      ->type_name("N");
  app.add_flag("--force", options.force,
               "publish even where a fleet is live (its workers would solve again)");
  app.footer(
      "  DDS configuration: CYCLONEDDS_URI (profiles in share/mcsp/cyclonedds/).\n"
      "  Stops cleanly on SIGINT/SIGTERM (within 10 s).\n"
      "  Exit 0 done; 1 samples were refused; 2 bad arguments or a damaged file; 3 DDS failure.");
  if (const std::optional<int> exit = cmd.Parse(argc, argv)) return *exit;
  options.domain_given = domain->count() > 0;
  options.tag_given = tag->count() > 0;
  if (options.end_s < options.start_s) return cmd.Refuse("--end is before --start");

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
      !check.accepted()) {
    std::cerr << "mcsp-replay: " << check.message << "\n";
    return mcsp::cli::kBadInput;
  }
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

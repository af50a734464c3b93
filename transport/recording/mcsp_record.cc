// mcsp-record: records a DDS domain into an MCAP file that Foxglove opens, or rebuilds the
// summary of a recording that was not closed.
//   mcsp-record -o FILE.mcap [--domain D] [--tag T] [--topics GLOB...] [--duration S]
//   mcsp-record --recover FILE.mcap [-o OUT.mcap]
// Exit codes: 0 done, 2 bad arguments or an unreadable file, 3 DDS failure.
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cli/command.h"
#include "cli/dds_options.h"
#include "core/scenario.h"
#include "transport/dds_configuration.h"
#include "transport/mcap/bytes.h"
#include "transport/mcap/recovery.h"
#include "transport/process_lifetime.h"
#include "transport/recording/recorder.h"

int main(int argc, char** argv) {
  using mcsp::transport::Recorder;
  using mcsp::transport::RecorderOptions;
  RecorderOptions options;
  std::string recover;
  mcsp::cli::Command cmd(
      "mcsp-record",
      "mcsp-record -o FILE.mcap [--domain D] [--tag T] [--topics GLOB...] [--duration S]\n"
      "                   [--flush-interval S]\n"
      "       mcsp-record --recover FILE.mcap [-o OUT.mcap]",
      "  Records every DDS topic of the domain and tag into an MCAP file that Foxglove opens,\n"
      "  sample bytes as received, until Ctrl-C/SIGTERM or --duration; or rebuilds the\n"
      "  summary of a recording that was not closed (--recover).");
  CLI::App& app = cmd.app();
  app.add_option("-o,--output", options.output,
                 "the recording to write (with --recover: where to write the\n"
                 "recovered one, default FILE.mcap itself)")
      ->type_name("FILE.mcap");
  app.add_option("--recover", recover,
                 "rebuild the summary of FILE.mcap, keeping every complete chunk")
      ->type_name("FILE.mcap");
  mcsp::cli::AddDomain(app, &options.domain.domain_id);
  mcsp::cli::AddTag(app, &options.domain.tag);
  app.add_option("--topics", options.topic_globs,
                 "record only the topics matching one of these shell patterns\n"
                 "('*' also matches '/'; default every topic)")
      ->type_name("GLOB")
      ->expected(1, -1);
  mcsp::cli::AddReal(app, "--duration", &options.duration_s,
                     mcsp::cli::NonNegativeSeconds(mcsp::kMaxTimeLimitS),
                     "stop after S seconds (default 0: until stopped)")
      ->type_name("S");
  mcsp::cli::AddReal(app, "--flush-interval", &options.flush_interval_s,
                     mcsp::cli::PositiveSeconds(mcsp::kMaxTimeLimitS),
                     "write a chunk at least every S seconds (default 1): a hard kill\n"
                     "loses at most about this much")
      ->type_name("S");
  app.footer(
      "  DDS configuration: CYCLONEDDS_URI (profiles in share/mcsp/cyclonedds/).\n"
      "  Stops cleanly on SIGINT/SIGTERM (within 10 s).\n"
      "  Exit 0 done (or recovered); 2 bad arguments or an unreadable file; 3 DDS failure.");
  if (const std::optional<int> exit = cmd.Parse(argc, argv)) return *exit;

  if (!recover.empty()) {
    const std::string out = options.output.empty() ? recover : options.output;
    try {
      const auto rep =
          mcsp::mcap::RecoverFile(recover, out, std::string("mcsp-record ") + MCSP_VERSION);
      if (rep.already_complete) {
        std::cerr << "mcsp-record: " << recover << " is complete; nothing to recover\n";
        return 0;
      }
      std::cerr << "mcsp-record: recovered " << out << ": " << rep.messages << " messages in "
                << rep.chunks_kept << " chunks kept";
      if (rep.chunks_skipped) std::cerr << ", " << rep.chunks_skipped << " damaged chunks skipped";
      std::cerr << ", " << rep.bytes_dropped << " bytes dropped at the end\n";
      if (!rep.problem.empty()) std::cerr << "mcsp-record: " << rep.problem << "\n";
      return 0;
    } catch (const mcsp::mcap::McapError& e) {
      std::cerr << "mcsp-record: cannot recover: " << e.what() << "\n";
      return 2;
    }
  }

  if (options.output.empty()) return cmd.Refuse("-o FILE.mcap is required");
  if (const mcsp::transport::ConfigurationCheck check =
          mcsp::transport::CheckDomain(options.domain);
      !check.accepted()) {
    std::cerr << "mcsp-record: " << check.message << "\n";
    return mcsp::cli::kBadInput;
  }
  const std::atomic<bool>* stop = mcsp::transport::InstallStopSignals({10});
  try {
    Recorder recorder(options, std::cerr);
    recorder.Run(stop);
    return 0;
  } catch (const mcsp::mcap::McapError& e) {
    std::cerr << "mcsp-record: " << e.what() << "\n";
    return 2;
  } catch (const mcsp::transport::TransportError& e) {
    std::cerr << "mcsp-record: DDS: " << e.what() << "\n";
    return 3;
  }
}

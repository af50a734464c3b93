// mcsp-record: records a DDS domain into an MCAP file that Foxglove opens, or rebuilds the
// summary of a recording that was not closed.
//   mcsp-record -o FILE.mcap [--domain D] [--tag T] [--topics GLOB...] [--duration S]
//   mcsp-record --recover FILE.mcap [-o OUT.mcap]
// Exit codes: 0 done, 2 bad arguments or an unreadable file, 3 DDS failure.
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "transport/dds_configuration.h"
#include "transport/mcap/bytes.h"
#include "transport/mcap/recovery.h"
#include "transport/process_lifetime.h"
#include "transport/recording/command_line.h"
#include "transport/recording/recorder.h"

namespace {

const char* kUsage =
    "usage: mcsp-record -o FILE.mcap [--domain D] [--tag T] [--topics GLOB...] [--duration S]\n"
    "                   [--flush-interval S]\n"
    "       mcsp-record --recover FILE.mcap [-o OUT.mcap]\n";

int Usage(const std::string& why) {
  std::cerr << "mcsp-record: " << why << "\n" << kUsage;
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using mcsp::transport::Recorder;
  using mcsp::transport::RecorderOptions;
  RecorderOptions options;
  std::string recover;
  std::vector<std::string> args(argv + 1, argv + argc);
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string* out) {
      if (i + 1 >= args.size()) return false;
      *out = args[++i];
      return true;
    };
    std::string v;
    double x = 0;
    if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (a == "-o" || a == "--output") {
      if (!value(&options.output)) return Usage(a + " needs a file");
    } else if (a == "--recover") {
      if (!value(&recover)) return Usage("--recover needs a file");
    } else if (a == "--domain") {
      if (!value(&v) || !mcsp::transport::ParseNonNegative(v, &x) || x != static_cast<uint32_t>(x))
        return Usage("--domain needs a domain id");
      options.domain.domain_id = static_cast<uint32_t>(x);
    } else if (a == "--tag") {
      if (!value(&options.domain.tag)) return Usage("--tag needs a tag");
    } else if (a == "--duration") {
      if (!value(&v) || !mcsp::transport::ParseNonNegative(v, &options.duration_s))
        return Usage("--duration needs seconds");
    } else if (a == "--flush-interval") {
      if (!value(&v) || !mcsp::transport::ParseNonNegative(v, &options.flush_interval_s) ||
          options.flush_interval_s <= 0)
        return Usage("--flush-interval needs seconds");
    } else if (a == "--topics") {
      options.topic_globs = mcsp::transport::TakeValues(args, &i);
      if (options.topic_globs.empty()) return Usage("--topics needs at least one pattern");
    } else {
      return Usage("unknown argument '" + a + "'");
    }
  }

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

  if (options.output.empty()) return Usage("-o FILE.mcap is required");
  if (const mcsp::transport::ConfigurationCheck check =
          mcsp::transport::CheckDomain(options.domain);
      !check.accepted())
    return Usage(check.message);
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

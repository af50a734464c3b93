#include "agents/worker_main.h"

#include <iostream>
#include <optional>
#include <string>

#include "agents/worker_loop.h"
#include "cli/command.h"
#include "cli/dds_options.h"
#include "solver/heap_reuse.h"
#include "transport/dds_configuration.h"
#include "transport/process_lifetime.h"

namespace mcsp {

int WorkerMain(int argc, char** argv, transport::WorkerRole role) {
  KeepFreedHeapForReuse();  // a solving process
  WorkerOptions o;
  o.role = role;
  const bool agent = role == transport::WorkerRole::kAgent;
  cli::Command cmd(
      agent ? "mcsp-agent" : "mcsp-solver",
      agent ? "mcsp-agent --robot NAME [--id ID] [--domain D] [--tag T] [--log-level LEVEL]"
            : "mcsp-solver [--id ID] [--domain D] [--tag T] [--log-level LEVEL]",
      agent ? "  The per-robot agent: solves the single-robot components of robot NAME (and\n"
              "  overflow work) for every plan published on the domain."
            : "  A joint solver worker: solves coupled components (robots sharing contacts) and\n"
              "  overflow work for every plan published on the domain. Run any number, on any "
              "host.");
  CLI::App& app = cmd.app();
  if (agent) {
    // Not ->required(): the systemd unit passes --robot "${MCSP_ROBOT}", empty when unset, and
    // that must be refused the same way as a missing flag.
    app.add_option("--robot", o.robot, "the robot whose components this agent solves (required)")
        ->type_name("NAME");
  }
  app.add_option("--id", o.worker_id,
                 "worker id (default <role>[-robot]-<host>-<pid>); a restart under the\n"
                 "same id is a new incarnation of that worker")
      ->type_name("ID");
  cli::AddDomain(app, &o.domain.domain_id);
  cli::AddTag(app, &o.domain.tag);
  cli::AddLogLevel(app, &o.log_level);
  bool verbose = false;
  app.add_flag("--verbose", verbose, "the same as --log-level debug");
  app.footer(
      "  DDS configuration: CYCLONEDDS_URI (profiles in share/mcsp/cyclonedds/).\n"
      "  Stops cleanly on SIGINT/SIGTERM (within 5 s).\n"
      "  Exit 0 stopped; 2 bad arguments or CYCLONEDDS_URI; 3 DDS failure; 124 the stop took\n"
      "  longer than 5 s (the solve in hand); 130 a second signal.");
  if (const std::optional<int> exit = cmd.Parse(argc, argv)) return *exit;
  if (agent && o.robot.empty()) return cmd.Refuse("--robot NAME is required");
  if (verbose) o.log_level = LogLevel::kDebug;
  if (const transport::ConfigurationCheck check = transport::CheckEnvironmentConfiguration();
      !check.accepted()) {
    std::cerr << cmd.program() << ": " << check.message << "\n";
    return cli::kBadInput;
  }
  const std::atomic<bool>* stop = transport::InstallStopSignals();
  return RunWorker(o, stop);
}

}  // namespace mcsp

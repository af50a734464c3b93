// mcsp-fleet [--domain D] [--tag T] [--wait S]: who is in the pool of a domain and tag. Joins
// the domain as a reader of mcsp/worker_status and mcsp/plan_progress (both transient-local, so
// a late reader gets every live worker's last status), listens for S seconds and prints each
// live worker (id, role, robot, host, pid, load, solves, incarnation) and each running plan.
// Exit 0 with at least one worker, 1 with none, 2 on bad arguments, 3 on a DDS failure.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "cli/command.h"
#include "cli/dds_options.h"
#include "coordinator/fleet_roster.h"
#include "transport/dds_configuration.h"
#include "transport/dds_domain.h"
#include "transport/fleet_participant.h"
#include "transport/process_lifetime.h"

int main(int argc, char** argv) {
  mcsp::transport::DomainOptions domain;
  double wait_s = 2.0;
  mcsp::cli::Command cmd(
      "mcsp-fleet", "mcsp-fleet [--domain D] [--tag T] [--wait S]",
      "  The workers of a domain and tag (from their mcsp/worker_status) and the plans\n"
      "  running on it.");
  CLI::App& app = cmd.app();
  mcsp::cli::AddDomain(app, &domain.domain_id);
  mcsp::cli::AddTag(app, &domain.tag,
                    "Discovery/Tag of the pool: only processes with the same tag are seen");
  mcsp::cli::AddReal(app, "--wait", &wait_s, {0.1, 600.0, false, false, "seconds"},
                     "seconds to listen before printing (default 2)")
      ->type_name("S");
  app.footer(
      "  DDS configuration: CYCLONEDDS_URI (profiles in share/mcsp/cyclonedds/).\n"
      "  Exit 0 with at least one worker, 1 with none, 2 on bad arguments, 3 on a DDS failure.");
  if (const std::optional<int> exit = cmd.Parse(argc, argv)) return *exit;
  if (const mcsp::transport::ConfigurationCheck check = mcsp::transport::CheckDomain(domain);
      !check.accepted()) {
    std::cerr << "mcsp-fleet: " << check.message << "\n";
    return mcsp::cli::kBadInput;
  }
  const std::atomic<bool>* stop = mcsp::transport::InstallStopSignals();
  try {
    mcsp::transport::FleetEndpoints endpoints;
    endpoints.read_status = endpoints.read_progress = true;
    mcsp::transport::FleetParticipant participant(domain, endpoints);
    participant.SetRejectHandler(
        [](const std::string& why) { std::cerr << "mcsp-fleet: " << why << "\n"; });
    mcsp::FleetRoster roster;
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
    while (std::chrono::steady_clock::now() < until && !stop->load()) {
      participant.Wait(0.1);
      for (const auto& s : participant.TakeStatuses()) roster.Update(s);
      for (const auto& p : participant.TakeProgress()) roster.Update(p);
    }
    std::fputs(roster.Table().c_str(), stdout);
    return roster.Workers().empty() ? 1 : 0;
  } catch (const mcsp::transport::TransportError& e) {
    std::cerr << "mcsp-fleet: DDS: " << e.what() << "\n";
    return 3;
  }
}

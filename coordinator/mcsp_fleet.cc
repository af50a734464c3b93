// mcsp-fleet [--domain D] [--tag T] [--wait S]: who is in the pool of a domain and tag. Joins
// the domain as a reader of mcsp/worker_status and mcsp/plan_progress (both transient-local, so
// a late reader gets every live worker's last status), listens for S seconds and prints each
// live worker (id, role, robot, host, pid, load, solves, incarnation) and each running plan.
// Exit 0 with at least one worker, 1 with none, 2 on bad arguments, 3 on a DDS failure.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

#include "coordinator/fleet_roster.h"
#include "transport/dds_configuration.h"
#include "transport/dds_domain.h"
#include "transport/fleet_participant.h"
#include "transport/process_lifetime.h"

int main(int argc, char** argv) {
  CLI::App app{
      "The workers of a domain and tag (from their mcsp/worker_status) and the plans running on "
      "it.\nDDS configuration: CYCLONEDDS_URI (profiles in share/mcsp/cyclonedds/).",
      "mcsp-fleet"};
  mcsp::transport::DomainOptions domain;
  double wait_s = 2.0;
  app.add_option("--domain", domain.domain_id, "DDS domain id (default 0)")
      ->check(CLI::Range(0, 232));
  app.add_option("--tag", domain.tag,
                 "Discovery/Tag of the pool: only processes with the same tag are seen");
  app.add_option("--wait", wait_s, "seconds to listen before printing (default 2)")
      ->check(CLI::Range(0.1, 600.0));
  app.set_version_flag("--version", MCSP_VERSION);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help and --version exit 0, bad arguments 2
  }
  if (const mcsp::transport::ConfigurationCheck check = mcsp::transport::CheckDomain(domain);
      !check.accepted()) {
    std::cerr << "mcsp-fleet: " << check.message << "\n";
    return 2;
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

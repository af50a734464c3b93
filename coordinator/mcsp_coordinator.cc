// mcsp-coordinator SCENARIO: the stance search of mcsp-plan with its posture solves sent over
// DDS to the agents and joint solver workers of the domain.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

#include "coordinator/dds_evaluator.h"
#include "coordinator/plan_command.h"
#include "core/error.h"
#include "transport/process_lifetime.h"

namespace {

std::string DefaultPlanId() {
  char host[128] = {0};
  gethostname(host, sizeof(host) - 1);
  const long long ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                           std::chrono::system_clock::now().time_since_epoch())
                           .count();
  return std::string(host) + "-" + std::to_string(getpid()) + "-" + std::to_string(ms);
}

}  // namespace

int main(int argc, char** argv) {
  mcsp::PlanCommandArgs args;
  std::string plan_id;
  auto log = [&plan_id](const std::string& s) {
    std::fprintf(stderr, "[coordinator %s] %s\n", plan_id.c_str(), s.c_str());
  };
  if (const std::optional<int> exit =
          mcsp::ParsePlanArgs(argc, argv, mcsp::PlanCommand::kCoordinator, &args))
    return *exit;
  try {
    mcsp::ScenarioSources sources;
    const mcsp::LoadedScenario loaded = mcsp::LoadScenarioFile(args.scenario, &sources);
    const mcsp::Scenario& sc = loaded.scenario;
    plan_id = args.plan_id.empty() ? DefaultPlanId() : args.plan_id;
    const std::atomic<bool>* stop = mcsp::transport::InstallStopSignals();

    mcsp::transport::DomainOptions domain;
    domain.domain_id = args.domain;
    domain.tag = args.tag;
    mcsp::transport::FleetParticipant participant(domain,
                                                  mcsp::transport::FleetEndpoints::Coordinator());
    participant.SetRejectHandler(log);
    mcsp::transport::ScenarioMessage scenario_msg;
    scenario_msg.plan_id = plan_id;
    scenario_msg.source = args.scenario;
    scenario_msg.text = sources.text;
    for (const auto& [path, text] : sources.urdfs) scenario_msg.urdfs.push_back({path, text});
    for (const mcsp::MeshHullRecord& h : sources.mesh_hulls)
      scenario_msg.mesh_hulls.push_back({h.urdf, h.filename, h.scale, *h.hull});
    participant.Write(scenario_msg);

    mcsp::DdsEvaluatorOptions eo;
    eo.plan_id = plan_id;
    eo.request_timeout_s = args.request_timeout;
    eo.worker_wait_s = args.worker_wait;
    eo.stop = [stop] { return stop->load(); };
    eo.log = log;
    eo.log_level = args.log_level;
    eo.max_speculative = args.look_ahead;
    eo.queued_look_ahead = args.look_ahead_stances;
    eo.look_ahead_depth = args.look_ahead_depth;
    eo.accepted_workers.insert(args.accept_workers.begin(), args.accept_workers.end());
    mcsp::DdsFleetChannel channel(&participant);
    mcsp::DdsEvaluator evaluator(&channel, sc.system, eo);
    if (!evaluator.WaitForWorkers(args.expect_workers, args.worker_wait)) {
      log("fewer than " + std::to_string(args.expect_workers) + " workers joined within " +
          std::to_string(args.worker_wait) + " s; is the fleet on the same domain and tag?");
      return 3;
    }
    mcsp::Plan plan;
    const int rc = mcsp::RunPlanCommand(
        args, sc, &evaluator,
        [&](const mcsp::PlanProgress& p) {
          mcsp::transport::PlanProgressMessage m;
          m.plan_id = plan_id;
          m.expansions = p.expansions;
          m.tree_size = p.tree_size;
          m.queue_size = p.queue_size;
          m.best_cost = p.best_cost;
          m.solves = p.solves;
          m.elapsed_s = p.elapsed_s;
          participant.Write(m);
        },
        &plan);
    participant.Write(mcsp::transport::PlanMessage{plan_id, plan});
    const mcsp::FleetStatistics& st = evaluator.stats();
    log("requests " + std::to_string(st.requests) + ", reassigned " +
        std::to_string(st.reassigned) + ", rejected " + std::to_string(st.rejected) +
        ", duplicates " + std::to_string(st.duplicates) + ", look-ahead " +
        std::to_string(st.speculative) + " (" + std::to_string(st.speculative_hits) + " used)");
    participant.DisposeScenario(plan_id);
    participant.Flush(1.0);
    return rc;
  } catch (const mcsp::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const mcsp::EvaluationInterrupted&) {
    log("interrupted");
    return 130;
  } catch (const mcsp::transport::TransportError& e) {
    log(std::string("DDS: ") + e.what());
    return 3;
  }
}

#include "coordinator/local_fleet_command.h"

#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <random>
#include <string>

#include "coordinator/in_process_evaluator.h"
#include "coordinator/local_fleet.h"
#include "core/error.h"
#include "transport/dds_configuration.h"
#include "transport/process_lifetime.h"

namespace mcsp {
namespace {

std::string FreshTag() {
  std::random_device rd;
  char buf[64];
  std::snprintf(buf, sizeof(buf), "mcsp-%d-%08x", static_cast<int>(getpid()), rd());
  return buf;
}

// The loopback profile next to the programs: bin/../share/mcsp, installed or in the build tree
// (where it links to deploy/cyclonedds). Without it, Cyclone's defaults.
std::string DefaultProfile() {
  const std::string profile = ExecutableDir() + "/../share/mcsp/cyclonedds/loopback.xml";
  if (access(profile.c_str(), R_OK) == 0) return "file://" + profile;
  return "";
}

}  // namespace

int RunLocalFleetCommand(int argc, const char* const* argv, PlanCommand command) {
  PlanCommandArgs args;
  if (const std::optional<int> exit = ParsePlanArgs(argc, argv, command, &args)) return *exit;
  const std::string program = command == PlanCommand::kMotion ? "mcsp-motion" : "mcsp-plan";
  try {
    // Bad input is reported here, before any process starts.
    const LoadedScenario loaded = LoadScenarioFile(args.scenario);
    const Scenario& sc = loaded.scenario;
    if (args.in_process) {
      InProcessEvaluator evaluator(sc.system, SolverOptionsFor(sc.options));
      return RunPlanCommand(args, sc, &evaluator, nullptr);
    }
    LocalFleetOptions fleet;
    fleet.bin_dir = ExecutableDir();
    for (const RobotModel& r : sc.system.robots()) {
      if (r.kind() == RobotKind::kFreeBase || r.kind() == RobotKind::kFixedBase)
        fleet.agent_robots.push_back(r.name());
    }
    fleet.workers = args.workers;
    if (fleet.agent_robots.empty() && fleet.workers == 0)
      throw InputError(program + ": no robot to give an agent; --workers must be > 0");
    fleet.domain = static_cast<int>(args.domain);
    fleet.tag = args.tag.empty() ? FreshTag() : args.tag;
    if (!args.profile.empty()) {
      fleet.profile_uri = args.profile.find("://") == std::string::npos && args.profile[0] != '<'
                              ? "file://" + args.profile
                              : args.profile;
    } else if (const char* uri = std::getenv("CYCLONEDDS_URI"); uri && *uri) {
      fleet.profile_uri = uri;
    } else {
      fleet.profile_uri = DefaultProfile();
    }
    if (const transport::ConfigurationCheck check =
            transport::CheckDdsConfiguration(fleet.profile_uri);
        !check.accepted())
      throw InputError(program + ": " + check.message);
    fleet.security_dir = args.security;
    if (fleet.security_dir.empty()) {
      if (const char* dir = std::getenv("MCSP_SECURITY"); dir && *dir) fleet.security_dir = dir;
    }
    if (!fleet.security_dir.empty()) {
      // Cyclone reads file: paths as given, from each child's working directory.
      char resolved[PATH_MAX];
      if (realpath(fleet.security_dir.c_str(), resolved) == nullptr)
        throw InputError(program + ": --security " + fleet.security_dir + ": no such folder");
      fleet.security_dir = resolved;
      // Cyclone 0.10's governance parser refuses domain ids above 230, and the kit's governance
      // covers 0..230: say so here rather than let every child fail to start.
      if (fleet.domain > 230)
        throw InputError(program + ": --security: DDS Security covers domains 0..230, not " +
                         std::to_string(fleet.domain));
    }
    fleet.verbose_workers = args.verbose_workers;
    fleet.log_level = args.log_level;
    fleet.log_dir = args.log_dir;
    std::vector<std::string>& ca = fleet.coordinator_args;
    ca = {args.scenario, "--planner", ToString(args.planner)};
    if (!args.out.empty()) ca.insert(ca.end(), {"--out", args.out});
    if (!args.json.empty()) ca.insert(ca.end(), {"--json", args.json});
    if (!args.stats.empty()) ca.insert(ca.end(), {"--stats", args.stats});
    if (args.time_limit > 0) ca.insert(ca.end(), {"--time-limit", std::to_string(args.time_limit)});
    if (args.max_expansions > 0)
      ca.insert(ca.end(), {"--max-expansions", std::to_string(args.max_expansions)});
    ca.insert(ca.end(), {"--request-timeout", std::to_string(args.request_timeout)});
    ca.insert(ca.end(), {"--worker-wait", std::to_string(args.worker_wait)});
    ca.insert(ca.end(), {"--look-ahead", std::to_string(args.look_ahead)});
    ca.insert(ca.end(), {"--look-ahead-stances", std::to_string(args.look_ahead_stances)});
    ca.insert(ca.end(), {"--look-ahead-depth", std::to_string(args.look_ahead_depth)});
    if (args.quiet) ca.push_back("--quiet");
    if (args.motion) ca.push_back("--motion");
    if (!args.motion_of.empty()) ca.insert(ca.end(), {"--motion-of", args.motion_of});
    if (args.clearance > 0) ca.insert(ca.end(), {"--clearance", std::to_string(args.clearance)});
    transport::StopSignalOptions so;
    so.shutdown_bound_s = 15;  // longer than the children's own bound: they go first
    const std::atomic<bool>* stop = transport::InstallStopSignals(so);
    return RunLocalFleet(fleet, stop);
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}

}  // namespace mcsp

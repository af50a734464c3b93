// What mcsp-plan and mcsp-coordinator share: their command line, and one planning run through
// whatever Evaluator they were given (in-process or DDS) — progress on stderr, the summary line
// on stdout, the plan written as asked. Exit status: 0 plan found and validated, 1 no plan
// within the limits, 2 bad input, 3 fleet failure (no workers, DDS error), 130 interrupted.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "coordinator/evaluator.h"
#include "coordinator/stance_planner.h"
#include "coordinator/stance_tree.h"
#include "core/log_level.h"
#include "core/plan.h"
#include "io/scenario_loader.h"

namespace mcsp {

struct PlanCommandArgs {
  std::string scenario, out, json, stats;
  PlannerKind planner = PlannerKind::kContinuous;
  double time_limit = 0.0;
  int max_expansions = 0;
  bool quiet = false;
  // The fleet.
  bool in_process = false;
  int workers = 1;  // joint solver workers mcsp-plan starts (besides one agent per robot)
  uint32_t domain = 0;
  std::string tag;      // empty: a fresh one per run
  std::string plan_id;  // empty: derived from host, pid and time
  std::string profile;  // CYCLONEDDS_URI for the local fleet; empty: deploy/cyclonedds/loopback.xml
  double request_timeout = 60.0;
  double worker_wait = 30.0;
  int expect_workers = 1;      // the coordinator starts when this many workers are matched
  int look_ahead = 8;          // look-ahead solves outstanding at once (0: none)
  int look_ahead_stances = 0;  // queued stances whose expansions idle workers solve ahead
  int look_ahead_depth = 1;    // how far along the likely path look-ahead guesses
  bool verbose_workers = false;
  LogLevel log_level = LogLevel::kInfo;  // the coordinator's, and mcsp-plan's children's
  // mcsp-plan: one log file per child of the local fleet, and fleet.txt naming them
  // (LocalFleetOptions::log_dir); empty: the children write to this terminal.
  std::string log_dir;
  // The worker ids the coordinator may use (--accept-workers); empty: any on the tag.
  std::vector<std::string> accept_workers;
  // mcsp-plan: a folder made by deploy/security/make-security.sh (--security, or
  // MCSP_SECURITY): every child runs DDS Security with its role's identity from it.
  std::string security;
  // Quasi-static motion (issue 22): --motion solves it after planning; motion_of (mcsp-motion's
  // PLAN, --motion-of) reads that plan instead of planning. Overrides of the scenario's
  // motion block: clearance in m, 0 = the scenario's.
  bool motion = false;
  std::string motion_of;
  double clearance = 0.0;
};

// mcsp-plan, mcsp-coordinator, and mcsp-motion (mcsp-plan's fleet, for a plan's motion).
enum class PlanCommand { kPlan, kCoordinator, kMotion };

// Parses argv into *args (the conventions of cli/command.h). Empty: run on. Otherwise the exit
// status to end with: 0 after --help or --version, 2 after a bad or missing argument (or, for
// mcsp-coordinator, a refused CYCLONEDDS_URI), its message printed on stderr.
std::optional<int> ParsePlanArgs(int argc, const char* const* argv, PlanCommand command,
                                 PlanCommandArgs* args);

// Plans (or reads args.motion_of), solves the motion when asked, prints, writes. on_progress
// (may be empty) sees every expansion as well. With a motion: exit 0 only when every
// transition has one and it validates; the files are written either way.
int RunPlanCommand(const PlanCommandArgs& args, const Scenario& scenario, Evaluator* evaluator,
                   const std::function<void(const PlanProgress&)>& on_progress,
                   Plan* plan_out = nullptr);

}  // namespace mcsp

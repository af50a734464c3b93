#include "coordinator/plan_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "cli/command.h"
#include "cli/dds_options.h"
#include "coordinator/plan_motion.h"
#include "core/error.h"
#include "core/scenario.h"
#include "io/plan_io.h"
#include "transport/dds_configuration.h"
#include "transport/fleet_participant.h"

namespace mcsp {
namespace {

bool EndsWith(const std::string& s, const std::string& x) {
  return s.size() >= x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
}

// Worker ids separated by commas, each non-empty; at most 1024 of them.
std::vector<std::string> WorkerIdList(const std::string& name, const std::string& v) {
  std::vector<std::string> ids;
  size_t start = 0;
  for (;;) {
    const size_t comma = v.find(',', start);
    const std::string id = v.substr(start, comma == std::string::npos ? comma : comma - start);
    if (id.empty())
      throw CLI::ValidationError(name + " wants worker ids separated by commas, got '" + v + "'");
    ids.push_back(id);
    if (ids.size() > 1024) throw CLI::ValidationError(name + ": more than 1024 worker ids");
    if (comma == std::string::npos) return ids;
    start = comma + 1;
  }
}

const char* kPlanSynopsis =
    "mcsp-plan SCENARIO [--in-process | --workers N [--tag T] [--domain D]]\n"
    "                 [--out PLAN.pb|PLAN.pbtxt] [--json PLAN.json] [--time-limit S]\n"
    "                 [--max-expansions N] [--planner continuous|discrete] [--quiet]";
const char* kPlanDescription =
    "  Plans a feasible sequence of stances (Algorithm 2 of Bouyarmane & Kheddar 2011).\n"
    "  By default it starts the DDS fleet on this machine — mcsp-coordinator, one\n"
    "  mcsp-agent per robot and N mcsp-solver workers — and stops it at the end.";
const char* kCoordinatorSynopsis =
    "mcsp-coordinator SCENARIO [--out PLAN.pb|PLAN.pbtxt] [--json PLAN.json]\n"
    "                 [--domain D] [--tag T] [--plan-id ID] [--expect-workers N]\n"
    "                 [--request-timeout S] [--worker-wait S] [--time-limit S]\n"
    "                 [--max-expansions N] [--planner continuous|discrete] [--quiet]";
const char* kCoordinatorDescription =
    "  Runs the stance search and sends its posture solves to the agents and joint solver\n"
    "  workers of the DDS domain (started separately, on any host).\n"
    "  DDS configuration: CYCLONEDDS_URI (profiles in share/mcsp/cyclonedds/).";

const char* kMotionSynopsis =
    "mcsp-motion SCENARIO PLAN [--in-process | --workers N [--tag T] [--domain D]]\n"
    "                 [--out MOTION.pb|MOTION.pbtxt] [--json MOTION.json]\n"
    "                 [--clearance M] [--time-limit S] [--quiet]";
const char* kMotionDescription =
    "  Solves the quasi-static motion between every two consecutive steps of PLAN: each\n"
    "  sample in static equilibrium on the stance both steps share, within joint and torque\n"
    "  limits, collision-free, the moving contact lifted off and set down along the normal.\n"
    "  Transitions are independent: the fleet (as mcsp-plan starts it) solves them together.";

}  // namespace

std::optional<int> ParsePlanArgs(int argc, const char* const* argv, PlanCommand command,
                                 PlanCommandArgs* a) {
  const bool motion = command == PlanCommand::kMotion;
  // mcsp-plan and mcsp-motion start a local fleet; mcsp-coordinator joins one.
  const bool plan = command == PlanCommand::kPlan || motion;
  cli::Command cmd(motion ? "mcsp-motion"
                   : plan ? "mcsp-plan"
                          : "mcsp-coordinator",
                   motion ? kMotionSynopsis
                   : plan ? kPlanSynopsis
                          : kCoordinatorSynopsis,
                   motion ? kMotionDescription
                   : plan ? kPlanDescription
                          : kCoordinatorDescription);
  CLI::App& app = cmd.app();
  app.add_option("SCENARIO", a->scenario, "the scenario file (.pbtxt)")->required()->type_name("");
  if (motion) {
    app.add_option("PLAN", a->motion_of, "the plan file (.pb or .pbtxt) whose motion to solve")
        ->required()
        ->type_name("");
  } else {
    app.add_flag("--motion", a->motion,
                 "also solve the quasi-static motion between the steps (as mcsp-motion)");
  }
  if (command == PlanCommand::kCoordinator) {
    app.add_option("--motion-of", a->motion_of,
                   "solve the motion of this plan file instead of planning")
        ->type_name("PLAN");
  }
  cli::RealRange metres;
  metres.max = 1.0;
  metres.min_excluded = true;
  metres.what = "metres";
  cli::AddReal(app, "--clearance", &a->clearance, metres,
               "m a moving contact rises off its surface (default: the scenario's\n"
               "motion { clearance }, 0.03)")
      ->type_name("M");
  if (plan) {
    app.add_flag("--in-process", a->in_process, "solve in this process instead, no DDS");
    cli::AddInteger(app, "--workers", &a->workers, 0, 64,
                    "joint solver workers to start (default 1; 0: the agents alone)")
        ->type_name("N");
    cli::AddTag(app, &a->tag,
                "Discovery/Tag of the fleet (default: a fresh one); give one to\n"
                "record the run (mcsp-record --tag T)");
    cli::AddDomain(app, &a->domain);
    app.add_option("--profile", a->profile,
                   "CYCLONEDDS_URI for the fleet (default: loopback.xml of\n"
                   "share/mcsp/cyclonedds/ beside bin/)")
        ->type_name("URI");
    app.add_option("--security", a->security,
                   "DDS Security for the fleet, with the identities\n"
                   "DIR/{coordinator,agent,solver}/ that\n"
                   "deploy/security/make-security.sh DIR makes (or MCSP_SECURITY)")
        ->type_name("DIR");
    app.add_flag("--verbose-workers", a->verbose_workers, "a log line per solve from every worker");
    app.add_option("--log-dir", a->log_dir,
                   "one log per child in DIR (agent-ROBOT.log, solver-N.log,\n"
                   "coordinator.log) and DIR/fleet.txt with each child's role,\n"
                   "id, pid and end; made if missing")
        ->type_name("DIR");
  } else {
    cli::AddDomain(app, &a->domain, "DDS domain id (default 0)");
    cli::AddTag(app, &a->tag, "Discovery/Tag: only processes with the same tag see each other");
    app.add_option("--plan-id", a->plan_id,
                   "the plan's id on the wire (default <host>-<pid>-<time>)")
        ->type_name("ID");
    cli::AddInteger(app, "--expect-workers", &a->expect_workers, 0, 1000,
                    "start searching once N workers are ready (default 1)")
        ->type_name("N");
    app.add_option_function<std::string>(
           "--accept-workers",
           [a](const std::string& v) { a->accept_workers = WorkerIdList("--accept-workers", v); },
           "use only these workers (default: any on the tag)")
        ->type_name("ID,ID...");
  }
  // Options mcsp-plan hands on to its coordinator, which both take.
  cli::AddLogLevel(app, &a->log_level);
  cli::AddReal(app, "--request-timeout", &a->request_timeout, cli::PositiveSeconds(kMaxTimeLimitS),
               "reassign a request not answered in S s (default 60)")
      ->type_name("S");
  cli::AddReal(app, "--worker-wait", &a->worker_wait, cli::PositiveSeconds(kMaxTimeLimitS),
               "give up when no worker is there for S s (default 30)")
      ->type_name("S");
  if (!motion) {
    cli::AddInteger(app, "--look-ahead", &a->look_ahead, 0, 1000,
                    "idle workers solve up to N follow-up queries ahead (default 8,\n"
                    "0: none); the plan is the same either way")
        ->type_name("N");
    cli::AddInteger(app, "--look-ahead-stances", &a->look_ahead_stances, 0, 64,
                    "idle workers also solve the expansions of the next K queued stances\n"
                    "(default 0); pays in large fleets (README); the plan is the same")
        ->type_name("K");
    cli::AddInteger(app, "--look-ahead-depth", &a->look_ahead_depth, 1, 16,
                    "guess D stances along the likely path (default 1: the cheapest\n"
                    "child's expansion); the plan is the same")
        ->type_name("D");
    app.add_option_function<std::string>(
           "--planner",
           [a](const std::string& v) {
             try {
               a->planner = ParsePlannerKind(v, "--planner");
             } catch (const InputError& e) {
               throw CLI::ValidationError(e.what());
             }
           },
           "continuous (Algorithm 2, default) or discrete (Algorithm 1 baseline)")
        ->type_name("P");
    app.add_option("--stats", a->stats, "write the run's status and statistics, found or not")
        ->type_name("FILE.pbtxt");
    cli::AddInteger(app, "--max-expansions", &a->max_expansions, 1, 1 << 30,
                    "override the scenario's expansion limit")
        ->type_name("N");
  }
  app.add_option("--out", a->out, "write the plan, binary (.pb) or text (.pbtxt)")
      ->type_name("FILE");
  app.add_option("--json", a->json,
                 "write the plan as JSON (viewer, scripts); when none is found, the\n"
                 "path to the stance closest to the goal, with its status")
      ->type_name("FILE");
  // The upper bound too (core/scenario.h): "inf" would be no limit said by accident.
  cli::AddReal(app, "--time-limit", &a->time_limit, cli::PositiveSeconds(kMaxTimeLimitS),
               motion ? "give the motion at most S s (default: no limit)"
                      : "override the scenario's time limit")
      ->type_name("S");
  app.add_flag("--quiet", a->quiet, "no progress line on stderr");
  app.footer(
      motion ? "  Exit 0: every transition's motion found and validated; 1: not all; 2: bad\n"
               "  input; 3: fleet failure (no workers, DDS error); 130: interrupted."
             : "  Exit 0: plan found and validated; 1: no plan within the limits; 2: bad input;\n"
               "  3: fleet failure (no workers, DDS error); 130: interrupted.");
  if (const std::optional<int> exit = cmd.Parse(argc, argv)) return exit;
  if (!a->out.empty() && !EndsWith(a->out, ".pb") && !EndsWith(a->out, ".pbtxt"))
    return cmd.Refuse("--out " + a->out + ": plan files end in .pb (binary) or .pbtxt (text)");
  // mcsp-plan checks the profile it hands its fleet (CYCLONEDDS_URI or --profile) itself.
  if (command == PlanCommand::kCoordinator) {
    if (const transport::ConfigurationCheck check = transport::CheckEnvironmentConfiguration();
        !check.accepted()) {
      std::cerr << cmd.program() << ": " << check.message << "\n";
      return cli::kBadInput;
    }
  }
  return std::nullopt;
}

namespace {

// The plan's motion through the evaluator, reported and validated; 0 when every transition has
// a motion that validates, else 1. The motion stays in the plan either way.
int SolveMotion(const PlanCommandArgs& args, const Scenario& sc, double collision_margin,
                Evaluator* evaluator, Plan* plan) {
  MotionOptions options = sc.motion;
  if (args.clearance > 0.0) options.clearance = args.clearance;
  CheckMotionOptions(options, collision_margin);
  MotionRunOptions run;
  if (args.time_limit > 0.0) {
    run.deadline = std::chrono::steady_clock::now() +
                   std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                       std::chrono::duration<double>(args.time_limit));
  }
  const size_t transitions = plan->steps.size() - 1;
  if (!args.quiet) {
    run.on_round = [transitions](int round, int queries, int done) {
      std::fprintf(stderr, "\rmotion round %d: %d solves, %d of %zu transitions done   ", round,
                   queries, done, transitions);
    };
  }
  MotionRunStatistics st;
  plan->motion = SolvePlanMotion(sc.system, *plan, evaluator, options, run, &st);
  plan->motion_options = options;
  if (!args.quiet) std::fprintf(stderr, "\n");
  int samples = 0;
  double duration = 0.0;
  for (const TransitionMotion& m : plan->motion) {
    samples += static_cast<int>(m.samples.size());
    if (!m.samples.empty()) duration = std::max(duration, m.samples.back().time_s);
  }
  std::printf(
      "%s motion: %zu transitions, %d without a motion, %d samples, %.1f s long; %d solves in "
      "%d rounds, solve time %.2f s, wall time %.2f s\n",
      sc.name.c_str(), transitions, st.failed, samples, duration, st.solves, st.rounds,
      st.solve_time_s, st.wall_time_s);
  for (const TransitionMotion& m : plan->motion) {
    if (!m.solved()) {
      std::printf("transition %d-%d: %s: %s\n", m.from_step, m.to_step, ToString(m.status),
                  m.message.c_str());
    }
  }
  const MotionValidationReport r = ValidatePlanMotion(sc.system, *plan, options, collision_margin);
  for (const std::string& f : r.failures) std::printf("motion FAIL %s\n", f.c_str());
  std::printf("motion %s: largest step %.4f rad, %.4f m; minimum distance %.4f m\n",
              r.ok ? "valid" : "INVALID", r.largest_step.joint, r.largest_step.body,
              r.worst.min_distance);
  std::fflush(stdout);
  return r.ok ? 0 : 1;
}

}  // namespace

int RunPlanCommand(const PlanCommandArgs& args, const Scenario& sc, Evaluator* evaluator,
                   const std::function<void(const PlanProgress&)>& on_progress, Plan* plan_out) {
  const SolverOptions solver_options = SolverOptionsFor(sc.options);
  PlannerRunOptions run;
  run.time_limit_s = args.time_limit;
  run.max_expansions = args.max_expansions;
  const bool quiet = args.quiet;
  run.on_expansion = [quiet, on_progress](const PlanProgress& p) {
    if (!quiet) {
      std::fprintf(stderr,
                   "\rexpansions %d  tree %d  queue %d  best cost %.3f  solves %d (%.1f/s)  "
                   "elapsed %.1f s   ",
                   p.expansions, p.tree_size, p.queue_size, p.best_cost, p.solves,
                   p.elapsed_s > 0 ? p.solves / p.elapsed_s : 0.0, p.elapsed_s);
    }
    if (on_progress) on_progress(p);
  };
  Plan plan;
  if (!args.motion_of.empty()) {
    plan = ReadPlanFile(args.motion_of, sc);
    MCSP_THROW_UNLESS(plan.status == PlanStatus::kSolved && !plan.steps.empty(),
                      args.motion_of + ": status: not a plan found (its motion needs one)");
    plan.motion.clear();
  } else {
    plan = RunStancePlanner(args.planner, sc, evaluator, solver_options, run);
    plan.stats.fleet = evaluator->fleet_statistics();
    if (!quiet) std::fprintf(stderr, "\n");
    const PlanStatistics& st = plan.stats;
    std::printf(
        "%s: %s, %d steps, tree %d, %d expansions, %d solves (type 1/2/3: %d/%d/%d), "
        "%d screened, solve time %.2f s, wall time %.2f s\n",
        sc.name.c_str(), ToString(plan.status), st.steps, st.tree_size, st.expansions, st.solves(),
        st.solves_type1, st.solves_type2, st.solves_type3, st.screened, st.solve_time_s,
        st.wall_time_s);
    if (!plan.message.empty()) std::printf("%s\n", plan.message.c_str());
    std::fflush(stdout);
  }
  int rc = plan.status == PlanStatus::kSolved ? 0 : 1;
  if (rc == 0 && (args.motion || !args.motion_of.empty()))
    rc = SolveMotion(args, sc, solver_options.collision_margin, evaluator, &plan);
  if (plan_out) *plan_out = plan;
  if (!args.stats.empty()) WriteRunStatistics(args.stats, sc, plan);
  // The JSON of a run that found nothing is the path to the stance closest to the goal, its
  // status saying so, for the viewer; the plan file (--out) is only ever a plan found.
  if (!args.json.empty() && !plan.steps.empty()) WriteTextFile(args.json, PlanToJson(sc, plan));
  if (plan.status != PlanStatus::kSolved) return 1;
  if (!args.out.empty()) WritePlanFile(args.out, sc, plan);
  return rc;
}

}  // namespace mcsp

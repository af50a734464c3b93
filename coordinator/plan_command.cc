#include "coordinator/plan_command.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>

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

double PositiveSeconds(const std::string& name, const std::string& v) {
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  // An upper bound too (core/scenario.h): "inf" would be no limit said by accident.
  if (v.empty() || *end != '\0' || !(d > 0) || !(d <= kMaxTimeLimitS)) {
    throw InputError(name + " wants seconds in (0, " + std::to_string(int(kMaxTimeLimitS)) +
                     "], got '" + v + "'");
  }
  return d;
}

int Count(const std::string& name, const std::string& v, int min, int max) {
  char* end = nullptr;
  const long n = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || n < min || n > max)
    throw InputError(name + " wants a number in " + std::to_string(min) + ".." +
                     std::to_string(max) + ", got '" + v + "'");
  return static_cast<int>(n);
}

// Worker ids separated by commas, each non-empty; at most 1024 of them.
std::vector<std::string> WorkerIdList(const std::string& name, const std::string& v) {
  std::vector<std::string> ids;
  size_t start = 0;
  for (;;) {
    const size_t comma = v.find(',', start);
    const std::string id = v.substr(start, comma == std::string::npos ? comma : comma - start);
    if (id.empty())
      throw InputError(name + " wants worker ids separated by commas, got '" + v + "'");
    ids.push_back(id);
    if (ids.size() > 1024) throw InputError(name + ": more than 1024 worker ids");
    if (comma == std::string::npos) return ids;
    start = comma + 1;
  }
}

}  // namespace

void PrintPlanUsage(std::ostream& os, PlanCommand command) {
  if (command == PlanCommand::kPlan) {
    os << "usage: mcsp-plan SCENARIO [--in-process | --workers N [--tag T] [--domain D]]\n"
          "                 [--out PLAN.pb|PLAN.pbtxt] [--json PLAN.json] [--time-limit S]\n"
          "                 [--max-expansions N] [--planner continuous|discrete] [--quiet]\n"
          "  Plans a feasible sequence of stances (Algorithm 2 of Bouyarmane & Kheddar 2011).\n"
          "  By default it starts the DDS fleet on this machine — mcsp-coordinator, one\n"
          "  mcsp-agent per robot and N mcsp-solver workers — and stops it at the end.\n"
          "  --in-process   solve in this process instead, no DDS\n"
          "  --workers N    joint solver workers to start (default 1; 0: the agents alone)\n"
          "  --tag T        Discovery/Tag of the fleet (default: a fresh one), e.g. for a "
          "recorder\n"
          "  --domain D     DDS domain id (default 0)\n"
          "  --profile URI  CYCLONEDDS_URI for the fleet (default deploy/cyclonedds/loopback.xml)\n"
          "  --security DIR      DDS Security for the fleet, with the identities\n"
          "                      DIR/{coordinator,agent,solver}/ that\n"
          "                      deploy/security/make-security.sh DIR makes (or MCSP_SECURITY)\n"
          "  --verbose-workers   a log line per solve from every worker\n"
          "  --look-ahead N      idle workers solve up to N follow-up queries ahead (default 8)\n";
  } else {
    os << "usage: mcsp-coordinator SCENARIO [--out PLAN.pb|PLAN.pbtxt] [--json PLAN.json]\n"
          "                 [--domain D] [--tag T] [--plan-id ID] [--expect-workers N]\n"
          "                 [--request-timeout S] [--worker-wait S] [--time-limit S]\n"
          "                 [--max-expansions N] [--planner continuous|discrete] [--quiet]\n"
          "  Runs the stance search and sends its posture solves to the agents and joint solver\n"
          "  workers of the DDS domain (started separately, on any host).\n"
          "  --domain D, --tag T   DDS domain id and Discovery/Tag (CYCLONEDDS_URI: profile)\n"
          "  --plan-id ID          the plan's id on the wire (default <host>-<pid>-<time>)\n"
          "  --expect-workers N    start searching once N workers are ready (default 1)\n"
          "  --request-timeout S   reassign a request not answered in S s (default 60)\n"
          "  --worker-wait S       give up when no worker is there for S s (default 30)\n"
          "  --accept-workers ID,ID...   use only these workers (default: any on the tag)\n"
          "  --look-ahead N        idle workers solve up to N follow-up queries ahead (default 8,\n"
          "                        0: none); the plan is the same either way\n";
  }
  os << "  --planner P    continuous (Algorithm 2, default) or discrete (Algorithm 1 baseline)\n"
        "  --out FILE     write the plan, binary (.pb) or text (.pbtxt)\n"
        "  --json FILE    write the plan as JSON (viewer, scripts); when none is found, the\n"
        "                 path to the stance closest to the goal, with its status\n"
        "  --stats FILE.pbtxt   write the run's status and statistics, found or not\n"
        "  --time-limit S / --max-expansions N   override the scenario's limits\n"
        "  --quiet        no progress line on stderr\n"
        "  Exit 0: plan found and validated; 1: no plan within the limits; 2: bad input;\n"
        "  3: fleet failure (no workers, DDS error); 130: interrupted.\n";
}

bool ParsePlanArgs(int argc, char** argv, PlanCommand command, PlanCommandArgs* a) {
  const bool plan = command == PlanCommand::kPlan;
  const std::string me = plan ? "mcsp-plan: " : "mcsp-coordinator: ";
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw InputError(me + s + " needs a value");
      return argv[++i];
    };
    if (s == "-h" || s == "--help") {
      PrintPlanUsage(std::cout, command);
      std::exit(0);
    } else if (s == "--out") {
      a->out = value();
    } else if (s == "--json") {
      a->json = value();
    } else if (s == "--stats") {
      a->stats = value();
    } else if (s == "--time-limit") {
      a->time_limit = PositiveSeconds(me + "--time-limit", value());
    } else if (s == "--max-expansions") {
      a->max_expansions = Count(me + "--max-expansions", value(), 1, 1 << 30);
    } else if (s == "--planner") {
      a->planner = ParsePlannerKind(value(), me + "--planner");
    } else if (s == "--quiet") {
      a->quiet = true;
    } else if (s == "--domain") {
      a->domain = Count(me + "--domain", value(), 0, 232);
    } else if (s == "--tag") {
      a->tag = value();
      if (const transport::ConfigurationCheck check = transport::CheckTag(a->tag);
          !check.accepted())
        throw InputError(me + "--tag: " + check.message);
    } else if (plan && s == "--in-process") {
      a->in_process = true;
    } else if (plan && s == "--workers") {
      a->workers = Count(me + "--workers", value(), 0, 64);
    } else if (plan && s == "--profile") {
      a->profile = value();
    } else if (plan && s == "--security") {
      a->security = value();
    } else if (!plan && s == "--accept-workers") {
      a->accept_workers = WorkerIdList(me + "--accept-workers", value());
    } else if (plan && s == "--verbose-workers") {
      a->verbose_workers = true;
    } else if (!plan && s == "--plan-id") {
      a->plan_id = value();
    } else if (!plan && s == "--expect-workers") {
      a->expect_workers = Count(me + "--expect-workers", value(), 0, 1000);
    } else if (s == "--look-ahead") {
      a->look_ahead = Count(me + "--look-ahead", value(), 0, 1000);
    } else if (s == "--request-timeout") {
      a->request_timeout = PositiveSeconds(me + "--request-timeout", value());
    } else if (s == "--worker-wait") {
      a->worker_wait = PositiveSeconds(me + "--worker-wait", value());
    } else if (!s.empty() && s[0] == '-') {
      throw InputError(me + "unknown option " + s);
    } else if (a->scenario.empty()) {
      a->scenario = s;
    } else {
      throw InputError(me + "one scenario at a time");
    }
  }
  if (!a->out.empty() && !EndsWith(a->out, ".pb") && !EndsWith(a->out, ".pbtxt"))
    throw InputError(a->out + ": plan files end in .pb (binary) or .pbtxt (text)");
  // mcsp-plan checks the profile it hands its fleet (CYCLONEDDS_URI or --profile) itself.
  if (command == PlanCommand::kCoordinator) {
    if (const transport::ConfigurationCheck check = transport::CheckEnvironmentConfiguration();
        !check.accepted())
      throw InputError(me + check.message);
  }
  return !a->scenario.empty();
}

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
  Plan plan = RunStancePlanner(args.planner, sc, evaluator, solver_options, run);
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
  if (plan_out) *plan_out = plan;
  if (!args.stats.empty()) WriteRunStatistics(args.stats, sc, plan);
  // The JSON of a run that found nothing is the path to the stance closest to the goal, its
  // status saying so, for the viewer; the plan file (--out) is only ever a plan found.
  if (!args.json.empty() && !plan.steps.empty()) WriteTextFile(args.json, PlanToJson(sc, plan));
  if (plan.status != PlanStatus::kSolved) return 1;
  if (!args.out.empty()) WritePlanFile(args.out, sc, plan);
  return 0;
}

}  // namespace mcsp

// mcsp-plan SCENARIO: plans a stance sequence from the scenario's start to its goal and writes
// the plan. Exit status: 0 plan found, 1 no plan within the limits, 2 bad input.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "coordinator/best_first_stance_planner.h"
#include "coordinator/discrete_stance_planner.h"
#include "coordinator/in_process_evaluator.h"
#include "core/error.h"
#include "io/plan_io.h"
#include "io/scenario_loader.h"

namespace {

void PrintUsage(std::ostream& os) {
  os << "usage: mcsp-plan SCENARIO [--in-process] [--out PLAN.pb|PLAN.pbtxt] [--json PLAN.json]\n"
        "                 [--time-limit S] [--max-expansions N] [--planner continuous|discrete]\n"
        "                 [--quiet]\n"
        "  Plans a feasible sequence of stances (Algorithm 2 of Bouyarmane & Kheddar 2011).\n"
        "  --in-process   solve in this process (the only mode until the DDS fleet lands)\n"
        "  --planner P    continuous (Algorithm 2, default) or discrete (Algorithm 1 baseline)\n"
        "  --out FILE     write the plan, binary (.pb) or text (.pbtxt)\n"
        "  --json FILE    write the plan as JSON (viewer, scripts)\n"
        "  --time-limit S / --max-expansions N   override the scenario's limits\n"
        "  --quiet        no progress line on stderr\n"
        "  Exit 0: plan found and validated; 1: no plan within the limits; 2: bad input.\n";
}

struct Args {
  std::string scenario, out, json, planner = "continuous";
  double time_limit = 0.0;
  int max_expansions = 0;
  bool quiet = false;
};

bool ParseArgs(int argc, char** argv, Args* a) {
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&](const char* name) -> std::string {
      if (i + 1 >= argc)
        throw mcsp::InputError(std::string("mcsp-plan: ") + name + " needs a value");
      return argv[++i];
    };
    if (s == "-h" || s == "--help") {
      PrintUsage(std::cout);
      std::exit(0);
    } else if (s == "--in-process") {
    } else if (s == "--out") {
      a->out = value("--out");
    } else if (s == "--json") {
      a->json = value("--json");
    } else if (s == "--time-limit") {
      const std::string v = value("--time-limit");
      char* end = nullptr;
      a->time_limit = std::strtod(v.c_str(), &end);
      if (*end != '\0' || !(a->time_limit > 0))
        throw mcsp::InputError("mcsp-plan: --time-limit wants seconds > 0, got '" + v + "'");
    } else if (s == "--max-expansions") {
      const std::string v = value("--max-expansions");
      char* end = nullptr;
      a->max_expansions = static_cast<int>(std::strtol(v.c_str(), &end, 10));
      if (*end != '\0' || a->max_expansions <= 0)
        throw mcsp::InputError("mcsp-plan: --max-expansions wants a count > 0, got '" + v + "'");
    } else if (s == "--planner") {
      a->planner = value("--planner");
      if (a->planner != "continuous" && a->planner != "discrete") {
        throw mcsp::InputError("mcsp-plan: --planner wants continuous or discrete, got '" +
                               a->planner + "'");
      }
    } else if (s == "--quiet") {
      a->quiet = true;
    } else if (!s.empty() && s[0] == '-') {
      throw mcsp::InputError("mcsp-plan: unknown option " + s);
    } else if (a->scenario.empty()) {
      a->scenario = s;
    } else {
      throw mcsp::InputError("mcsp-plan: one scenario at a time");
    }
  }
  return !a->scenario.empty();
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  try {
    if (!ParseArgs(argc, argv, &args)) {
      PrintUsage(std::cerr);
      return 2;
    }
    const auto ends_with = [](const std::string& s, const std::string& x) {
      return s.size() >= x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
    };
    if (!args.out.empty() && !ends_with(args.out, ".pb") && !ends_with(args.out, ".pbtxt")) {
      throw mcsp::InputError(args.out + ": plan files end in .pb (binary) or .pbtxt (text)");
    }
    const mcsp::LoadedScenario loaded = mcsp::LoadScenarioFile(args.scenario);
    const mcsp::Scenario& sc = loaded.scenario;
    const mcsp::SolverOptions solver_options;
    mcsp::InProcessEvaluator evaluator(sc.system, solver_options);
    mcsp::PlannerRunOptions run;
    run.time_limit_s = args.time_limit;
    run.max_expansions = args.max_expansions;
    if (!args.quiet) {
      run.on_expansion = [](const mcsp::PlanProgress& p) {
        std::fprintf(stderr,
                     "\rexpansions %d  tree %d  queue %d  best cost %.3f  solves %d (%.1f/s)  "
                     "elapsed %.1f s   ",
                     p.expansions, p.tree_size, p.queue_size, p.best_cost, p.solves,
                     p.elapsed_s > 0 ? p.solves / p.elapsed_s : 0.0, p.elapsed_s);
      };
    }
    mcsp::Plan plan;
    if (args.planner == "discrete") {
      mcsp::DiscreteStancePlanner planner(sc, &evaluator, solver_options);
      plan = planner.Run(run);
    } else {
      mcsp::BestFirstStancePlanner planner(sc, &evaluator, solver_options);
      plan = planner.Run(run);
    }
    if (!args.quiet) std::fprintf(stderr, "\n");
    const mcsp::PlanStatistics& st = plan.stats;
    std::printf(
        "%s: %s, %d steps, tree %d, %d expansions, %d solves (type 1/2/3: %d/%d/%d), "
        "%d screened, solve time %.2f s, wall time %.2f s\n",
        sc.name.c_str(), mcsp::ToString(plan.status), st.steps, st.tree_size, st.expansions,
        st.solves(), st.solves_type1, st.solves_type2, st.solves_type3, st.screened,
        st.solve_time_s, st.wall_time_s);
    if (!plan.message.empty()) std::printf("%s\n", plan.message.c_str());
    if (plan.status != mcsp::PlanStatus::kSolved) return 1;
    if (!args.out.empty()) mcsp::WritePlanFile(args.out, sc, plan);
    if (!args.json.empty()) mcsp::WriteTextFile(args.json, mcsp::PlanToJson(sc, plan));
    return 0;
  } catch (const mcsp::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}

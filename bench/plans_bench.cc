// mcsp-bench-plans [SCENARIO...] [--planner continuous|discrete|both] [--time-limit S]:
// plans each scenario and prints one row per scenario and planner, beside the paper's Table I
// figures where the scenario is one of the paper's (N robots, dim C, steps, tree size, time).
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "coordinator/best_first_stance_planner.h"
#include "coordinator/discrete_stance_planner.h"
#include "coordinator/in_process_evaluator.h"
#include "core/error.h"
#include "io/scenario_loader.h"

namespace {

struct PaperRow {
  const char* figure;
  int robots, dim, steps, tree;
  double time_s;
};

// Table I of Bouyarmane & Kheddar (ICRA 2011), by our scenario names.
const std::map<std::string, PaperRow>& TableOne() {
  static const std::map<std::string, PaperRow> t = {
      {"biped_terrain", {"Fig. 5", 1, 46, 32, 51, 133}},
      {"dexterous_ball", {"Fig. 6", 5, 30, 17, 846, 830}},
      {"table_carry", {"Fig. 7", 3, 98, 26, 47, 318}},
      {"box_turn", {"Fig. 8", 2, 52, 24, 144, 230}},
      {"monkey_bars", {"Fig. 9", 1, 46, 33, 91, 750}},
  };
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> scenarios;
  std::string which = "both";
  double time_limit = 0.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--planner" && i + 1 < argc) {
      which = argv[++i];
    } else if (a == "--time-limit" && i + 1 < argc) {
      time_limit = std::atof(argv[++i]);
    } else if (a == "-h" || a == "--help") {
      std::printf(
          "usage: mcsp-bench-plans [SCENARIO...] [--planner continuous|discrete|both] "
          "[--time-limit S]\n  default scenarios: scenarios/biped_flat.pbtxt "
          "scenarios/biped_terrain.pbtxt\n");
      return 0;
    } else {
      scenarios.push_back(a);
    }
  }
  if (scenarios.empty()) {
    scenarios = {std::string(MCSP_SOURCE_DIR) + "/scenarios/biped_flat.pbtxt",
                 std::string(MCSP_SOURCE_DIR) + "/scenarios/biped_terrain.pbtxt"};
  }
  std::vector<std::string> planners;
  if (which == "continuous" || which == "both") planners.push_back("continuous");
  if (which == "discrete" || which == "both") planners.push_back("discrete");
  if (planners.empty()) {
    std::fprintf(stderr, "mcsp-bench-plans: --planner wants continuous, discrete or both\n");
    return 2;
  }
  std::printf("%-15s %-10s %-10s %3s %4s %5s %5s %6s %8s | %-6s %3s %4s %5s %5s %7s | %7s\n",
              "scenario", "planner", "status", "N", "dimC", "steps", "tree", "solves", "time s",
              "paper", "N", "dimC", "steps", "tree", "time s", "speedup");
  try {
    for (const std::string& path : scenarios) {
      const mcsp::Scenario sc = mcsp::LoadScenarioFile(path).scenario;
      int robots = 0;
      for (const mcsp::RobotModel& m : sc.system.robots()) {
        if (m.kind() != mcsp::RobotKind::kEnvironment) ++robots;
      }
      for (const std::string& p : planners) {
        const mcsp::SolverOptions options;
        mcsp::InProcessEvaluator evaluator(sc.system, options);
        mcsp::PlannerRunOptions run;
        run.time_limit_s = time_limit;
        mcsp::Plan plan;
        if (p == "discrete") {
          mcsp::DiscreteStancePlanner planner(sc, &evaluator, options);
          plan = planner.Run(run);
        } else {
          mcsp::BestFirstStancePlanner planner(sc, &evaluator, options);
          plan = planner.Run(run);
        }
        const mcsp::PlanStatistics& st = plan.stats;
        std::printf("%-15s %-10s %-10s %3d %4d %5d %5d %6d %8.1f", sc.name.c_str(), p.c_str(),
                    mcsp::ToString(plan.status), robots, sc.system.total_nv(), st.steps,
                    st.tree_size, st.solves(), st.wall_time_s);
        const auto it = TableOne().find(sc.name);
        if (it != TableOne().end()) {
          const PaperRow& r = it->second;
          std::printf(" | %-6s %3d %4d %5d %5d %7.0f | %6.1fx\n", r.figure, r.robots, r.dim,
                      r.steps, r.tree, r.time_s, r.time_s / st.wall_time_s);
        } else {
          std::printf(" | %-6s\n", "-");
        }
        std::fflush(stdout);
      }
    }
  } catch (const mcsp::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}

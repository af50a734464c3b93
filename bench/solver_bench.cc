// mcsp-bench-solver: time per inverse stance solve (the unit of work of the planner) for the
// three query types on the paper's systems. Ipopt iterations are reported as a counter.
// Run: build/bin/mcsp-bench-solver [--benchmark_filter=humanoid]
#include <benchmark/benchmark.h>

#include <string>

#include "io/scenario_loader.h"
#include "solver/inverse_stance_solver.h"

namespace mcsp {
namespace {

const Scenario& Biped() {
  static const Scenario sc =
      LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/biped_flat.pbtxt").scenario;
  return sc;
}

InverseStanceQuery HumanoidQuery(QueryType type) {
  const Scenario& sc = Biped();
  InverseStanceQuery q;
  q.type = type;
  q.stance = sc.start_stance;
  q.warm_start = sc.start_configuration;
  q.goal = sc.goal.configuration;
  q.weights = sc.options.weights;
  q.component = {1};
  const SurfacePair right = sc.start_stance.contacts()[0].pair;
  if (type == QueryType::kType2) q.removed = right;
  if (type == QueryType::kType3) {
    // From single support on the left foot, place the right foot again (the goal pulls it
    // forward).
    q.added = right;
    q.stance = sc.start_stance.Without(right);
  }
  return q;
}

void RunSolves(benchmark::State& state, const RobotSystem& system, const InverseStanceQuery& q) {
  InverseStanceSolver solver(system);
  int iterations = 0, solved = 0, runs = 0;
  for (auto _ : state) {
    const InverseStanceResult r = solver.Solve(q);
    iterations += r.iterations;
    solved += r.solved() ? 1 : 0;
    ++runs;
  }
  state.counters["ipopt_iterations"] = static_cast<double>(iterations) / std::max(1, runs);
  state.counters["solved"] = static_cast<double>(solved) / std::max(1, runs);
}

void BM_SolveHumanoid(benchmark::State& state, QueryType type) {
  RunSolves(state, Biped().system, HumanoidQuery(type));
}

BENCHMARK_CAPTURE(BM_SolveHumanoid, humanoid / type1, QueryType::kType1)
    ->Name("BM_Solve/humanoid/type1")
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK_CAPTURE(BM_SolveHumanoid, humanoid / type2, QueryType::kType2)
    ->Name("BM_Solve/humanoid/type2")
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK_CAPTURE(BM_SolveHumanoid, humanoid / type3, QueryType::kType3)
    ->Name("BM_Solve/humanoid/type3")
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);

}  // namespace
}  // namespace mcsp

BENCHMARK_MAIN();

// mcsp-bench-solver: time per inverse stance solve (the unit of work of the planner) for the
// three query types on the paper's systems. Ipopt iterations are reported as a counter.
// Run: build/bin/mcsp-bench-solver [--benchmark_filter=humanoid]
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "core/adjacency.h"
#include "core/contact_component.h"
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

const Scenario& Load(const std::string& name) {
  static std::map<std::string, Scenario> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    it =
        cache
            .emplace(name,
                     LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/" + name).scenario)
            .first;
  }
  return it->second;
}

// A coupled system (table or ball) at its start stance: type 1 as given; type 2 releases its
// first removable contact; type 3 adds back the first non-persistent contact of the start.
InverseStanceQuery CoupledQuery(const Scenario& sc, QueryType type) {
  InverseStanceQuery q;
  q.type = type;
  q.stance = sc.start_stance;
  q.warm_start = sc.start_configuration;
  // Type 1 is the start query: it looks for a posture near the start guess. The others pull
  // towards the scenario's goal, as the planner's queries do.
  q.goal = type != QueryType::kType1 && sc.goal.kind == Goal::Kind::kConfiguration
               ? sc.goal.configuration
               : sc.start_configuration;
  q.weights = sc.options.weights;
  q.persistent = sc.persistent;
  q.component = ContactComponents(sc.system, sc.start_stance)[0];
  const Adjacency adjacency(sc.system.CandidatePairs(), sc.persistent);
  const SurfacePair first = adjacency.RemovableContacts(sc.start_stance).front();
  if (type != QueryType::kType1) {
    // Start from the solved start so that every query type begins feasible.
    InverseStanceSolver solver(sc.system);
    InverseStanceQuery start = q;
    start.type = QueryType::kType1;
    start.goal = sc.start_configuration;  // the start posture: found near the guess
    q.warm_start = solver.Solve(start).q;
  }
  if (type == QueryType::kType2) q.removed = first;
  if (type == QueryType::kType3) {
    q.added = first;
    q.stance = sc.start_stance.Without(first);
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

void BM_SolveCoupled(benchmark::State& state, const char* scenario, QueryType type) {
  const Scenario& sc = Load(scenario);
  RunSolves(state, sc.system, CoupledQuery(sc, type));
}

// Named BM_Solve/<system>/<query type>, e.g. BM_Solve/humanoid/type3.
#define MCSP_SOLVE_BENCHMARK(fn, system, type, ...)   \
  BENCHMARK_CAPTURE(fn, system##_##type, __VA_ARGS__) \
      ->Name("BM_Solve/" #system "/" #type)           \
      ->Unit(benchmark::kMillisecond)

MCSP_SOLVE_BENCHMARK(BM_SolveHumanoid, humanoid, type1, QueryType::kType1);
MCSP_SOLVE_BENCHMARK(BM_SolveHumanoid, humanoid, type2, QueryType::kType2);
MCSP_SOLVE_BENCHMARK(BM_SolveHumanoid, humanoid, type3, QueryType::kType3);
MCSP_SOLVE_BENCHMARK(BM_SolveCoupled, table, type1, "table_carry.pbtxt", QueryType::kType1);
MCSP_SOLVE_BENCHMARK(BM_SolveCoupled, table, type2, "table_carry.pbtxt", QueryType::kType2);
MCSP_SOLVE_BENCHMARK(BM_SolveCoupled, table, type3, "table_carry.pbtxt", QueryType::kType3);
MCSP_SOLVE_BENCHMARK(BM_SolveCoupled, ball, type1, "dexterous_ball.pbtxt", QueryType::kType1);
MCSP_SOLVE_BENCHMARK(BM_SolveCoupled, ball, type2, "dexterous_ball.pbtxt", QueryType::kType2);
MCSP_SOLVE_BENCHMARK(BM_SolveCoupled, ball, type3, "dexterous_ball.pbtxt", QueryType::kType3);

}  // namespace
}  // namespace mcsp

BENCHMARK_MAIN();

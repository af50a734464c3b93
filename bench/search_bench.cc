// mcsp-bench-search: what the size of the environment costs the search, on the stepping-stones
// family (scenarios/generate_stepping_stones.py, generated at build time into
// build/stepping_stones): 10, 100, 1000 and 4000 stones around the same walk (the scenario
// loader takes at most 4096 surfaces).
//   BM_ExpansionCandidates/N/0  every candidate pair of a step's stance (the left sole on the
//                               start stone, the right lifted) made a query and
//                               screened (what an expansion cost before the surface index)
//   BM_ExpansionCandidates/N/1  the pairs with environment surfaces looked up in the index first
//   BM_SurfaceIndexBuild/N      building the index (once per planner)
//   BM_SolveOnField/N           one type 3 posture solve (the next stone), as the field grows
// Counters: candidates (pairs not in the stance), queries made, worth solving after the screen.
// Run: build/bin/mcsp-bench-search [--benchmark_filter=Expansion]
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "core/adjacency.h"
#include "core/surface_index.h"
#include "io/scenario_loader.h"
#include "solver/candidate_screen.h"
#include "solver/inverse_stance_solver.h"

namespace mcsp {
namespace {

const Scenario& Field(int stones) {
  static std::map<int, Scenario> cache;
  auto it = cache.find(stones);
  if (it == cache.end()) {
    const std::string file =
        std::string(MCSP_STONES_DIR) + "/stepping_stones_" + std::to_string(stones) + ".pbtxt";
    it = cache.emplace(stones, LoadScenarioFile(file).scenario).first;
  }
  return it->second;
}

// The right sole lifted off the start stone: single support, where a step begins.
Stance SingleSupport(const Scenario& sc) {
  return sc.start_stance.Without(sc.start_stance.contacts()[0].pair);
}

InverseStanceQuery Addition(const Scenario& sc, const SurfacePair& p) {
  InverseStanceQuery q;
  q.type = QueryType::kType3;
  q.stance = SingleSupport(sc);
  q.warm_start = sc.start_configuration;
  q.goal = sc.goal.configuration;
  q.weights = sc.options.weights;
  q.added = p;
  q.component = {*sc.system.FindRobot("hrp2")};
  return q;
}

void BM_ExpansionCandidates(benchmark::State& state) {
  const Scenario& sc = Field(static_cast<int>(state.range(0)));
  const bool indexed = state.range(1) != 0;
  const RobotSystem& sys = sc.system;
  const Adjacency adjacency(sys.CandidatePairs(), sc.persistent);
  const SurfaceIndex index(sys);
  const Stance stance = SingleSupport(sc);
  int candidates = 0, made = 0, worth = 0;
  for (auto _ : state) {
    candidates = made = worth = 0;
    ReachLookup reach(sys, index, stance, sc.start_configuration);
    for (const SurfacePair& p : adjacency.AdditionClasses(stance)) {
      ++candidates;
      // The planner's rule (coordinator/best_first_stance_planner.cc).
      if (indexed && !reach.MayReach(p)) continue;
      ++made;
      const InverseStanceQuery q = Addition(sc, p);
      if (ScreenQuery(sys, q).worth_solving()) ++worth;
    }
    benchmark::DoNotOptimize(worth);
  }
  state.counters["candidates"] = candidates;
  state.counters["queries"] = made;
  state.counters["worth_solving"] = worth;
}
BENCHMARK(BM_ExpansionCandidates)
    ->ArgsProduct({{10, 100, 1000, 4000}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

void BM_SurfaceIndexBuild(benchmark::State& state) {
  const Scenario& sc = Field(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const SurfaceIndex index(sc.system);
    benchmark::DoNotOptimize(index.size());
  }
}
BENCHMARK(BM_SurfaceIndexBuild)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(4000)
    ->Unit(benchmark::kMicrosecond);

void BM_SolveOnField(benchmark::State& state) {
  const Scenario& sc = Field(static_cast<int>(state.range(0)));
  const RobotSystem& sys = sc.system;
  // The right sole from the start stone to the next one ahead, the left staying.
  const SurfacePair right = sc.start_stance.contacts()[0].pair;
  InverseStanceQuery q = Addition(sc, sys.MakePair(right.s1, *sys.FindSurface("field/s_1_0")));
  InverseStanceSolver solver(sys, SolverOptionsFor(sc.options));
  int iterations = 0;
  bool solved = true;
  for (auto _ : state) {
    const InverseStanceResult r = solver.Solve(q);
    iterations = r.iterations;
    solved = solved && r.solved();
  }
  state.counters["iterations"] = iterations;
  state.counters["solved"] = solved ? 1 : 0;
}
BENCHMARK(BM_SolveOnField)->Arg(10)->Arg(100)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mcsp

BENCHMARK_MAIN();

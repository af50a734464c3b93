// mcsp-bench-solver: time per inverse stance solve (the unit of work of the planner) for the
// three query types on the paper's systems, and on the humanoid with its primitives made convex
// hulls (humanoid_hulls: what mesh geometry costs), with the default solver set-up and the two
// it is compared with (/mumps, /differences; kSetups). Ipopt iterations are a counter.
// Run: build/bin/mcsp-bench-solver [--benchmark_filter=humanoid]
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "core/adjacency.h"
#include "core/contact_component.h"
#include "io/convex_hull_builder.h"
#include "io/scenario_loader.h"
#include "solver/heap_reuse.h"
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

// The points a mesh of the primitive would have: a box's corners, 24 points round each end of a
// cylinder, a sphere's 62 points on rings of latitude.
std::vector<Vector3> PrimitivePoints(const CollisionGeometry& g) {
  std::vector<Vector3> out;
  switch (g.shape) {
    case CollisionGeometry::Shape::kBox:
      for (double x : {-0.5, 0.5})
        for (double y : {-0.5, 0.5})
          for (double z : {-0.5, 0.5}) out.push_back(Vector3(x, y, z).cwiseProduct(g.size));
      break;
    case CollisionGeometry::Shape::kCylinder:
      for (int k = 0; k < 24; ++k) {
        const double a = 2 * M_PI * k / 24;
        for (double z : {-0.5, 0.5}) {
          out.push_back(
              Vector3(g.size.x() * std::cos(a), g.size.x() * std::sin(a), z * g.size.y()));
        }
      }
      break;
    case CollisionGeometry::Shape::kSphere:
      out.push_back(Vector3(0, 0, g.size.x()));
      out.push_back(Vector3(0, 0, -g.size.x()));
      for (int ring = 1; ring < 6; ++ring) {
        const double polar = M_PI * ring / 6;
        for (int k = 0; k < 12; ++k) {
          const double a = 2 * M_PI * k / 12;
          out.push_back(g.size.x() * Vector3(std::sin(polar) * std::cos(a),
                                             std::sin(polar) * std::sin(a), std::cos(polar)));
        }
      }
      break;
    case CollisionGeometry::Shape::kConvex:
      out = g.hull->vertices;
      break;
  }
  return out;
}

// The same system with every primitive of the robots (not the environment) made a convex hull
// of a mesh of it: what mesh geometry costs, on one robot and one query.
const Scenario& WithHulls(const Scenario& sc) {
  static std::map<const Scenario*, Scenario> cache;
  auto it = cache.find(&sc);
  if (it != cache.end()) return it->second;
  std::vector<RobotModel> robots;
  for (const RobotModel& m : sc.system.robots()) {
    std::vector<Body> bodies = m.bodies();
    if (m.kind() != RobotKind::kEnvironment) {
      for (Body& b : bodies) {
        for (CollisionGeometry& g : b.geometries) {
          g.hull = std::make_shared<const ConvexHull>(
              BuildConvexHull(PrimitivePoints(g), HullOptions{}, b.name).hull);
          g.shape = CollisionGeometry::Shape::kConvex;
        }
      }
    }
    robots.emplace_back(m.name(), m.kind(), std::move(bodies), m.base_placement());
  }
  Scenario copy = sc;
  copy.system = RobotSystem(std::move(robots), sc.system.surfaces());
  return cache.emplace(&sc, std::move(copy)).first->second;
}

// The solver set-ups compared: the default (own KKT factorization, L-BFGS), MUMPS for the KKT
// systems (what the default replaced), and Newton steps on differences of the gradient.
struct Setup {
  const char* suffix;
  KktSolver kkt;
  HessianSource hessian;
  LbfgsSystem lbfgs = LbfgsSystem::kLowRankUpdate;
};
constexpr Setup kSetups[] = {
    {"", KktSolver::kAuto, HessianSource::kLimitedMemory},
    {"/mumps", KktSolver::kMumps, HessianSource::kLimitedMemory},
    {"/differences", KktSolver::kAuto, HessianSource::kDifferences},
    {"/extended", KktSolver::kAuto, HessianSource::kLimitedMemory, LbfgsSystem::kExtended},
};

void RunSolves(benchmark::State& state, const RobotSystem& system, const InverseStanceQuery& q,
               const Setup& setup) {
  SolverOptions options;
  options.kkt_solver = setup.kkt;
  options.hessian = setup.hessian;
  options.lbfgs_system = setup.lbfgs;
  InverseStanceSolver solver(system, options);
  int iterations = 0, solved = 0, runs = 0;
  SolveProfile total;
  for (auto _ : state) {
    const InverseStanceResult r = solver.Solve(q);
    iterations += r.iterations;
    solved += r.solved() ? 1 : 0;
    ++runs;
    total.ipopt_s += solver.last_profile().ipopt_s;
    total.linear_algebra_s += solver.last_profile().linear_algebra_s;
    total.evaluation_s += solver.last_profile().evaluation_s;
  }
  state.counters["ipopt_iterations"] = static_cast<double>(iterations) / std::max(1, runs);
  state.counters["solved"] = static_cast<double>(solved) / std::max(1, runs);
  // Shares of Ipopt's time: its KKT linear algebra, and the problem's evaluations.
  if (total.ipopt_s > 0.0) {
    state.counters["kkt_share"] = total.linear_algebra_s / total.ipopt_s;
    state.counters["eval_share"] = total.evaluation_s / total.ipopt_s;
  }
}

// BM_Solve/<system>/<query type>[/<set-up>], e.g. BM_Solve/humanoid/type3/mumps.
void RegisterSolveBenchmarks() {
  const std::pair<const char*, QueryType> types[] = {
      {"type1", QueryType::kType1}, {"type2", QueryType::kType2}, {"type3", QueryType::kType3}};
  for (const Setup& setup : kSetups) {
    for (const auto& [type_name, type] : types) {
      const std::string tail = std::string("/") + type_name + setup.suffix;
      const QueryType t = type;
      benchmark::RegisterBenchmark(("BM_Solve/humanoid" + tail).c_str(),
                                   [t, &setup](benchmark::State& state) {
                                     RunSolves(state, Biped().system, HumanoidQuery(t), setup);
                                   })
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("BM_Solve/humanoid_hulls" + tail).c_str(),
                                   [t, &setup](benchmark::State& state) {
                                     RunSolves(state, WithHulls(Biped()).system, HumanoidQuery(t),
                                               setup);
                                   })
          ->Unit(benchmark::kMillisecond);
      for (const auto& [system, file] :
           {std::pair{"table", "table_carry.pbtxt"}, std::pair{"ball", "dexterous_ball.pbtxt"}}) {
        const char* scenario = file;
        benchmark::RegisterBenchmark((std::string("BM_Solve/") + system + tail).c_str(),
                                     [t, &setup, scenario](benchmark::State& state) {
                                       const Scenario& sc = Load(scenario);
                                       RunSolves(state, sc.system, CoupledQuery(sc, t), setup);
                                     })
            ->Unit(benchmark::kMillisecond);
      }
    }
  }
}

}  // namespace
}  // namespace mcsp

int main(int argc, char** argv) {
  mcsp::KeepFreedHeapForReuse();  // as the solving processes do
  mcsp::RegisterSolveBenchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

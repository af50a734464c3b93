#include "solver/inverse_stance_solver.h"

#include <chrono>

#include "solver/internal/ipopt_adapter.h"
#include "solver/inverse_stance_problem.h"

namespace mcsp {

const char* ToString(InverseStanceStatus s) {
  switch (s) {
    case InverseStanceStatus::kSolved:
      return "solved";
    case InverseStanceStatus::kInfeasible:
      return "infeasible";
    case InverseStanceStatus::kIterationLimit:
      return "iteration limit";
    case InverseStanceStatus::kTimeLimit:
      return "time limit";
    case InverseStanceStatus::kNumericalTrouble:
      return "numerical trouble";
    case InverseStanceStatus::kInvalid:
      return "invalid";
  }
  return "?";
}

InverseStanceSolver::InverseStanceSolver(const RobotSystem& system, const SolverOptions& options)
    : system_(system),
      options_(options),
      runner_(std::make_unique<internal::IpoptRunner>(options)) {}

InverseStanceSolver::~InverseStanceSolver() = default;

InverseStanceResult InverseStanceSolver::Solve(const InverseStanceQuery& query) {
  const auto start = std::chrono::steady_clock::now();
  InverseStanceProblem problem(system_, query, options_, nullptr, {});
  const internal::IpoptOutcome out = runner_->Run(&problem);

  InverseStanceResult result;
  result.status = out.mapped;
  result.ipopt_status = out.status;
  result.iterations = out.iterations;
  result.cost = out.cost;
  result.q = problem.ConfigurationAt(out.x);
  result.force_stance = problem.force_stance();
  result.forces = problem.ForcesAt(out.x);
  result.geometry = query.stance;
  if (query.type == QueryType::kType3) {
    result.added_placement = problem.PlacementAt(out.x);
    result.geometry = query.stance.With(Contact{query.added, result.added_placement});
  }
  if (result.solved()) {
    ValidationInput in;
    in.geometry = &result.geometry;
    in.forces = &result.force_stance;
    in.contact_forces = &result.forces;
    in.q = &result.q;
    in.robots = query.component;
    const ValidationReport rep = Validate(system_, in, tolerances_);
    if (!rep.ok) {
      result.status = InverseStanceStatus::kInvalid;
      result.message = rep.failures.front();
    }
  }
  result.solve_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace mcsp

// InverseStanceSolver: the paper's FindBestConfig. Solve(query) builds the inverse stance
// problem of the query's component, runs Ipopt from the warm start, and checks the answer with
// the independent validator. Expected failures are status values, never exceptions; malformed
// queries (sizes, NaN, unknown pairs) throw InputError.
//
// Not thread-safe, and never run two solvers in one process at once: Ipopt 3.11 with Debian's
// sequential MUMPS keeps global state. Use processes for parallelism.
#pragma once

#include <memory>

#include "core/inverse_stance_query.h"
#include "core/validator.h"
#include "solver/solver_options.h"

namespace mcsp {

namespace internal {
class IpoptRunner;
}
class CollisionModel;
class FclCollisionChecker;

// Where the last Solve's time went, summed over its collision rounds (mcsp-bench-solver).
struct SolveProfile {
  double ipopt_s = 0.0;           // Ipopt's algorithm, wall time
  double linear_algebra_s = 0.0;  // of which its KKT factorizations and solves
  double evaluation_s = 0.0;      // of which the problem's values and derivatives
};

class InverseStanceSolver {
 public:
  InverseStanceSolver(const RobotSystem& system, const SolverOptions& options = SolverOptions());
  ~InverseStanceSolver();

  InverseStanceResult Solve(const InverseStanceQuery& query);

  const SolverOptions& options() const { return options_; }
  const ValidationTolerances& tolerances() const { return tolerances_; }
  const SolveProfile& last_profile() const { return profile_; }

 private:
  const RobotSystem& system_;
  SolverOptions options_;
  ValidationTolerances tolerances_;
  SolveProfile profile_;
  std::unique_ptr<internal::IpoptRunner> runner_;
  // For queries to_convergence, made on first use.
  std::unique_ptr<internal::IpoptRunner> converging_runner_;
  std::unique_ptr<CollisionModel> collision_model_;  // null when collisions are ignored
  std::unique_ptr<FclCollisionChecker> checker_;
};

}  // namespace mcsp

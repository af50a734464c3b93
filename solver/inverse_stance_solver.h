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

class InverseStanceSolver {
 public:
  InverseStanceSolver(const RobotSystem& system, const SolverOptions& options = SolverOptions());
  ~InverseStanceSolver();

  InverseStanceResult Solve(const InverseStanceQuery& query);

  const SolverOptions& options() const { return options_; }
  const ValidationTolerances& tolerances() const { return tolerances_; }

 private:
  const RobotSystem& system_;
  SolverOptions options_;
  ValidationTolerances tolerances_;
  std::unique_ptr<internal::IpoptRunner> runner_;
  std::unique_ptr<CollisionModel> collision_model_;  // null when collisions are ignored
  std::unique_ptr<FclCollisionChecker> checker_;
};

}  // namespace mcsp

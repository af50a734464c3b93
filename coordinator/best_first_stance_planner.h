// BestFirstStancePlanner: the paper's Algorithm 2. Solve the start (type 1); then repeatedly
// pop the stance of lowest cost f and expand it: one type 2 query per removable contact (Adj-)
// and one type 3 query per surface pair not yet in contact (Adj+/~sigma). A feasible result is
// kept if DISTANCE(sigma', V) > epsilon; the search stops when DISTANCE(sigma_goal, V) < delta,
// when the queue is empty, or at the time or expansion limit. The queries of one expansion go
// to the Evaluator together and their results are merged in candidate order, so the plan does
// not depend on the order results arrive in. See stance_distance.h and planning_goal.h for the
// metric and the cost the paper leaves open.
#pragma once

#include <functional>
#include <memory>

#include "coordinator/evaluator.h"
#include "coordinator/planning_goal.h"
#include "coordinator/stance_tree.h"
#include "core/plan.h"
#include "core/scenario.h"
#include "core/validator.h"
#include "solver/solver_options.h"

namespace mcsp {

class BestFirstStancePlanner {
 public:
  // solver_options: the collision margin the validator applies to each plan step.
  BestFirstStancePlanner(const Scenario& scenario, Evaluator* evaluator,
                         const SolverOptions& solver_options);
  ~BestFirstStancePlanner();

  Plan Run(const PlannerRunOptions& options);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Checks every step of a plan with the independent validator (collision distances by
// IndependentCollisionChecker's second path through FCL when margin >= 0) and that consecutive
// stances differ by exactly one contact. The report holds the worst value of each residual over all
// steps and every failure, prefixed by its step.
ValidationReport ValidatePlanSteps(const RobotSystem& system, const Plan& plan,
                                   double collision_margin);

}  // namespace mcsp

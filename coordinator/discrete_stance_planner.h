// DiscreteStancePlanner: the paper's Algorithm 1 (Hauser et al.'s approach), the baseline the
// continuous planner is compared with. Contacts come from a finite set E_finite: for each
// candidate surface pair, placements on a grid over the other surface (step
// PlannerOptions::discrete_grid_step) with the bearer polygon inside, at the orientations the
// start and goal use for that pair (0 otherwise). The queue holds transitions
// (sigma_current, sigma_adjacent, cost); the lowest is popped and its transition configuration
// sought with a type 2 query (a removal; or, for an addition at its fixed placement,
// sigma ∪ {c} with c carrying no force). A failed transition goes back with its cost increased
// by discrete_cost_increment. The cost of a stance is the distance of each robot's mean contact
// point to the goal stance's, plus 0.1 per contact more or fewer than the goal's.
#pragma once

#include <memory>

#include "coordinator/best_first_stance_planner.h"

namespace mcsp {

class DiscreteStancePlanner {
 public:
  DiscreteStancePlanner(const Scenario& scenario, Evaluator* evaluator,
                        const SolverOptions& solver_options);
  ~DiscreteStancePlanner();
  Plan Run(const PlannerRunOptions& options);
  // Number of contacts in E_finite (for reports).
  int FiniteContactCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mcsp

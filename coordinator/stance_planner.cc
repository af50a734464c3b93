#include "coordinator/stance_planner.h"

#include "coordinator/best_first_stance_planner.h"
#include "coordinator/discrete_stance_planner.h"
#include "core/error.h"

namespace mcsp {

const char* ToString(PlannerKind kind) {
  return kind == PlannerKind::kDiscrete ? "discrete" : "continuous";
}

PlannerKind ParsePlannerKind(const std::string& name, const std::string& flag) {
  for (PlannerKind k : {PlannerKind::kContinuous, PlannerKind::kDiscrete})
    if (name == ToString(k)) return k;
  throw InputError(flag + " wants continuous or discrete, got '" + name + "'");
}

Plan RunStancePlanner(PlannerKind kind, const Scenario& scenario, Evaluator* evaluator,
                      const SolverOptions& solver_options, const PlannerRunOptions& run) {
  if (kind == PlannerKind::kDiscrete)
    return DiscreteStancePlanner(scenario, evaluator, solver_options).Run(run);
  return BestFirstStancePlanner(scenario, evaluator, solver_options).Run(run);
}

}  // namespace mcsp

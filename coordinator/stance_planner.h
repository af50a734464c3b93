// Which search plans a scenario: Algorithm 2 (BestFirstStancePlanner, continuous contact
// placements) or Algorithm 1 (DiscreteStancePlanner, the baseline over a finite contact set).
// Commands and benchmarks choose by this enum, parsed once from their --planner flag.
#pragma once

#include <string>

#include "coordinator/evaluator.h"
#include "coordinator/stance_tree.h"
#include "core/plan.h"
#include "core/scenario.h"
#include "solver/solver_options.h"

namespace mcsp {

enum class PlannerKind { kContinuous, kDiscrete };

// "continuous" or "discrete", as the flag and Plan::planner spell it.
const char* ToString(PlannerKind kind);

// Throws InputError "<flag> wants continuous or discrete, got '<name>'".
PlannerKind ParsePlannerKind(const std::string& name, const std::string& flag);

// Plans the scenario with the chosen search; solver_options as the planners take them.
Plan RunStancePlanner(PlannerKind kind, const Scenario& scenario, Evaluator* evaluator,
                      const SolverOptions& solver_options, const PlannerRunOptions& run);

}  // namespace mcsp

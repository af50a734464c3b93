#include "coordinator/in_process_evaluator.h"

namespace mcsp {

InProcessEvaluator::InProcessEvaluator(const RobotSystem& system, const SolverOptions& options)
    : solver_(system, options) {}

std::vector<InverseStanceResult> InProcessEvaluator::Evaluate(
    const std::vector<InverseStanceQuery>& queries, const EvaluationHints&) {
  std::vector<InverseStanceResult> out;
  out.reserve(queries.size());
  for (const InverseStanceQuery& q : queries) out.push_back(solver_.Solve(q));
  return out;
}

}  // namespace mcsp

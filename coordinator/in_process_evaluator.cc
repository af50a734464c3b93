#include "coordinator/in_process_evaluator.h"

namespace mcsp {

InProcessEvaluator::InProcessEvaluator(const RobotSystem& system, const SolverOptions& options)
    : solver_(system, options) {}

std::vector<InverseStanceResult> InProcessEvaluator::Evaluate(
    const std::vector<InverseStanceQuery>& queries, const EvaluationHints& hints) {
  std::vector<InverseStanceResult> out;
  out.reserve(queries.size());
  for (const InverseStanceQuery& q : queries) {
    if (std::chrono::steady_clock::now() >= hints.deadline) {
      InverseStanceResult late;
      late.status = InverseStanceStatus::kTimeLimit;
      late.message = "the run's time limit passed before this query was solved";
      out.push_back(late);
      continue;
    }
    out.push_back(solver_.Solve(q));
  }
  return out;
}

}  // namespace mcsp

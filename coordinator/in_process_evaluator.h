// Solves queries one at a time in this process. Ipopt 3.11 with Debian's sequential MUMPS is
// not thread-safe, so there is no thread pool here: processes (the DDS fleet) use many cores.
#pragma once

#include "coordinator/evaluator.h"
#include "solver/inverse_stance_solver.h"

namespace mcsp {

class InProcessEvaluator : public Evaluator {
 public:
  InProcessEvaluator(const RobotSystem& system, const SolverOptions& options);
  using Evaluator::Evaluate;
  // Solves every query in order; hints are ignored (one process has no idle workers).
  std::vector<InverseStanceResult> Evaluate(const std::vector<InverseStanceQuery>& queries,
                                            const EvaluationHints& hints) override;

 private:
  InverseStanceSolver solver_;
};

}  // namespace mcsp

// Solves queries one at a time in this process. Ipopt 3.11 with Debian's sequential MUMPS is
// not thread-safe, so there is no thread pool here: processes (the DDS fleet) use many cores.
#pragma once

#include "coordinator/evaluator.h"
#include "solver/inverse_stance_solver.h"

namespace mcsp {

class InProcessEvaluator : public Evaluator {
 public:
  InProcessEvaluator(const RobotSystem& system, const SolverOptions& options);
  std::vector<InverseStanceResult> Evaluate(
      const std::vector<InverseStanceQuery>& queries) override;

 private:
  InverseStanceSolver solver_;
};

}  // namespace mcsp

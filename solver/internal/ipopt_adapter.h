// Private: runs an InverseStanceProblem through Ipopt 3.11. The only file that includes Ipopt;
// never included by a public header. Every Ipopt option mcsp sets is set here.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "solver/inverse_stance_problem.h"
#include "solver/solver_options.h"

namespace mcsp::internal {

struct IpoptOutcome {
  int status = 0;  // Ipopt::ApplicationReturnStatus
  InverseStanceStatus mapped = InverseStanceStatus::kNumericalTrouble;
  Eigen::VectorXd x;
  double cost = 0.0;
  int iterations = 0;
  // Wall time of the run by Ipopt's own timers (its clock is the monotonic one, see the .cc):
  // the whole algorithm and its linear algebra (symbolic and numeric factorizations, solves);
  // and the time spent in the problem's callbacks (cost, constraints, derivatives).
  double algorithm_s = 0.0;
  double linear_algebra_s = 0.0;
  double evaluation_s = 0.0;
};

class IpoptRunner {
 public:
  explicit IpoptRunner(const SolverOptions& options);
  ~IpoptRunner();
  IpoptOutcome Run(InverseStanceProblem* problem);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mcsp::internal

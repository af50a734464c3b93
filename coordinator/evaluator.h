// The Evaluator seam: the planner hands the candidate queries of one expansion over together
// and gets one result per query back, in the same order. The in-process evaluator solves them
// here; the DDS evaluator sends them to agents and joint solver workers. Results must depend on
// the query alone, so that every evaluator gives the same plan.
#pragma once

#include <vector>

#include "solver/inverse_stance_query.h"

namespace mcsp {

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  virtual std::vector<InverseStanceResult> Evaluate(
      const std::vector<InverseStanceQuery>& queries) = 0;
};

}  // namespace mcsp

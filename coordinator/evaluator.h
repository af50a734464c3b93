// The Evaluator seam: the planner hands the candidate queries of one expansion over together
// and gets one result per query back, in the same order. The in-process evaluator solves them
// here; the DDS evaluator sends them to agents and joint solver workers. Results must depend on
// the query alone, so that every evaluator gives the same plan.
#pragma once

#include <functional>
#include <vector>

#include "solver/inverse_stance_query.h"

namespace mcsp {

// What the planner may ask next. follow_up(i, result) returns the queries the planner would
// send if it expanded the stance that the solved result of query i produces. An evaluator with
// idle workers may solve them ahead of time: a result is a pure function of its query, so an
// answer computed early is the answer, and the plan does not change.
struct EvaluationHints {
  std::function<std::vector<InverseStanceQuery>(size_t index, const InverseStanceResult& result)>
      follow_up;
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  virtual std::vector<InverseStanceResult> Evaluate(const std::vector<InverseStanceQuery>& queries,
                                                    const EvaluationHints& hints) = 0;
  std::vector<InverseStanceResult> Evaluate(const std::vector<InverseStanceQuery>& queries) {
    return Evaluate(queries, EvaluationHints{});
  }
};

}  // namespace mcsp

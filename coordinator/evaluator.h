// The Evaluator seam: the planner hands the candidate queries of one expansion over together
// and gets one result per query back, in the same order. The in-process evaluator solves them
// here; the DDS evaluator sends them to agents and joint solver workers. Results must depend on
// the query alone, so that every evaluator gives the same plan.
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <vector>

#include "core/inverse_stance_query.h"
#include "core/plan.h"

namespace mcsp {

// What the planner may ask next. follow_up(i, result) gives the queries the planner would send
// if it expanded the stance that the solved result of query i produces, with that stance's
// queue cost; the planner expands next the cheapest of those stances and of its queue, whose
// best cost is next_cost. An evaluator with idle workers may solve follow-ups ahead of time,
// cheapest first: a result is a pure function of its query, so an answer computed early is the
// answer, and the plan does not change.
struct FollowUp {
  double cost = 0.0;
  std::vector<InverseStanceQuery> queries;
  // The follow-ups of an answer to queries[i], as EvaluationHints::follow_up gives those of the
  // expansion's own answers: an evaluator may guess further along the path the search is
  // likely to take (empty: no deeper guesses).
  std::function<FollowUp(size_t index, const InverseStanceResult& result)> next;
};
struct EvaluationHints {
  std::function<FollowUp(size_t index, const InverseStanceResult& result)> follow_up;
  double next_cost = 0.0;  // the queue's best cost before this expansion's results
  // The stances waiting in the queue, cheapest first (ties: the older): queued(k) is the k-th
  // one's queue cost and the queries its expansion would send, none past the end. Unless this
  // expansion yields a cheaper stance they are expanded next, in this order, so a fleet with
  // more workers than the expansion needs solves them ahead; the search still takes every
  // answer in its own order (issue 19: speculative expansion of the k best stances).
  std::function<std::optional<FollowUp>(size_t k)> queued;
  // The run's time limit: queries not answered by then come back as kTimeLimit, so that one
  // expansion cannot overrun the limit by its whole batch.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  virtual std::vector<InverseStanceResult> Evaluate(const std::vector<InverseStanceQuery>& queries,
                                                    const EvaluationHints& hints) = 0;
  std::vector<InverseStanceResult> Evaluate(const std::vector<InverseStanceQuery>& queries) {
    return Evaluate(queries, EvaluationHints{});
  }
  // What a fleet's scheduler did so far; none for an evaluator that solves in-process.
  virtual std::optional<FleetStatistics> fleet_statistics() const { return std::nullopt; }
};

}  // namespace mcsp

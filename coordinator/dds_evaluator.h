// The Evaluator seam over DDS: one expansion's queries become solve requests, each assigned to
// a worker that can serve it — a single-robot component to that robot's agent, a coupled one
// to a joint solver worker, any free worker as overflow — with at most `capacity` requests in
// flight per worker, and only to a worker whose request reader is matched. A request is
// reassigned when its worker's lease is lost, when the worker restarts (a new incarnation), or
// when it is not answered within the request timeout. The first valid result per request id
// wins; results are returned in query order, so the search is the same as in-process.
// Workers left idle by a small expansion solve ahead: the follow-up queries of each result as
// it arrives (EvaluationHints), at lower priority than the expansion's own, then the
// expansions of the next stances in the queue, in queue order. Their answers are
// kept by query fingerprint; when the planner asks one of them, it is answered from there, or
// waits for the solve already under way. The plan does not change: a result depends on its
// query alone.
// A result is valid when it comes from the participant the request was assigned to (by its DDS
// identity, not by what the sample says), answers a request of this plan, and fits the robot
// system (transport/message_checks.h); anything else is logged and dropped. A worker id is
// held by the participant that announced it: another's status or dispose under it is ignored
// while that participant lives.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "coordinator/evaluator.h"
#include "coordinator/fleet_channel.h"
#include "core/log_level.h"

namespace mcsp {

struct DdsEvaluatorOptions {
  std::string plan_id;
  double request_timeout_s = 60.0;  // an unanswered request moves to another worker
  double worker_wait_s = 30.0;      // how long to wait for any worker before giving up
  std::function<bool()> stop;       // polled; true aborts with EvaluationInterrupted
  std::function<void(const std::string&)> log;
  LogLevel log_level = LogLevel::kInfo;  // what of it reaches log (core/log_level.h)
  int max_speculative = 8;  // look-ahead solves outstanding at once; 0 turns look-ahead off
  // Queued stances (EvaluationHints::queued) whose expansions idle workers solve ahead, after
  // the cheapest child's follow-ups; 0: none.
  int queued_look_ahead = 0;
  // How far along the likely path look-ahead guesses: 1, the cheapest child's expansion; 2,
  // also the cheapest stance that guess yields (FollowUp::next); and so on.
  int look_ahead_depth = 1;
  size_t cache_entries = 4096;  // answers kept for queries asked again or solved ahead
  // The worker ids this plan may use; empty: any that announces itself. mcsp-plan names the
  // workers it started, so a stranger on the tag is never handed a request.
  std::set<std::string> accepted_workers;
  size_t max_workers = 1024;  // worker ids known at once
};

class EvaluationInterrupted : public std::runtime_error {
 public:
  explicit EvaluationInterrupted(const std::string& what) : std::runtime_error(what) {}
};

class DdsEvaluator : public Evaluator {
 public:
  // The channel is the bus and the clock (coordinator/fleet_channel.h); it outlives this.
  DdsEvaluator(FleetChannel* channel, const RobotSystem& system, DdsEvaluatorOptions options);
  ~DdsEvaluator() override;
  using Evaluator::Evaluate;
  std::vector<InverseStanceResult> Evaluate(const std::vector<InverseStanceQuery>& queries,
                                            const EvaluationHints& hints) override;
  // Waits until at least `count` workers are known and matched, or the timeout; returns
  // whether they are.
  bool WaitForWorkers(int count, double timeout_s);
  const FleetStatistics& stats() const;
  std::optional<FleetStatistics> fleet_statistics() const override { return stats(); }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mcsp

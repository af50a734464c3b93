// What both planners share: the tree (V, E) of stances with their transition steps, the start
// (a type 1 query for every robot at once, near the start guess), and the end of a run (the
// path extracted, every step through the validator, the statistics filled in).
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "coordinator/evaluator.h"
#include "core/plan.h"
#include "core/scenario.h"
#include "solver/solver_options.h"

namespace mcsp {

struct PlanProgress {
  int expansions = 0;
  int tree_size = 0;
  int queue_size = 0;
  double best_cost = 0.0;
  int solves = 0;
  double elapsed_s = 0.0;
};

struct PlannerRunOptions {
  double time_limit_s = 0.0;                              // 0: the scenario's
  int max_expansions = 0;                                 // 0: the scenario's
  std::function<void(const PlanProgress&)> on_expansion;  // progress reports, may be empty
};

struct RunLimits {
  double time_limit_s = 0.0;
  int max_expansions = 0;
  // started + time_limit_s, the limit clamped to (0, kMaxTimeLimitS] first: an overflowed
  // deadline would lie in the past.
  std::chrono::steady_clock::time_point Deadline(
      std::chrono::steady_clock::time_point started) const;
};
// The run's limits: the options' where given, else the scenario's.
RunLimits ResolveLimits(const Scenario& scenario, const PlannerRunOptions& options);

struct StanceTreeNode {
  PlanStep step;
  int parent = -1;
  double cost = 0.0;
  int stage = 0;  // guide stages passed on the way here (PlanningGoal::Advance)
};

class StanceTree {
 public:
  int Add(StanceTreeNode node);
  const StanceTreeNode& node(int id) const { return nodes_.at(static_cast<size_t>(id)); }
  const std::vector<StanceTreeNode>& nodes() const { return nodes_; }
  int size() const { return static_cast<int>(nodes_.size()); }
  void Clear() { nodes_.clear(); }
  // The steps from the root to node id.
  Plan Extract(int id, PlanStatus status) const;

 private:
  std::vector<StanceTreeNode> nodes_;
};

// Solves the start stance (type 1) into *start and counts the solve in *stats, answered by
// `deadline` or counted as a time limit. On failure returns false and fills *failure (status
// kStartInfeasible, or kTimeLimit, with the reason).
bool SolveStart(const Scenario& scenario, Evaluator* evaluator,
                std::chrono::steady_clock::time_point deadline, PlanStatistics* stats,
                PlanStep* start, Plan* failure);

// A run ends: fills the statistics; a solved plan is checked step by step with the validator
// (the solver's collision margin, if collisions are enforced) and marked invalid on failure.
Plan FinishRun(Plan plan, const RobotSystem& system, const SolverOptions& solver_options,
               const StanceTree& tree, PlanStatistics stats, const char* planner,
               std::chrono::steady_clock::time_point started);

// One run of a planner, opened and closed the same way by both: the clock started, the limits
// resolved, the tree cleared; the start posture solved into the root; and at the end
// FinishRun with this run's statistics.
class PlannerRun {
 public:
  PlannerRun(const Scenario& scenario, const SolverOptions& solver_options, StanceTree* tree,
             const PlannerRunOptions& options, const char* planner);
  // Solves the start into root->step (SolveStart); false when it has no posture in time, and
  // then the run ends with Finish(failure()).
  bool Start(Evaluator* evaluator, StanceTreeNode* root);
  Plan Finish(Plan plan) const;

  const std::chrono::steady_clock::time_point started;
  const RunLimits limits;
  PlanStatistics stats;
  const Plan& failure() const { return failure_; }

 private:
  const Scenario& scenario_;
  const SolverOptions& solver_options_;
  StanceTree* tree_;
  const char* planner_;
  Plan failure_;
};

}  // namespace mcsp

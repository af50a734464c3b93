#include "coordinator/stance_tree.h"

#include <algorithm>

#include "coordinator/best_first_stance_planner.h"

namespace mcsp {

int StanceTree::Add(StanceTreeNode node) {
  nodes_.push_back(std::move(node));
  return size() - 1;
}

Plan StanceTree::Extract(int id, PlanStatus status) const {
  Plan plan;
  plan.status = status;
  for (int i = id; i >= 0; i = node(i).parent) plan.steps.insert(plan.steps.begin(), node(i).step);
  plan.best_cost = node(id).cost;
  return plan;
}

RunLimits ResolveLimits(const Scenario& sc, const PlannerRunOptions& options) {
  RunLimits l;
  l.time_limit_s = options.time_limit_s > 0 ? options.time_limit_s : sc.options.time_limit_s;
  l.max_expansions =
      options.max_expansions > 0 ? options.max_expansions : sc.options.max_expansions;
  return l;
}

std::chrono::steady_clock::time_point RunLimits::Deadline(
    std::chrono::steady_clock::time_point started) const {
  const double s = std::clamp(time_limit_s, 0.0, kMaxTimeLimitS);
  return started + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                       std::chrono::duration<double>(s));
}

bool SolveStart(const Scenario& sc, Evaluator* evaluator,
                std::chrono::steady_clock::time_point deadline, PlanStatistics* stats,
                PlanStep* start, Plan* failure) {
  const InverseStanceQuery q = StartQuery(sc);
  EvaluationHints hints;
  hints.deadline = deadline;
  const InverseStanceResult r = evaluator->Evaluate({q}, hints).front();
  ++stats->solves_type1;
  stats->solve_time_s += r.solve_time_s;
  if (!r.solved()) {
    failure->status = r.status == InverseStanceStatus::kTimeLimit ? PlanStatus::kTimeLimit
                                                                  : PlanStatus::kStartInfeasible;
    failure->message = std::string("start stance: ") + ToString(r.status) + " " + r.message;
    return false;
  }
  ++stats->solved;
  start->stance = sc.start_stance;
  start->geometry = r.geometry;
  start->force_stance = r.force_stance;
  start->forces = r.forces;
  start->q = r.q;
  start->change = "start";
  return true;
}

Plan FinishRun(Plan plan, const RobotSystem& system, const SolverOptions& solver_options,
               const StanceTree& tree, PlanStatistics stats, const char* planner,
               std::chrono::steady_clock::time_point started) {
  if (plan.status == PlanStatus::kSolved) {
    const double margin = solver_options.collisions == CollisionAvoidance::kEnforced
                              ? solver_options.collision_margin
                              : -1.0;
    const ValidationReport report = ValidatePlanSteps(system, plan, margin);
    if (!report.ok) {
      plan.status = PlanStatus::kInvalid;
      plan.message = report.failures.front();
    }
  }
  stats.tree_size = tree.size();
  stats.steps = plan.steps.empty() ? 0 : static_cast<int>(plan.steps.size()) - 1;
  stats.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  plan.stats = stats;
  plan.planner = planner;
  return plan;
}

PlannerRun::PlannerRun(const Scenario& scenario, const SolverOptions& solver_options,
                       StanceTree* tree, const PlannerRunOptions& options, const char* planner)
    : started(std::chrono::steady_clock::now()),
      limits(ResolveLimits(scenario, options)),
      scenario_(scenario),
      solver_options_(solver_options),
      tree_(tree),
      planner_(planner) {
  tree_->Clear();
}

bool PlannerRun::Start(Evaluator* evaluator, StanceTreeNode* root) {
  return SolveStart(scenario_, evaluator, limits.Deadline(started), &stats, &root->step, &failure_);
}

Plan PlannerRun::Finish(Plan plan) const {
  return FinishRun(std::move(plan), scenario_.system, solver_options_, *tree_, stats, planner_,
                   started);
}

}  // namespace mcsp

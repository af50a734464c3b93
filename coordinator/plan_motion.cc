#include "coordinator/plan_motion.h"

#include <algorithm>
#include <limits>
#include <memory>

#include "core/error.h"
#include "solver/independent_collision_checker.h"
#include "solver/transition_motion.h"

namespace mcsp {

std::vector<TransitionMotion> SolvePlanMotion(const RobotSystem& system, const Plan& plan,
                                              Evaluator* evaluator, const MotionOptions& options,
                                              const MotionRunOptions& run,
                                              MotionRunStatistics* stats) {
  const auto start = std::chrono::steady_clock::now();
  CheckMotionOptions(options, 0.0);  // the builders divide by the bounds
  std::vector<TransitionMotionBuilder> builders;
  for (TransitionProblem& t : TransitionsOf(system, plan))
    builders.emplace_back(system, std::move(t), options);
  MotionRunStatistics st;
  for (;;) {
    std::vector<InverseStanceQuery> round;
    for (const TransitionMotionBuilder& b : builders)
      round.insert(round.end(), b.pending().begin(), b.pending().end());
    if (round.empty()) break;
    EvaluationHints hints;
    hints.deadline = run.deadline;
    const std::vector<InverseStanceResult> results = evaluator->Evaluate(round, hints);
    MCSP_THROW_UNLESS(results.size() == round.size(), "the evaluator lost a motion query");
    size_t at = 0;
    for (TransitionMotionBuilder& b : builders) {
      const size_t n = b.pending().size();
      if (n == 0) continue;
      b.Take(
          std::vector<InverseStanceResult>(results.begin() + static_cast<std::ptrdiff_t>(at),
                                           results.begin() + static_cast<std::ptrdiff_t>(at + n)));
      at += n;
    }
    ++st.rounds;
    if (run.on_round) {
      const int done = static_cast<int>(
          std::count_if(builders.begin(), builders.end(), [](const auto& b) { return b.done(); }));
      run.on_round(st.rounds, static_cast<int>(round.size()), done);
    }
  }
  std::vector<TransitionMotion> out;
  for (const TransitionMotionBuilder& b : builders) {
    out.push_back(b.motion());
    st.solves += b.motion().solves;
    st.solve_time_s += b.motion().solve_time_s;
    if (!b.motion().solved()) ++st.failed;
  }
  AssignTimes(system, options, &out);
  st.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (stats) *stats = st;
  return out;
}

MotionValidationReport ValidatePlanMotion(const RobotSystem& system, const Plan& plan,
                                          const MotionOptions& options, double collision_margin) {
  std::unique_ptr<PlanCollisionChecker> collisions;
  if (collision_margin >= 0.0) collisions = std::make_unique<PlanCollisionChecker>(system);
  const CollisionChecker* checker = collisions ? &collisions->checker() : nullptr;
  MotionValidationReport all;
  all.worst.min_distance = std::numeric_limits<double>::infinity();
  auto fail = [&](const std::string& what) {
    all.ok = false;
    all.failures.push_back(what);
  };
  const std::vector<TransitionProblem> transitions = TransitionsOf(system, plan);
  if (plan.motion.size() != transitions.size()) {
    fail("the plan holds " + std::to_string(plan.motion.size()) + " transition motions for " +
         std::to_string(transitions.size()) + " transitions");
    return all;
  }
  for (size_t i = 0; i < transitions.size(); ++i) {
    const TransitionMotion& m = plan.motion[i];
    const std::string name = "transition " + std::to_string(transitions[i].from_step) + "-" +
                             std::to_string(transitions[i].to_step) + ": ";
    if (m.from_step != transitions[i].from_step || m.to_step != transitions[i].to_step) {
      fail(name + "the motion joins steps " + std::to_string(m.from_step) + " and " +
           std::to_string(m.to_step));
      continue;
    }
    if (!m.solved()) {
      fail(name + "no motion (" + ToString(m.status) + (m.message.empty() ? "" : ": ") + m.message +
           ")");
      continue;
    }
    MotionValidationInput in;
    in.transition = &transitions[i];
    in.motion = &m;
    in.options = &options;
    in.collisions = checker;
    in.collision_margin = std::max(0.0, collision_margin);
    const MotionValidationReport r = ValidateMotion(system, in);
    for (const std::string& f : r.failures) fail(name + f);
    all.samples += r.samples;
    all.max_clearance_residual = std::max(all.max_clearance_residual, r.max_clearance_residual);
    all.largest_step.joint = std::max(all.largest_step.joint, r.largest_step.joint);
    all.largest_step.body = std::max(all.largest_step.body, r.largest_step.body);
    MergeWorst(r.worst, &all.worst);
  }
  return all;
}

}  // namespace mcsp

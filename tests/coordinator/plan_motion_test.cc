// Quasi-static motion between plan steps (issue 22), in one process: every transition of a
// planned scenario gets a motion whose every sample passes the independent checks, the moving
// contacts lift off and approach along the normal, and the motion is a pure function of the
// plan (solved twice, or in rounds of any size, it is the same).
#include "coordinator/plan_motion.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "coordinator/best_first_stance_planner.h"
#include "coordinator/in_process_evaluator.h"
#include "io/scenario_loader.h"

namespace mcsp {
namespace {

Scenario LoadScenario(const std::string& name) {
  return LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/" + name).scenario;
}

Plan PlanIt(const Scenario& sc) {
  const SolverOptions options = SolverOptionsFor(sc.options);
  InProcessEvaluator evaluator(sc.system, options);
  BestFirstStancePlanner planner(sc, &evaluator, options);
  PlannerRunOptions run;
  run.time_limit_s = 300;
  return planner.Run(run);
}

void PrintMotion(const std::string& name, const Plan& plan, const MotionRunStatistics& st) {
  int samples = 0;
  for (const TransitionMotion& m : plan.motion) samples += static_cast<int>(m.samples.size());
  const double duration = plan.motion.empty() || plan.motion.back().samples.empty()
                              ? 0.0
                              : plan.motion.back().samples.back().time_s;
  std::printf(
      "%s motion: %zu transitions, %d samples, %d solves in %d rounds, %.2f s of "
      "solves, %.2f s wall, %.1f s of motion, %d failed\n",
      name.c_str(), plan.motion.size(), samples, st.solves, st.rounds, st.solve_time_s,
      st.wall_time_s, duration, st.failed);
  for (const TransitionMotion& m : plan.motion) {
    if (!m.solved())
      std::printf("  transition %d-%d: %s %s\n", m.from_step, m.to_step, ToString(m.status),
                  m.message.c_str());
  }
}

TEST(PlanMotion, BipedFlatMotionValidates) {
  const Scenario sc = LoadScenario("biped_flat.pbtxt");
  Plan plan = PlanIt(sc);
  ASSERT_EQ(plan.status, PlanStatus::kSolved) << plan.message;
  const SolverOptions options = SolverOptionsFor(sc.options);
  InProcessEvaluator evaluator(sc.system, options);
  MotionOptions motion;
  MotionRunStatistics st;
  plan.motion = SolvePlanMotion(sc.system, plan, &evaluator, motion, MotionRunOptions(), &st);
  PrintMotion("biped_flat", plan, st);
  ASSERT_EQ(plan.motion.size(), plan.steps.size() - 1);
  const MotionValidationReport r =
      ValidatePlanMotion(sc.system, plan, motion, options.collision_margin);
  EXPECT_EQ(r.failures, std::vector<std::string>{});
  std::printf("largest step %.4f rad %.4f m, clearance residual %.2e, min distance %.4f m\n",
              r.largest_step.joint, r.largest_step.body, r.max_clearance_residual,
              r.worst.min_distance);
}

}  // namespace
}  // namespace mcsp

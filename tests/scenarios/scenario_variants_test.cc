// Shortened variants of the paper's scenarios that are too long for a test run in full (the
// full ones run in mcsp-bench-plans): the bundled scenario file with only its goal target
// brought nearer, planned in-process and every step passed through the independent validator.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "coordinator/best_first_stance_planner.h"
#include "coordinator/in_process_evaluator.h"
#include "io/scenario_loader.h"
#include "io/urdf_loader.h"

namespace mcsp {
namespace {

const std::string kDir = std::string(MCSP_SOURCE_DIR) + "/scenarios/";

struct Edit {
  std::string from, to;
};

// The bundled scenario with the first occurrence of each `from` (a line of its goal) replaced.
Scenario Variant(const std::string& file, const std::vector<Edit>& edits) {
  std::string text = ReadTextFile(kDir + file);
  for (const Edit& e : edits) {
    const size_t at = text.find(e.from, text.find("\ngoal {"));
    EXPECT_NE(at, std::string::npos) << e.from;
    if (at != std::string::npos) text.replace(at, e.from.size(), e.to);
  }
  return LoadScenarioText(text, file, [](const std::string& u) { return ReadTextFile(kDir + u); })
      .scenario;
}

Plan PlanAndValidate(const Scenario& sc, double time_limit_s) {
  const SolverOptions options = SolverOptionsFor(sc.options);
  InProcessEvaluator evaluator(sc.system, options);
  BestFirstStancePlanner planner(sc, &evaluator, options);
  PlannerRunOptions run;
  run.time_limit_s = time_limit_s;
  const Plan plan = planner.Run(run);
  EXPECT_EQ(plan.status, PlanStatus::kSolved) << plan.message;
  if (plan.status == PlanStatus::kSolved) {
    const ValidationReport rep = ValidatePlanSteps(sc.system, plan, options.collision_margin);
    EXPECT_TRUE(rep.ok) << (rep.failures.empty() ? "" : rep.failures.front());
  }
  return plan;
}

// Two humanoids carry the table 0.2 m instead of 1 m: coupled solves of all three bodies.
TEST(ScenarioVariants, TableCarriedAShortWay) {
  const Scenario sc =
      Variant("table_carry.pbtxt", {{"position { x: 1.0 }", "position { x: 0.2 }"}});
  const Plan plan = PlanAndValidate(sc, 300);
  ASSERT_GE(plan.steps.size(), 2u);
  // The grasps are persistent: every stance keeps all four.
  for (const PlanStep& s : plan.steps) {
    for (const SurfacePair& p : sc.persistent) EXPECT_TRUE(s.stance.Contains(p));
  }
}

// Four fingers turn the ball by a quarter turn instead of a half: regrasps of coupled queries
// (every finger contact links its finger to the ball).
TEST(ScenarioVariants, BallTurnedAQuarter) {
  const Scenario sc = Variant(
      "dexterous_ball.pbtxt",
      {{"quaternion { x: 1 y: 0 z: 0 w: 0 }", "quaternion { x: 0.707107 y: 0 z: 0 w: 0.707107 }"}});
  const Plan plan = PlanAndValidate(sc, 400);
  ASSERT_GE(plan.steps.size(), 2u);
  // Turned: the ball's last orientation is within the goal's tolerance of the quarter turn.
  const Eigen::VectorXd& first = plan.steps.front().q[0];
  const Eigen::VectorXd& last = plan.steps.back().q[0];
  const Eigen::Quaterniond a(first[6], first[3], first[4], first[5]);
  const Eigen::Quaterniond b(last[6], last[3], last[4], last[5]);
  EXPECT_GT(a.angularDistance(b), M_PI / 2 - sc.goal.frames.front().orientation_tolerance);
}

// The humanoid turns the box a quarter (its mx face down) and sets it down 0.4 m along the
// counter instead of half a turn 2 m along: lifts between the unilateral palms, the box resting
// on the worktop between hand placements.
TEST(ScenarioVariants, BoxTurnedAQuarterAShortWay) {
  const Scenario sc = Variant(
      "box_turn.pbtxt",
      {{"position { x: 0.4 y: 2.0 z: 0.85 }", "position { x: 0.4 y: 0.4 z: 0.85 }"},
       {"quaternion { x: 0 y: 1 z: 0 w: 0 }", "quaternion { x: 0 y: -0.707107 z: 0 w: 0.707107 }"},
       {"position_tolerance: 0.05", "position_tolerance: 0.1"}});
  const Plan plan = PlanAndValidate(sc, 600);
  ASSERT_GE(plan.steps.size(), 2u);
  const int box = *sc.system.FindRobot("box");
  const Eigen::VectorXd& first = plan.steps.front().q[box];
  const Eigen::VectorXd& last = plan.steps.back().q[box];
  EXPECT_GT(last[1] - first[1], 0.3);
  const Eigen::Quaterniond a(first[6], first[3], first[4], first[5]);
  const Eigen::Quaterniond b(last[6], last[3], last[4], last[5]);
  EXPECT_GT(a.angularDistance(b), M_PI / 2 - sc.goal.frames.front().orientation_tolerance);
  // Some stance holds the box between the palms alone, off the worktop.
  const int worktop = *sc.system.FindSurface("counter/worktop");
  bool lifted = false;
  for (const PlanStep& s : plan.steps) {
    bool resting = false;
    for (const Contact& c : s.stance.contacts())
      resting = resting || c.pair.s1 == worktop || c.pair.s2 == worktop;
    lifted = lifted || !resting;
  }
  EXPECT_TRUE(lifted);
}

}  // namespace
}  // namespace mcsp

// Every bundled scenario (the paper's five figures and biped_flat) loads, and its start stance
// has a posture in static equilibrium (the type 1 query the planners begin with) that passes
// the independent validator.
#include <gtest/gtest.h>

#include "coordinator/best_first_stance_planner.h"
#include "coordinator/in_process_evaluator.h"
#include "coordinator/stance_tree.h"
#include "io/scenario_loader.h"

namespace mcsp {
namespace {

class ScenarioStart : public ::testing::TestWithParam<const char*> {};

TEST_P(ScenarioStart, LoadsAndItsStartStanceSolves) {
  const Scenario sc =
      LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/" + GetParam() + ".pbtxt")
          .scenario;
  const SolverOptions options;
  InProcessEvaluator evaluator(sc.system, options);
  PlanStatistics stats;
  PlanStep start;
  Plan failure;
  ASSERT_TRUE(SolveStart(sc, &evaluator, &stats, &start, &failure)) << failure.message;
  Plan one;
  one.status = PlanStatus::kSolved;
  one.steps = {start};
  EXPECT_EQ(ValidatePlan(sc.system, one, options.collision_margin), "");
}

INSTANTIATE_TEST_SUITE_P(Bundled, ScenarioStart,
                         ::testing::Values("biped_flat", "biped_terrain", "dexterous_ball",
                                           "table_carry", "box_turn", "monkey_bars"));

}  // namespace
}  // namespace mcsp

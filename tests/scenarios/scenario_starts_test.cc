// Every bundled scenario (the paper's five figures and biped_flat) loads, and its start stance
// has a posture in static equilibrium (the type 1 query the planners begin with) that passes
// the independent validator.
#include <gtest/gtest.h>

#include "coordinator/best_first_stance_planner.h"
#include "coordinator/in_process_evaluator.h"
#include "coordinator/stance_tree.h"
#include "io/scenario_loader.h"
#include "io/urdf_loader.h"

namespace mcsp {
namespace {

class ScenarioStart : public ::testing::TestWithParam<const char*> {};

// The type 1 query of the scenario's start stance solves, and its posture passes the validator.
void ExpectStartSolvesAndValidates(const Scenario& sc) {
  const SolverOptions options = SolverOptionsFor(sc.options);
  InProcessEvaluator evaluator(sc.system, options);
  PlanStatistics stats;
  PlanStep start;
  Plan failure;
  ASSERT_TRUE(SolveStart(sc, &evaluator, std::chrono::steady_clock::time_point::max(), &stats,
                         &start, &failure))
      << failure.message;
  Plan one;
  one.status = PlanStatus::kSolved;
  one.steps = {start};
  EXPECT_EQ(ValidatePlanSteps(sc.system, one, options.collision_margin).failures,
            std::vector<std::string>{});
}

TEST_P(ScenarioStart, LoadsAndItsStartStanceSolves) {
  const Scenario sc =
      LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/" + GetParam() + ".pbtxt")
          .scenario;
  ExpectStartSolvesAndValidates(sc);
}

INSTANTIATE_TEST_SUITE_P(Bundled, ScenarioStart,
                         ::testing::Values("biped_flat", "biped_terrain", "dexterous_ball",
                                           "table_carry", "box_turn", "monkey_bars"));

// box_turn's hands hold the box off the counter, squeezed between the inner sides of the palms
// (unilateral, mu = 1): the lift every regrasp of the box needs.
TEST(ScenarioStart, BoxTurnBoxSqueezedBetweenThePalms) {
  const std::string dir = std::string(MCSP_SOURCE_DIR) + "/scenarios/";
  std::string text = ReadTextFile(dir + "box_turn.pbtxt");
  const std::string on_counter =
      "start_stance { surface1: \"box/marked\" surface2: \"counter/worktop\" }";
  const size_t at = text.find(on_counter);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, on_counter.size(),
               "start_stance { surface1: \"hrp2/r_hand\" surface2: \"box/my\" }\n"
               "start_stance { surface1: \"hrp2/l_hand\" surface2: \"box/py\" }");
  const Scenario sc = LoadScenarioText(text, "box_turn.pbtxt", [&](const std::string& u) {
                        return ReadTextFile(dir + u);
                      }).scenario;
  ExpectStartSolvesAndValidates(sc);
}

}  // namespace
}  // namespace mcsp

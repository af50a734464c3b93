// The continuous planner end to end in one process: it plans biped_flat, every step passes the
// validator, the same scenario plans to the same plan, and plan files read back unchanged.
#include <gtest/gtest.h>

#include <cstdio>

#include "coordinator/best_first_stance_planner.h"
#include "coordinator/discrete_stance_planner.h"
#include "coordinator/in_process_evaluator.h"
#include "coordinator/stance_distance.h"
#include "io/plan_io.h"
#include "io/scenario_loader.h"
#include "io/urdf_loader.h"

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

TEST(BestFirstStancePlanner, BipedFlatPlansAndValidates) {
  const Scenario sc = LoadScenario("biped_flat.pbtxt");
  const Plan plan = PlanIt(sc);
  ASSERT_EQ(plan.status, PlanStatus::kSolved) << plan.message;
  ASSERT_GE(plan.steps.size(), 3u);
  EXPECT_EQ(ValidatePlanSteps(sc.system, plan, SolverOptions().collision_margin).failures,
            std::vector<std::string>{});
  // Adjacent stances differ by exactly one contact.
  for (size_t i = 1; i < plan.steps.size(); ++i) {
    const Stance& a = plan.steps[i - 1].stance;
    const Stance& b = plan.steps[i].stance;
    const Stance& big = a.size() > b.size() ? a : b;
    const Stance& small = a.size() > b.size() ? b : a;
    ASSERT_EQ(big.size(), small.size() + 1);
    for (const Contact& c : small.contacts()) EXPECT_TRUE(big.Contains(c.pair));
  }
  // The last stance is the goal's, within delta.
  const Stance goal = StanceAt(sc.system, sc.goal.configuration, 1e-3);
  EXPECT_LT(StanceDistance(goal, plan.steps.back().stance, sc.options.rotation_scale),
            sc.options.delta);
  // The walk emerges from the search: it alternates feet (every other step removes one).
  for (size_t i = 1; i < plan.steps.size(); ++i) {
    EXPECT_EQ(plan.steps[i].stance.size(), i % 2 == 1 ? 1u : 2u) << plan.steps[i].change;
  }
  std::printf("biped_flat: %d steps, tree %d, %d solves, %.2f s\n", plan.stats.steps,
              plan.stats.tree_size, plan.stats.solves(), plan.stats.wall_time_s);
}

// The paper's Fig. 5: over the hill, slopes up to 30 degrees; a gait emerges by itself.
TEST(BestFirstStancePlanner, BipedTerrainPlansAndValidates) {
  const Scenario sc = LoadScenario("biped_terrain.pbtxt");
  const Plan plan = PlanIt(sc);
  ASSERT_EQ(plan.status, PlanStatus::kSolved) << plan.message;
  EXPECT_EQ(ValidatePlanSteps(sc.system, plan, SolverOptions().collision_margin).failures,
            std::vector<std::string>{});
  // It walks: single and double support alternate, and the feet visit the patches in order.
  int last_patch = 1;
  for (size_t i = 1; i < plan.steps.size(); ++i) {
    EXPECT_EQ(plan.steps[i].stance.size(), i % 2 == 1 ? 1u : 2u) << plan.steps[i].change;
    for (const Contact& c : plan.steps[i].stance.contacts()) {
      const int patch = std::stoi(sc.system.surface(c.pair.s2).name.substr(1));
      EXPECT_GE(patch, last_patch - 1) << plan.steps[i].change;
    }
    for (const Contact& c : plan.steps[i].stance.contacts()) {
      last_patch = std::max(last_patch, std::stoi(sc.system.surface(c.pair.s2).name.substr(1)));
    }
  }
  EXPECT_EQ(last_patch, 7);
  std::printf("biped_terrain: %d steps, tree %d, %d solves, %.1f s\n", plan.stats.steps,
              plan.stats.tree_size, plan.stats.solves(), plan.stats.wall_time_s);
}

// The goal given as target frames instead of a configuration: the waist 0.6 m ahead.
// The paper's Fig. 9: across six monkey bars hand over hand, feet off the ground between the
// platforms; a plan that validates step by step.
TEST(BestFirstStancePlanner, MonkeyBarsPlansAndValidates) {
  const Scenario sc = LoadScenario("monkey_bars.pbtxt");
  const Plan plan = PlanIt(sc);
  ASSERT_EQ(plan.status, PlanStatus::kSolved) << plan.message;
  EXPECT_EQ(ValidatePlanSteps(sc.system, plan, SolverOptions().collision_margin).failures,
            std::vector<std::string>{});
  // Some step hangs from the bars alone: no sole in contact.
  bool hanging = false;
  for (const PlanStep& step : plan.steps) {
    bool sole = false;
    for (const Contact& c : step.stance.contacts())
      sole = sole || sc.system.PairName(c.pair).find("_sole") != std::string::npos;
    hanging = hanging || (!sole && !step.stance.empty());
  }
  EXPECT_TRUE(hanging) << "the plan never leaves the platforms";
  std::printf("monkey_bars: %d steps, tree %d, %d solves, %.2f s\n", plan.stats.steps,
              plan.stats.tree_size, plan.stats.solves(), plan.stats.wall_time_s);
}

TEST(BestFirstStancePlanner, FramesGoalIsReached) {
  const std::string path = std::string(MCSP_SOURCE_DIR) + "/scenarios/biped_flat.pbtxt";
  std::string text = ReadTextFile(path);
  const size_t from = text.find("goal {");
  const size_t to = text.find("planner {");
  text.replace(from, to - from,
               "goal { frames { target { robot: \"hrp2\" body: \"BODY\" "
               "position { x: 0.6 y: 0 z: 0.6487 } position_tolerance: 0.05 } } }\n");
  const std::string dir = std::string(MCSP_SOURCE_DIR) + "/scenarios/";
  const Scenario sc = LoadScenarioText(text, "frames_goal.pbtxt", [&](const std::string& u) {
                        return ReadTextFile(dir + u);
                      }).scenario;
  const Plan plan = PlanIt(sc);
  ASSERT_EQ(plan.status, PlanStatus::kSolved) << plan.message;
  const Eigen::VectorXd& q = plan.steps.back().q[1];
  EXPECT_LT((q.head<3>() - Vector3(0.6, 0, 0.6487)).norm(), 0.05);
}

// The goal given as a stance: both feet 0.5 m ahead.
TEST(BestFirstStancePlanner, StanceGoalIsReached) {
  const std::string path = std::string(MCSP_SOURCE_DIR) + "/scenarios/biped_flat.pbtxt";
  std::string text = ReadTextFile(path);
  const size_t from = text.find("goal {");
  const size_t to = text.find("planner {");
  text.replace(
      from, to - from,
      "goal { stance {\n"
      "  contact { surface1: \"hrp2/r_sole\" surface2: \"ground/top\" x: 0.51 y: 0.095 theta: 0 }\n"
      "  contact { surface1: \"hrp2/l_sole\" surface2: \"ground/top\" x: 0.51 y: -0.095 theta: 0 "
      "}\n"
      "} }\n");
  const std::string dir = std::string(MCSP_SOURCE_DIR) + "/scenarios/";
  const Scenario sc = LoadScenarioText(text, "stance_goal.pbtxt", [&](const std::string& u) {
                        return ReadTextFile(dir + u);
                      }).scenario;
  const Plan plan = PlanIt(sc);
  ASSERT_EQ(plan.status, PlanStatus::kSolved) << plan.message;
  EXPECT_LT(StanceDistance(sc.goal.stance, plan.steps.back().stance, sc.options.rotation_scale),
            sc.options.delta);
}

// A guide stage off the direct path: the plan passes through it (a sidestep of 0.25 m to the
// left) before it reaches the goal 1 m ahead, which a plan without the guide never does.
TEST(BestFirstStancePlanner, GuideStagesArePassedInOrder) {
  const std::string path = std::string(MCSP_SOURCE_DIR) + "/scenarios/biped_flat.pbtxt";
  std::string text = ReadTextFile(path);
  const std::string goal = "\ngoal {\n";
  ASSERT_NE(text.find(goal), std::string::npos);
  text.insert(text.find(goal) + goal.size(),
              "  guide { target { robot: \"hrp2\" body: \"BODY\" position { x: 0.4 y: 0.25 } "
              "position_tolerance: 0.08 from_start: true } }\n");
  const std::string dir = std::string(MCSP_SOURCE_DIR) + "/scenarios/";
  const auto load = [&](const std::string& t) {
    return LoadScenarioText(t, "guided.pbtxt",
                            [&](const std::string& u) { return ReadTextFile(dir + u); })
        .scenario;
  };
  const Scenario guided = load(text);
  ASSERT_EQ(guided.goal.guide.size(), 1u);
  const Scenario plain = LoadScenario("biped_flat.pbtxt");
  auto max_left = [](const Plan& plan) {
    double y = -1e9;
    for (const PlanStep& s : plan.steps) y = std::max(y, s.q[1][1]);
    return y;
  };
  const Plan with_guide = PlanIt(guided);
  ASSERT_EQ(with_guide.status, PlanStatus::kSolved) << with_guide.message;
  const Plan without = PlanIt(plain);
  ASSERT_EQ(without.status, PlanStatus::kSolved) << without.message;
  const double start_y = with_guide.steps.front().q[1][1];
  EXPECT_GT(max_left(with_guide) - start_y, 0.25 - 0.08);
  EXPECT_LT(max_left(without) - start_y, 0.1);
}

TEST(BestFirstStancePlanner, SameScenarioSamePlan) {
  const Scenario sc = LoadScenario("biped_flat.pbtxt");
  const Plan a = PlanIt(sc);
  const Plan b = PlanIt(sc);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].change, b.steps[i].change);
    EXPECT_EQ(StanceDistance(a.steps[i].stance, b.steps[i].stance, 1.0), 0.0);
    for (size_t r = 0; r < a.steps[i].q.size(); ++r)
      EXPECT_TRUE(a.steps[i].q[r] == b.steps[i].q[r]);
  }
  EXPECT_EQ(a.stats.tree_size, b.stats.tree_size);
}

// Algorithm 1, the discrete baseline, on the same problem: it plans and validates too, with
// the placements of its finite contact set.
TEST(DiscreteStancePlanner, BipedFlatPlansAndValidates) {
  const Scenario sc = LoadScenario("biped_flat.pbtxt");
  const SolverOptions options = SolverOptionsFor(sc.options);
  InProcessEvaluator evaluator(sc.system, options);
  DiscreteStancePlanner planner(sc, &evaluator, options);
  EXPECT_GT(planner.FiniteContactCount(), 1000);
  PlannerRunOptions run;
  run.time_limit_s = 300;
  const Plan plan = planner.Run(run);
  ASSERT_EQ(plan.status, PlanStatus::kSolved) << plan.message;
  EXPECT_EQ(plan.planner, "discrete");
  EXPECT_EQ(ValidatePlanSteps(sc.system, plan, options.collision_margin).failures,
            std::vector<std::string>{});
  std::printf("discrete biped_flat: %d steps, tree %d, %d solves, %.2f s\n", plan.stats.steps,
              plan.stats.tree_size, plan.stats.solves(), plan.stats.wall_time_s);
}

TEST(PlanFiles, TextAndBinaryRoundTripAndStillValidate) {
  const Scenario sc = LoadScenario("biped_flat.pbtxt");
  const Plan plan = PlanIt(sc);
  ASSERT_EQ(plan.status, PlanStatus::kSolved);
  for (const char* ext : {".pbtxt", ".pb"}) {
    const std::string path = ::testing::TempDir() + "/plan" + ext;
    WritePlanFile(path, sc, plan);
    const Plan back = ReadPlanFile(path, sc);
    ASSERT_EQ(back.steps.size(), plan.steps.size());
    for (size_t i = 0; i < plan.steps.size(); ++i) {
      EXPECT_LT(StanceDistance(back.steps[i].stance, plan.steps[i].stance, 1.0), 1e-12);
      for (size_t r = 0; r < plan.steps[i].q.size(); ++r) {
        EXPECT_LT((back.steps[i].q[r] - plan.steps[i].q[r]).norm(), 1e-12);
      }
    }
    EXPECT_EQ(ValidatePlanSteps(sc.system, back, SolverOptions().collision_margin).failures,
              std::vector<std::string>{})
        << ext;
    std::remove(path.c_str());
  }
  const std::string json = PlanToJson(sc, plan);
  EXPECT_NE(json.find("\"status\": \"solved\""), std::string::npos);
  EXPECT_NE(json.find("\"tree_size\""), std::string::npos);
  EXPECT_NE(json.find("\"surface1\": \"r_sole\""), std::string::npos);
}

}  // namespace
}  // namespace mcsp

namespace mcsp {
namespace {

// Once the run's deadline has passed, the evaluator answers without solving: one expansion
// cannot overrun the time limit by its whole batch.
TEST(InProcessEvaluator, QueriesPastTheDeadlineComeBackAsTimeLimit) {
  const Scenario sc = LoadScenario("biped_flat.pbtxt");
  InProcessEvaluator evaluator(sc.system, SolverOptions());
  InverseStanceQuery q;
  q.type = QueryType::kType1;
  q.stance = sc.start_stance;
  q.warm_start = sc.start_configuration;
  q.goal = sc.start_configuration;
  q.component = {1};
  EvaluationHints hints;
  hints.deadline = std::chrono::steady_clock::now();
  const std::vector<InverseStanceResult> late = evaluator.Evaluate({q, q}, hints);
  ASSERT_EQ(late.size(), 2u);
  for (const InverseStanceResult& r : late) {
    EXPECT_EQ(r.status, InverseStanceStatus::kTimeLimit);
    EXPECT_EQ(r.iterations, 0);
  }
  EXPECT_TRUE(evaluator.Evaluate({q}).front().solved()) << "no deadline: solved";
}

}  // namespace
}  // namespace mcsp

// PlanningGoal: what a frames goal makes of q_goal (the target body meets its target, others
// follow), and goals no stance can reach refused with a message naming the scenario's goal.
#include "coordinator/planning_goal.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/kinematics.h"
#include "io/scenario_loader.h"
#include "io/urdf_loader.h"

namespace mcsp {
namespace {

const std::string kDir = std::string(MCSP_SOURCE_DIR) + "/scenarios/";

// The bundled scenario `file` with its goal block replaced by `goal`.
Scenario WithGoal(const std::string& file, const std::string& goal) {
  std::string text = ReadTextFile(kDir + file);
  const size_t from = text.find("\ngoal {");
  const size_t to = text.find("\nplanner {");
  EXPECT_NE(from, std::string::npos);
  text.replace(from, to - from, "\n" + goal + "\n");
  return LoadScenarioText(text, file, [](const std::string& u) { return ReadTextFile(kDir + u); })
      .scenario;
}

Isometry3 BodyPose(const RobotSystem& sys, const SystemConfiguration& q, int robot, int body) {
  const RobotModel& m = sys.robot(robot);
  RobotData d = m.MakeData();
  ForwardKinematics(m, q[static_cast<size_t>(robot)], &d);
  return d.X_WB[static_cast<size_t>(body)];
}

TEST(PlanningGoal, FramesTargetOnABodyBelowTheRootMovesAndTurnsTheRoot) {
  const Scenario sc = WithGoal("biped_flat.pbtxt",
                               "goal { frames { target { robot: \"hrp2\" body: \"r_sole\" "
                               "point { x: 0.1 } position { x: 0.5 y: -0.1 z: 0.02 } "
                               "rpy { z: 0.3 } } } }");
  const PlanningGoal goal(sc);
  const FrameTarget& t = sc.goal.frames.front();
  const Isometry3 X = BodyPose(sc.system, goal.configuration(), t.robot, t.body);
  EXPECT_LT((X * t.p_BQ - t.p_WQ_target).norm(), 1e-9);
  EXPECT_LT(Eigen::AngleAxisd(X.linear().transpose() * *t.R_WB_target).angle(), 1e-9);
  EXPECT_NEAR(goal.Cost(goal.configuration()), 0.0, 1e-9);
  EXPECT_TRUE(goal.FramesReached(goal.configuration()));
  EXPECT_FALSE(goal.FramesReached(sc.start_configuration));
}

TEST(PlanningGoal, FramesGoalTurnsAnObjectAndTheOthersFollowIt) {
  // The ball's goal, given from the start: half a turn about x, centre where it starts.
  const Scenario ball = LoadScenarioFile(kDir + "dexterous_ball.pbtxt").scenario;
  PlanningGoal ball_goal(ball);
  auto expect_turned_over_from = [&](const SystemConfiguration& start) {
    const Eigen::VectorXd& qb = ball_goal.configuration()[0];
    const Eigen::Quaterniond goal(qb[6], qb[3], qb[4], qb[5]);
    const Eigen::Quaterniond from(start[0][6], start[0][3], start[0][4], start[0][5]);
    const Eigen::AngleAxisd turn(goal.toRotationMatrix() * from.toRotationMatrix().transpose());
    EXPECT_NEAR(turn.angle(), M_PI, 1e-9);
    EXPECT_NEAR(std::abs(turn.axis().x()), 1.0, 1e-9);
    EXPECT_LT((qb.head<3>() - start[0].head<3>()).norm(), 1e-9);
  };
  expect_turned_over_from(ball.start_configuration);
  // Rebuilt from another start posture (the solved one, in the planner), it moves along.
  SystemConfiguration solved = ball.start_configuration;
  solved[0].head<3>() += Vector3(0.01, -0.02, 0.03);
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.4, Vector3(0, 1, 0)));
  solved[0].segment<4>(3) << tilt.x(), tilt.y(), tilt.z(), tilt.w();
  ball_goal.StartFrom(solved);
  expect_turned_over_from(solved);
  EXPECT_FALSE(ball_goal.FramesReached(solved));
  EXPECT_TRUE(ball_goal.FramesReached(ball_goal.configuration()));

  // The table 1 m further: both humanoids, which no target names, go 1 m further with it.
  const Scenario table = LoadScenarioFile(kDir + "table_carry.pbtxt").scenario;
  const PlanningGoal table_goal(table);
  for (const char* name : {"hrp2a", "hrp2b"}) {
    const int r = *table.system.FindRobot(name);
    const Vector3 moved = table_goal.configuration()[static_cast<size_t>(r)].head<3>() -
                          table.start_configuration[static_cast<size_t>(r)].head<3>();
    EXPECT_LT((moved - Vector3(1.0, 0.0, 0.0)).norm(), 1e-9) << name;
  }
}

// box_turn: the humanoid follows the box. Walking off alone is no progress, carrying the box
// along is; the cost counts the follower by how far it is from going along with the box.
TEST(PlanningGoal, AFollowerCountsForStayingWithItsTargets) {
  const Scenario sc = LoadScenarioFile(kDir + "box_turn.pbtxt").scenario;
  const PlanningGoal goal(sc);
  const size_t box = static_cast<size_t>(*sc.system.FindRobot("box"));
  const size_t hrp2 = static_cast<size_t>(*sc.system.FindRobot("hrp2"));
  const SystemConfiguration& start = sc.start_configuration;
  // The goal lies 2 m along +y (the counter).
  SystemConfiguration alone = start, together = start, box_only = start;
  alone[hrp2][1] += 1.0;
  together[hrp2][1] += 1.0;
  together[box][1] += 1.0;
  box_only[box][1] += 1.0;
  const double c0 = goal.Cost(start);
  EXPECT_NEAR(goal.Cost(alone) - c0, 1.0, 1e-9);      // 1 m behind, box unmoved
  EXPECT_NEAR(goal.Cost(together) - c0, -1.0, 1e-9);  // 1 m nearer, nothing behind
  EXPECT_NEAR(goal.Cost(box_only) - c0, 0.0, 1e-9);   // the box 1 m nearer, the robot 1 m behind
}

TEST(PlanningGoal, ConfigurationGoalWithoutAPersistentContactIsRefused) {
  const Scenario sc = WithGoal("table_carry.pbtxt",
                               "goal { configuration { robot { robot: \"table\" "
                               "base { position { x: 1.0 z: 0.05 } } } } }");
  try {
    const PlanningGoal goal(sc);
    FAIL() << "a goal without the persistent grasps was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("table_carry.pbtxt: goal:"), std::string::npos) << m;
    EXPECT_NE(m.find("persistent contact"), std::string::npos) << m;
  }
}

TEST(PlanningGoal, ConfigurationGoalTouchingNothingIsRefused) {
  // The fingers at their start angles do not reach a ball moved away and turned over.
  const Scenario sc = WithGoal("dexterous_ball.pbtxt",
                               "goal { configuration { robot { robot: \"ball\" "
                               "base { position { z: 0.3 } quaternion { x: 1 w: 0 } } } } }");
  try {
    const PlanningGoal goal(sc);
    FAIL() << "a goal stance with no contact was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("has no contact"), std::string::npos) << m;
    EXPECT_NE(m.find("frames goal"), std::string::npos) << m;
  }
}

TEST(PlanningGoal, HandWrittenGoalAFewMillimetresOffStillHoldsItsContacts) {
  // biped_flat's goal with the waist 4 mm too high: the soles hang 4 mm above the ground.
  std::string text = ReadTextFile(kDir + "biped_flat.pbtxt");
  const std::string exact = "base { position { x: 1.0 y: 0 z: 0.648702 } }";
  ASSERT_NE(text.find(exact), std::string::npos);
  text.replace(text.find(exact), exact.size(), "base { position { x: 1.0 y: 0 z: 0.652702 } }");
  auto load = [&](const std::string& t) {
    return LoadScenarioText(t, "biped_flat.pbtxt",
                            [](const std::string& u) { return ReadTextFile(kDir + u); })
        .scenario;
  };
  EXPECT_EQ(PlanningGoal(load(text)).stance()->size(), 2u);  // default tolerance 1 cm
  const std::string strict =
      text.replace(text.find("\ngoal {"), 7, "\ngoal {\n  contact_tolerance: 0.001");
  try {
    const PlanningGoal goal(load(strict));
    FAIL() << "a goal 4 mm off was accepted with a 1 mm tolerance";
  } catch (const InputError& e) {
    const std::string m = e.what();
    // The error names the pairs, their gaps and the tolerance.
    EXPECT_NE(m.find("tolerance 0.0010 m"), std::string::npos) << m;
    EXPECT_NE(m.find("on ground/top: gap +0.0040 m"), std::string::npos) << m;
  }
}

TEST(PlanningGoal, GuideStagesLeadTheCostAndAreAdvancedInOrder) {
  // Two waypoints for the table's carriers: 0.3 m, then 0.6 m; the goal is 1 m.
  std::string text = ReadTextFile(kDir + "table_carry.pbtxt");
  const std::string goal = "\ngoal {\n";
  const auto stage = [](double x) {
    return "  guide { target { robot: \"table\" body: \"table\" position { x: " +
           std::to_string(x) + " } position_tolerance: 0.05 from_start: true } }\n";
  };
  text.insert(text.find(goal) + goal.size(), stage(0.3) + stage(0.6));
  const Scenario sc = LoadScenarioText(text, "guided.pbtxt", [](const std::string& u) {
                        return ReadTextFile(kDir + u);
                      }).scenario;
  const PlanningGoal g(sc);
  ASSERT_EQ(g.num_stages(), 2);
  const SystemConfiguration& start = sc.start_configuration;
  EXPECT_EQ(g.Advance(start, 0), 0);
  EXPECT_GE(g.Cost(start, 0), 2 * PlanningGoal::kStagePenalty);
  // Each stage's configuration meets that stage, and only that one: passing it gives stage 1,
  // never stage 2 at once; the second stage's configuration passes it from stage 1.
  EXPECT_EQ(g.Advance(g.configuration(0), 0), 1);
  EXPECT_EQ(g.Advance(g.configuration(1), 0), 0);  // in order: stage 0 first
  EXPECT_EQ(g.Advance(g.configuration(1), 1), 2);
  EXPECT_NEAR(g.configuration(1)[1][0] - start[1][0], 0.6, 1e-9);
  EXPECT_LT(g.Cost(g.configuration(0), 1), g.Cost(start, 0));
  EXPECT_DOUBLE_EQ(g.Cost(start, 2), g.Cost(start));
  EXPECT_EQ(&g.configuration(2), &g.configuration());
}

}  // namespace
}  // namespace mcsp

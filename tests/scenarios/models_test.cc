// Our generated robot and object models, loaded through the project's own URDF loader, checked
// against the public facts they were built from (robot_facts.md).
#include <gtest/gtest.h>

#include "core/configuration.h"
#include "core/kinematics.h"
#include "io/scenario_loader.h"
#include "io/urdf_loader.h"

namespace mcsp {
namespace {

std::string Model(const std::string& name) {
  return std::string(MCSP_SOURCE_DIR) + "/scenarios/models/" + name;
}

TEST(Hrp2Like, ThirtyJointsFiftyEightKilograms) {
  const RobotModel m = LoadUrdfModel(Model("hrp2like.urdf"), "hrp2", RobotKind::kFreeBase);
  EXPECT_EQ(m.num_joint_dofs(), 30);
  EXPECT_EQ(m.nv(), 36);
  EXPECT_NEAR(m.total_mass(), 58.0, 1e-6);
  // Limits of robot_facts.md 1.6.
  const Joint& knee = m.body(*m.FindJoint("RLEG_JOINT3")).joint;
  EXPECT_NEAR(knee.limits.lower, -0.0349066, 1e-6);
  EXPECT_NEAR(knee.limits.upper, 2.61799, 1e-5);
  EXPECT_NEAR(knee.limits.effort, 168.0, 1e-9);
  EXPECT_NEAR(m.body(*m.FindJoint("LARM_JOINT1")).joint.limits.upper, 1.65806, 1e-5);
}

TEST(Hrp2Like, HalfSittingPutsSolesOnTheFloorAndCoMOverThem) {
  const Scenario sc =
      LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/biped_flat.pbtxt").scenario;
  const RobotModel& m = sc.system.robot(*sc.system.FindRobot("hrp2"));
  RobotData d = m.MakeData();
  ForwardKinematics(m, sc.start_configuration[1], &d);
  const Vector3 r = d.X_WB[static_cast<size_t>(*m.FindBody("r_sole"))].translation();
  const Vector3 l = d.X_WB[static_cast<size_t>(*m.FindBody("l_sole"))].translation();
  // Waist 0.648702 m = 0.3 cos 26 + 0.3 cos 24 + 0.105 (robot_facts.md 1.4).
  EXPECT_NEAR(r.z(), 0.0, 1e-6);
  EXPECT_NEAR(l.z(), 0.0, 1e-6);
  EXPECT_NEAR(r.y(), -0.095, 1e-6);
  EXPECT_NEAR(l.y(), 0.095, 1e-6);
  EXPECT_NEAR(r.x(), 0.0095, 1e-4);
  // The CoM projects inside the double-support polygon x in [-0.0905, 0.1395], |y| < 0.17.
  const Vector3 com = CenterOfMass(m, d);
  EXPECT_GT(com.x(), -0.0905);
  EXPECT_LT(com.x(), 0.1395);
  EXPECT_LT(std::abs(com.y()), 0.17);
}

TEST(Finger, SixJointsPointingUp) {
  const RobotModel m = LoadUrdfModel(Model("finger.urdf"), "finger", RobotKind::kFixedBase);
  EXPECT_EQ(m.nv(), 6);
  RobotData d = m.MakeData();
  ForwardKinematics(m, Eigen::VectorXd::Zero(6), &d);
  const Vector3 tip = d.X_WB[static_cast<size_t>(*m.FindBody("fingertip"))].translation();
  EXPECT_NEAR((tip - Vector3(0, 0, 0.32)).norm(), 0.0, 1e-9);
}

TEST(Objects, MassesOfTheScenarios) {
  EXPECT_NEAR(LoadUrdfModel(Model("ball.urdf"), "b", RobotKind::kRigidObject).total_mass(), 3.0,
              1e-9);
  EXPECT_NEAR(LoadUrdfModel(Model("box.urdf"), "b", RobotKind::kRigidObject).total_mass(), 5.0,
              1e-9);
  EXPECT_NEAR(LoadUrdfModel(Model("table.urdf"), "t", RobotKind::kRigidObject).total_mass(), 10.0,
              1e-9);
  for (const char* env :
       {"flat_ground.urdf", "hill_terrain.urdf", "monkey_bars.urdf", "counter.urdf"}) {
    const RobotModel m = LoadUrdfModel(Model(env), "env", RobotKind::kEnvironment);
    EXPECT_EQ(m.nq(), 0) << env;
    EXPECT_FALSE(m.body(0).geometries.empty()) << env;
  }
}

}  // namespace
}  // namespace mcsp

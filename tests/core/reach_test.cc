// SolveReach on the planar 3-link arm: reachable targets are met within the limits, with an
// orientation too; an unreachable one leaves the arm stretched towards it; a joint limit that
// traps the first descent is escaped by the seeded restarts, deterministically.
#include "core/reach.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/kinematics.h"
#include "test_robots.h"

namespace mcsp {
namespace {

Vector3 Tip(const RobotModel& arm, const Eigen::VectorXd& q) {
  RobotData d = arm.MakeData();
  ForwardKinematics(arm, q, &d);
  return d.X_WB[3] * Vector3(0.25, 0, 0);
}

ReachTarget TipAt(const Vector3& p) {
  ReachTarget t;
  t.body = 3;
  t.p_BQ = Vector3(0.25, 0, 0);
  t.p_WQ = p;
  return t;
}

void ExpectWithinLimits(const RobotModel& arm, const Eigen::VectorXd& q) {
  for (int b : arm.moving_joint_bodies()) {
    const Joint& j = arm.body(b).joint;
    EXPECT_GE(q[j.q_index], j.limits.lower - 1e-12) << j.name;
    EXPECT_LE(q[j.q_index], j.limits.upper + 1e-12) << j.name;
  }
}

TEST(SolveReach, MeetsAReachableTargetWithinTheLimits) {
  const RobotModel arm = testing::MakePlanarArm();
  const Eigen::VectorXd q0 = arm.NeutralConfiguration();
  const Eigen::VectorXd q = SolveReach(arm, q0, TipAt({1.0, 0.8, 0}), {});
  EXPECT_LT((Tip(arm, q) - Vector3(1.0, 0.8, 0)).norm(), 1e-3);
  ExpectWithinLimits(arm, q);
}

TEST(SolveReach, MeetsAnOrientationToo) {
  const RobotModel arm = testing::MakePlanarArm();
  ReachTarget t = TipAt({0.9, 0.9, 0});
  t.R_WB = RotationFromRpy(Vector3(0, 0, M_PI / 2));  // last link pointing along +y
  const Eigen::VectorXd q = SolveReach(arm, arm.NeutralConfiguration(), t, {});
  RobotData d = arm.MakeData();
  ForwardKinematics(arm, q, &d);
  EXPECT_LT((Tip(arm, q) - t.p_WQ).norm(), 1e-3);
  EXPECT_LT((d.X_WB[3].linear() - *t.R_WB).norm(), 1e-2);
}

TEST(SolveReach, StretchesTowardsAnUnreachableTarget) {
  const RobotModel arm = testing::MakePlanarArm();
  Eigen::VectorXd q0 = arm.NeutralConfiguration();
  q0 << 0.3, 0.5, -0.4;
  const Eigen::VectorXd q = SolveReach(arm, q0, TipAt({0, 3, 0}), {});
  // Stretched towards it: 1.75 m of arm leave it 1.25 m away at best.
  EXPECT_LT((Tip(arm, q) - Vector3(0, 3, 0)).norm(), 1.25 + 0.01);
}

TEST(SolveReach, RestartsEscapeAJointLimitTrap) {
  // Joints that only bend one way (j2, j3 in [0, 3]); targets near the base need the arm folded.
  RobotModel arm = testing::MakePlanarArm();
  std::vector<Body> bodies = arm.bodies();
  bodies[2].joint.limits.lower = 0.0;
  bodies[3].joint.limits.lower = 0.0;
  arm = RobotModel("arm", RobotKind::kFixedBase, bodies);
  ReachOptions no_restarts;
  no_restarts.restarts = 0;
  // Below the x axis the first descent bends the elbow into its stop (1.17 m off); a seeded
  // restart folds the arm the allowed way.
  const Vector3 target(0.5, -0.3, 0);
  const Eigen::VectorXd trapped =
      SolveReach(arm, arm.NeutralConfiguration(), TipAt(target), no_restarts);
  EXPECT_GT((Tip(arm, trapped) - target).norm(), 0.5);
  const Eigen::VectorXd q = SolveReach(arm, arm.NeutralConfiguration(), TipAt(target), {});
  EXPECT_LT((Tip(arm, q) - target).norm(), 1e-3);
  ExpectWithinLimits(arm, q);
  EXPECT_EQ(q, SolveReach(arm, arm.NeutralConfiguration(), TipAt(target), {})) << "seeded";
}

}  // namespace
}  // namespace mcsp

// The independent validator on a case with a known answer: a 2 kg cube resting on the ground,
// its weight shared by the four bottom vertices. Each defect is caught by its own check.
#include "core/validator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>

#include "core/error.h"
#include "core/robot_system.h"
#include "tests/core/test_robots.h"

namespace mcsp {
namespace {

class CubeOnGround : public ::testing::Test {
 protected:
  CubeOnGround() : system_(MakeRobots(), MakeSurfaces()) {
    const int bottom = *system_.FindSurface("cube/bottom");
    const int top = *system_.FindSurface("ground/top");
    const SurfacePair pair = system_.MakePair(bottom, top);
    stance_ = Stance({Contact{pair, Placement{0.0, 0.0, 0.0}}});
    q_ = {Eigen::VectorXd(), system_.robot(1).NeutralConfiguration()};
    q_[1][2] = 0.1;  // resting: the bottom face at z = 0
    ContactForce f;
    f.vertex_forces.assign(4, Vector3(0, 0, 2.0 * 9.81 / 4));
    forces_ = {f};
  }
  static std::vector<RobotModel> MakeRobots() {
    Body ground;
    ground.name = "ground";
    return {RobotModel("ground", RobotKind::kEnvironment, {ground}), testing::MakeCube()};
  }
  static std::vector<Surface> MakeSurfaces() {
    return {testing::MakeGroundTop(0), testing::MakeCubeBottom(1)};
  }
  ValidationReport Check(const CollisionChecker* collisions = nullptr) const {
    ValidationInput in;
    in.geometry = &stance_;
    in.forces = &stance_;
    in.contact_forces = &forces_;
    in.q = &q_;
    in.collisions = collisions;
    in.collision_margin = 0.005;
    return Validate(system_, in);
  }
  RobotSystem system_;
  Stance stance_;
  SystemConfiguration q_;
  std::vector<ContactForce> forces_;
};

TEST_F(CubeOnGround, RestingCubeIsValid) {
  const ValidationReport r = Check();
  EXPECT_TRUE(r.ok) << (r.failures.empty() ? "" : r.failures.front());
  EXPECT_LT(r.max_equilibrium_residual, 1e-9);
}

TEST_F(CubeOnGround, LiftedCubeBreaksTheContact) {
  q_[1][2] = 0.2;
  const ValidationReport r = Check();
  EXPECT_FALSE(r.ok);
  EXPECT_NEAR(r.max_contact_residual, 0.1, 1e-9);
}

TEST_F(CubeOnGround, MissingForceBreaksEquilibrium) {
  forces_[0].vertex_forces[0].setZero();
  const ValidationReport r = Check();
  EXPECT_FALSE(r.ok);
  // A quarter of the weight missing: 4.905 N vertically.
  EXPECT_NEAR(r.max_equilibrium_residual, 2.0 * 9.81 / 4, 1e-9);
}

TEST_F(CubeOnGround, ForceOutsideTheFrictionConeIsCaught) {
  // A tangential push balanced by its opposite: equilibrium holds, friction (mu 0.5) fails.
  forces_[0].vertex_forces[0].x() += 4.0;
  forces_[0].vertex_forces[1].x() -= 4.0;
  const ValidationReport r = Check();
  EXPECT_FALSE(r.ok);
  EXPECT_NEAR(r.max_friction_violation, 4.0 - 0.5 * 2.0 * 9.81 / 4, 1e-9);
  EXPECT_LT(r.max_equilibrium_residual, 1e-2);  // the moment of the pair is small
}

TEST_F(CubeOnGround, PullingForceIsCaught) {
  forces_[0].vertex_forces[0].z() = -1.0;
  forces_[0].vertex_forces[2].z() += 1.0 + 2.0 * 9.81 / 4;
  EXPECT_GT(Check().max_friction_violation, 0.9);
}

TEST_F(CubeOnGround, PlacementOutsideTheGroundPolygonIsCaught) {
  q_[1][0] = 1.05;  // the cube hangs over the ground's edge at x = 1
  stance_ = Stance({Contact{stance_.contacts()[0].pair, Placement{1.05, 0.0, 0.0}}});
  const ValidationReport r = Check();
  EXPECT_FALSE(r.ok);
  EXPECT_NEAR(r.max_inclusion_violation, 0.15, 1e-9);
}

TEST_F(CubeOnGround, NonFiniteNumbersFailTheStepBeforeAnyCheck) {
  // Each comparison in the checks is passed by NaN; the step must fail anyway, by name.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  {
    q_[1][0] = nan;
    const ValidationReport r = Check();
    EXPECT_FALSE(r.ok);
    ASSERT_EQ(r.failures.size(), 1u);
    EXPECT_EQ(r.failures[0], "robot cube: configuration is not finite numbers");
    q_[1][0] = 0.0;
  }
  {
    stance_ = Stance({Contact{stance_.contacts()[0].pair, Placement{nan, 0.0, 0.0}}});
    const ValidationReport r = Check();
    EXPECT_FALSE(r.ok);
    ASSERT_FALSE(r.failures.empty());
    EXPECT_NE(r.failures[0].find("placement is not finite numbers"), std::string::npos)
        << r.failures[0];
    stance_ = Stance({Contact{stance_.contacts()[0].pair, Placement{0.0, 0.0, 0.0}}});
  }
  {
    forces_[0].vertex_forces[2].y() = inf;
    const ValidationReport r = Check();
    EXPECT_FALSE(r.ok);
    ASSERT_EQ(r.failures.size(), 1u);
    EXPECT_NE(r.failures[0].find("forces are not finite numbers"), std::string::npos)
        << r.failures[0];
  }
}

// Answers with a fixed check, whatever the configuration: the validator's side alone.
class ScriptedCollisions : public CollisionChecker {
 public:
  explicit ScriptedCollisions(CollisionCheck answer) : answer_(std::move(answer)) {}
  CollisionCheck Check(const SystemConfiguration&, const Stance&,
                       const std::vector<int>&) const override {
    return answer_;
  }

 private:
  CollisionCheck answer_;
};

TEST_F(CubeOnGround, CollisionBelowTheMarginIsCaughtAndPairsAreCounted) {
  const ScriptedCollisions clear({0.1, "cube/cube - ground/ground", 3, {3, 3}});
  const ValidationReport ok = Check(&clear);
  EXPECT_TRUE(ok.ok) << (ok.failures.empty() ? "" : ok.failures.front());
  EXPECT_EQ(ok.collision_pairs, 3);
  EXPECT_NEAR(ok.min_distance, 0.1, 0);
  const ScriptedCollisions deep({-0.01, "cube/cube - ground/ground", 3, {3, 3}});
  const ValidationReport bad = Check(&deep);
  EXPECT_FALSE(bad.ok);
  ASSERT_EQ(bad.failures.size(), 1u);
  EXPECT_NE(bad.failures[0].find("collision cube/cube - ground/ground"), std::string::npos);
}

TEST_F(CubeOnGround, ANaNDistanceIsACollisionFailure) {
  const ScriptedCollisions nan(
      {std::numeric_limits<double>::quiet_NaN(), "cube/cube - ground/ground", 3, {3, 3}});
  const ValidationReport r = Check(&nan);
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_NE(r.failures[0].find("collision cube/cube - ground/ground: distance: nan"),
            std::string::npos)
      << r.failures[0];
}

TEST_F(CubeOnGround, RobotWithGeometryButNoPairCheckedFails) {
  // The cube has a box; a check that saw no pair of it has not shown it collision-free.
  const ScriptedCollisions nothing({std::numeric_limits<double>::infinity(), "", 0, {0, 0}});
  const ValidationReport r = Check(&nothing);
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_NE(r.failures[0].find("robot cube has collision geometry but no pair"), std::string::npos)
      << r.failures[0];
}

TEST_F(CubeOnGround, AStanceNamingASurfaceTheSystemLacksIsRefused) {
  Stance stance = stance_;
  SurfacePair pair = stance.contacts().front().pair;
  pair.s1 = 99;
  stance_ = Stance({Contact{pair, Placement{}}});
  EXPECT_THROW(Check(), InputError);
  pair.s1 = stance.contacts().front().pair.s2;  // a surface of the other robot
  stance_ = Stance({Contact{pair, Placement{}}});
  EXPECT_THROW(Check(), InputError);
  stance_ = stance;
  EXPECT_TRUE(Check().ok);
}

// A fixed-base pendulum held by its joint alone: a 2 kg point mass 0.5 m out on a hinge about
// y, so gravity needs a joint torque of 2 * 9.81 * 0.5 * cos(q) = 9.81 cos(q) N m.
class Pendulum : public ::testing::Test {
 protected:
  static RobotSystem Make(double effort) {
    Body base;
    base.name = "base";
    Body arm;
    arm.name = "arm";
    arm.parent = 0;
    arm.joint.name = "hinge";
    arm.joint.type = JointType::kRevolute;
    arm.joint.axis = Vector3::UnitY();
    arm.joint.limits.lower = -1.0;
    arm.joint.limits.upper = 1.2;
    arm.joint.limits.effort = effort;
    arm.mass = 2.0;
    arm.com = Vector3(0.5, 0.0, 0.0);
    return RobotSystem({RobotModel("pendulum", RobotKind::kFixedBase, {base, arm})}, {});
  }
  static ValidationReport Check(const RobotSystem& system, double q) {
    const Stance none;
    const std::vector<ContactForce> no_forces;
    const SystemConfiguration config = {Eigen::VectorXd::Constant(1, q)};
    ValidationInput in;
    in.geometry = &none;
    in.forces = &none;
    in.contact_forces = &no_forces;
    in.q = &config;
    return Validate(system, in);
  }
};

TEST_F(Pendulum, TheTorqueGravityNeedsIsCheckedAgainstTheJointsEffort) {
  const ValidationReport strong = Check(Make(20.0), 0.0);
  EXPECT_TRUE(strong.ok) << (strong.failures.empty() ? "" : strong.failures.front());
  const ValidationReport weak = Check(Make(5.0), 0.0);
  EXPECT_FALSE(weak.ok);
  EXPECT_NEAR(weak.max_torque_violation, 9.81 - 5.0, 1e-9);
  ASSERT_EQ(weak.failures.size(), 1u);
  EXPECT_NE(weak.failures[0].find("joint pendulum/hinge torque over its limit by"),
            std::string::npos)
      << weak.failures[0];
  // Tilted by 60 degrees the arm needs half the torque, which 5 N m holds.
  const ValidationReport tilted = Check(Make(5.0), M_PI / 3);
  EXPECT_TRUE(tilted.ok) << (tilted.failures.empty() ? "" : tilted.failures.front());
  EXPECT_NEAR(tilted.max_torque_violation, 0.0, 0.0);
}

TEST_F(Pendulum, AJointBeyondItsLimitIsCaughtByHowFar) {
  const RobotSystem system = Make(100.0);
  EXPECT_TRUE(Check(system, 1.2).ok);
  const ValidationReport above = Check(system, 1.45);
  EXPECT_FALSE(above.ok);
  EXPECT_NEAR(above.max_joint_limit_violation, 0.25, 1e-12);
  ASSERT_EQ(above.failures.size(), 1u);
  EXPECT_NE(above.failures[0].find("joint pendulum/hinge beyond its limit by"), std::string::npos)
      << above.failures[0];
  const ValidationReport below = Check(system, -1.5);
  EXPECT_FALSE(below.ok);
  EXPECT_NEAR(below.max_joint_limit_violation, 0.5, 1e-12);
}

}  // namespace
}  // namespace mcsp

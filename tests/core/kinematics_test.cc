// Forward kinematics on cases with known answers, and every Jacobian against central finite
// differences taken along tangent steps (Integrate) on seeded random configurations.
#include "core/kinematics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/configuration.h"
#include "core/error.h"
#include "tests/core/test_robots.h"

namespace mcsp {
namespace {

constexpr double kStep = 1e-6;
constexpr double kRelTol = 1e-6;

// ||A - B|| / max(1, ||B||): relative error, absolute near zero.
double RelError(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  return (A - B).norm() / std::max(1.0, B.norm());
}

Eigen::VectorXd Step(const RobotModel& m, const Eigen::VectorXd& q, int i, double h) {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(m.nv());
  v[i] = h;
  return Integrate(m, q, v);
}

// Angular displacement w with R1 = ExpSO3(w) R0 for a small rotation.
Vector3 RotationDelta(const Matrix3& R0, const Matrix3& R1) {
  const Eigen::AngleAxisd aa(R1 * R0.transpose());
  return aa.angle() * aa.axis();
}

TEST(ForwardKinematics, PlanarArmKnownAnswers) {
  const RobotModel arm = testing::MakePlanarArm();
  RobotData d = arm.MakeData();
  Eigen::VectorXd q(3);
  q << M_PI / 2, -M_PI / 2, 0.0;
  ForwardKinematics(arm, q, &d);
  // link1 points along +y (length 1), link2 turns back to +x (length 0.5).
  EXPECT_NEAR((d.X_WB[2].translation() - Vector3(0, 1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((d.X_WB[3].translation() - Vector3(0.5, 1, 0)).norm(), 0.0, 1e-12);
  // Point masses at link ends: (0,1,0), (0.5,1,0), (0.75,1,0).
  EXPECT_NEAR((CenterOfMass(arm, d) - Vector3(1.25 / 3, 1, 0)).norm(), 0.0, 1e-12);
}

TEST(ForwardKinematics, FixedBasePlacementApplies) {
  const Isometry3 X_WB = MakeIsometry(RotationFromRpy(Vector3(0, 0, M_PI / 2)), Vector3(1, 2, 3));
  const RobotModel arm = testing::MakePlanarArm(X_WB);
  RobotData d = arm.MakeData();
  ForwardKinematics(arm, Eigen::VectorXd::Zero(3), &d);
  // Straight arm along the base's x axis, which is world +y.
  EXPECT_NEAR((d.X_WB[3].translation() - Vector3(1, 3.5, 3)).norm(), 0.0, 1e-12);
}

TEST(ForwardKinematics, FreeBaseRootFollowsQuaternion) {
  const RobotModel cube = testing::MakeCube();
  RobotData d = cube.MakeData();
  Eigen::VectorXd q(7);
  const Eigen::Quaterniond rot(Eigen::AngleAxisd(0.7, Vector3(0, 1, 0)));
  // Unnormalised quaternion on purpose: FK normalises it.
  q << 1, 2, 3, 2 * rot.x(), 2 * rot.y(), 2 * rot.z(), 2 * rot.w();
  ForwardKinematics(cube, q, &d);
  EXPECT_NEAR((d.X_WB[0].translation() - Vector3(1, 2, 3)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((d.X_WB[0].linear() - rot.toRotationMatrix()).norm(), 0.0, 1e-12);
}

TEST(Gravity, PlanarArmTorquesKnownAnswer) {
  // Arm along +x in a vertical plane: base rotated so joint axes are horizontal (world y) and
  // links point along world x. Shoulder holds masses at 1, 1.5, 1.75 m: 9.81 * 4.25 N m.
  const Isometry3 X_WB = MakeIsometry(RotationFromRpy(Vector3(M_PI / 2, 0, 0)), Vector3::Zero());
  const RobotModel arm = testing::MakePlanarArm(X_WB);
  RobotData d = arm.MakeData();
  ForwardKinematics(arm, Eigen::VectorXd::Zero(3), &d);
  const Eigen::VectorXd g = GravityGeneralizedForces(arm, d);
  // Joint axis is world -y after the roll; lifting the masses needs positive torque about -y.
  EXPECT_NEAR(std::abs(g[0]), 9.81 * 4.25, 1e-9);
  EXPECT_NEAR(std::abs(g[1]), 9.81 * (0.5 + 0.75), 1e-9);
  EXPECT_NEAR(std::abs(g[2]), 9.81 * 0.25, 1e-9);
  // Holding a mass up against gravity: g . (joint motion lifting it) > 0.
  Matrix3X Jc;
  CenterOfMassJacobian(arm, d, &Jc);
  EXPECT_GT(g[0] * Jc(2, 0), 0.0);
}

TEST(Gravity, FreeBaseRowsCarryWeightAndMoment) {
  const RobotModel m = testing::MakeBranchyFreeBase();
  std::mt19937 rng(7);
  const Eigen::VectorXd q = RandomConfiguration(m, &rng);
  RobotData d = m.MakeData();
  ForwardKinematics(m, q, &d);
  const Eigen::VectorXd g = GravityGeneralizedForces(m, d);
  const double mg = m.total_mass() * 9.81;
  EXPECT_NEAR((g.head<3>() - Vector3(0, 0, mg)).norm(), 0.0, 1e-9);
  const Vector3 r = CenterOfMass(m, d) - d.X_WB[0].translation();
  EXPECT_NEAR((g.segment<3>(3) - r.cross(Vector3(0, 0, mg))).norm(), 0.0, 1e-9);
}

class JacobianTest : public ::testing::TestWithParam<int> {
 protected:
  RobotModel Model() const {
    switch (GetParam()) {
      case 0:
        return testing::MakeBranchyFreeBase();
      case 1:
        return testing::MakePlanarArm(
            MakeIsometry(RotationFromRpy(Vector3(0.3, 0.2, 0.1)), Vector3(0.5, 0, 1)));
      default:
        return testing::MakeCube();
    }
  }
};

TEST_P(JacobianTest, PointJacobianMatchesFiniteDifferences) {
  const RobotModel m = Model();
  std::mt19937 rng(42 + GetParam());
  RobotData d = m.MakeData(), dp = m.MakeData(), dm = m.MakeData();
  const Vector3 p_BQ(0.05, -0.02, 0.11);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(m, &rng);
    ForwardKinematics(m, q, &d);
    for (int b = 0; b < m.num_bodies(); ++b) {
      Matrix6X J;
      PointJacobian(m, d, b, p_BQ, &J);
      Matrix6X Jfd(6, m.nv());
      for (int i = 0; i < m.nv(); ++i) {
        ForwardKinematics(m, Step(m, q, i, kStep), &dp);
        ForwardKinematics(m, Step(m, q, i, -kStep), &dm);
        const size_t s = static_cast<size_t>(b);
        Jfd.block<3, 1>(0, i) = (dp.X_WB[s] * p_BQ - dm.X_WB[s] * p_BQ) / (2 * kStep);
        Jfd.block<3, 1>(3, i) =
            RotationDelta(dm.X_WB[s].linear(), dp.X_WB[s].linear()) / (2 * kStep);
      }
      EXPECT_LT(RelError(J, Jfd), kRelTol) << "body " << m.body(b).name << " trial " << trial;
    }
  }
}

TEST_P(JacobianTest, CenterOfMassJacobianMatchesFiniteDifferences) {
  const RobotModel m = Model();
  std::mt19937 rng(7 + GetParam());
  RobotData d = m.MakeData(), dp = m.MakeData(), dm = m.MakeData();
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(m, &rng);
    ForwardKinematics(m, q, &d);
    Matrix3X J;
    CenterOfMassJacobian(m, d, &J);
    Matrix3X Jfd(3, m.nv());
    for (int i = 0; i < m.nv(); ++i) {
      ForwardKinematics(m, Step(m, q, i, kStep), &dp);
      ForwardKinematics(m, Step(m, q, i, -kStep), &dm);
      Jfd.col(i) = (CenterOfMass(m, dp) - CenterOfMass(m, dm)) / (2 * kStep);
    }
    EXPECT_LT(RelError(J, Jfd), kRelTol);
  }
}

TEST_P(JacobianTest, GravityIsGradientOfPotentialEnergy) {
  // g(q) = dV/dv with V = m g z_com: the generalized forces that hold the robot still.
  const RobotModel m = Model();
  std::mt19937 rng(11 + GetParam());
  RobotData d = m.MakeData(), dp = m.MakeData(), dm = m.MakeData();
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(m, &rng);
    ForwardKinematics(m, q, &d);
    const Eigen::VectorXd g = GravityGeneralizedForces(m, d);
    Eigen::VectorXd gfd(m.nv());
    for (int i = 0; i < m.nv(); ++i) {
      ForwardKinematics(m, Step(m, q, i, kStep), &dp);
      ForwardKinematics(m, Step(m, q, i, -kStep), &dm);
      const double Vp = m.total_mass() * 9.81 * CenterOfMass(m, dp).z();
      const double Vm = m.total_mass() * 9.81 * CenterOfMass(m, dm).z();
      gfd[i] = (Vp - Vm) / (2 * kStep);
    }
    EXPECT_LT(RelError(g, gfd), kRelTol);
  }
}

TEST_P(JacobianTest, WrenchGeneralizedForcesEqualJacobianTranspose) {
  const RobotModel m = Model();
  std::mt19937 rng(5 + GetParam());
  RobotData d = m.MakeData();
  const Vector3 p_BQ(-0.03, 0.07, 0.02);
  Wrench w;
  w << 3.0, -1.0, 7.5, 0.4, -0.2, 0.9;
  for (int trial = 0; trial < 5; ++trial) {
    ForwardKinematics(m, RandomConfiguration(m, &rng), &d);
    for (int b = 0; b < m.num_bodies(); ++b) {
      Matrix6X J;
      PointJacobian(m, d, b, p_BQ, &J);
      Eigen::VectorXd tau = Eigen::VectorXd::Zero(m.nv());
      AddWrenchGeneralizedForces(m, d, b, p_BQ, w, &tau);
      EXPECT_LT(RelError(tau, J.transpose() * w), 1e-12);
    }
  }
}

TEST_P(JacobianTest, TangentMapGivesCoordinateJacobian) {
  // J_q = J_v * TangentMap: compare with finite differences on the raw coordinates of q,
  // including an unnormalised quaternion.
  const RobotModel m = Model();
  std::mt19937 rng(3 + GetParam());
  RobotData d = m.MakeData(), dp = m.MakeData(), dm = m.MakeData();
  const int last = m.num_bodies() - 1;
  const Vector3 p_BQ(0.1, 0.0, -0.05);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q = RandomConfiguration(m, &rng);
    if (HasFreeFlyer(m.kind())) q.segment<4>(3) *= 1.7;
    ForwardKinematics(m, q, &d);
    Matrix6X J;
    PointJacobian(m, d, last, p_BQ, &J);
    const Eigen::MatrixXd Jq = J.topRows<3>() * TangentMap(m, q);
    Eigen::MatrixXd Jfd(3, m.nq());
    for (int i = 0; i < m.nq(); ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += kStep;
      qm[i] -= kStep;
      ForwardKinematics(m, qp, &dp);
      ForwardKinematics(m, qm, &dm);
      const size_t s = static_cast<size_t>(last);
      Jfd.col(i) = (dp.X_WB[s] * p_BQ - dm.X_WB[s] * p_BQ) / (2 * kStep);
    }
    EXPECT_LT(RelError(Jq, Jfd), kRelTol);
  }
}

TEST_P(JacobianTest, WrenchGeneralizedForceDerivativeMatchesFiniteDifferences) {
  const RobotModel m = Model();
  std::mt19937 rng(13 + GetParam());
  RobotData d = m.MakeData(), dp = m.MakeData(), dm = m.MakeData();
  const Vector3 p_BQ(0.04, -0.06, 0.09);
  Wrench w;
  w << 2.0, -4.0, 9.0, 0.7, 0.3, -0.5;
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(m, &rng);
    ForwardKinematics(m, q, &d);
    for (int b = 0; b < m.num_bodies(); ++b) {
      Eigen::MatrixXd D = Eigen::MatrixXd::Zero(m.nv(), m.nv());
      AddWrenchGeneralizedForcesDerivative(m, d, b, p_BQ, w, &D);
      Eigen::MatrixXd Dfd(m.nv(), m.nv());
      for (int i = 0; i < m.nv(); ++i) {
        ForwardKinematics(m, Step(m, q, i, kStep), &dp);
        ForwardKinematics(m, Step(m, q, i, -kStep), &dm);
        Eigen::VectorXd tp = Eigen::VectorXd::Zero(m.nv()), tm = tp;
        AddWrenchGeneralizedForces(m, dp, b, p_BQ, w, &tp);
        AddWrenchGeneralizedForces(m, dm, b, p_BQ, w, &tm);
        Dfd.col(i) = (tp - tm) / (2 * kStep);
      }
      EXPECT_LT(RelError(D, Dfd), kRelTol) << "body " << m.body(b).name << " trial " << trial;
    }
  }
}

TEST_P(JacobianTest, GravityDerivativeMatchesFiniteDifferences) {
  const RobotModel m = Model();
  std::mt19937 rng(17 + GetParam());
  RobotData d = m.MakeData(), dp = m.MakeData(), dm = m.MakeData();
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(m, &rng);
    ForwardKinematics(m, q, &d);
    const Eigen::MatrixXd D = GravityGeneralizedForcesDerivative(m, d);
    Eigen::MatrixXd Dfd(m.nv(), m.nv());
    for (int i = 0; i < m.nv(); ++i) {
      ForwardKinematics(m, Step(m, q, i, kStep), &dp);
      ForwardKinematics(m, Step(m, q, i, -kStep), &dm);
      Dfd.col(i) =
          (GravityGeneralizedForces(m, dp) - GravityGeneralizedForces(m, dm)) / (2 * kStep);
    }
    EXPECT_LT(RelError(D, Dfd), kRelTol) << "trial " << trial;
  }
}

std::string KindName(const ::testing::TestParamInfo<int>& info) {
  static const char* const kNames[] = {"FreeBase", "FixedBase", "RigidObject"};
  return kNames[info.param];
}

INSTANTIATE_TEST_SUITE_P(Kinds, JacobianTest, ::testing::Values(0, 1, 2), KindName);

TEST(RobotModel, RejectsMovingJointInRigidObject) {
  std::vector<Body> b(2);
  b[0].name = "a";
  b[1].name = "b";
  b[1].parent = 0;
  b[1].joint.name = "hinge";
  b[1].joint.type = JointType::kRevolute;
  EXPECT_THROW(RobotModel("obj", RobotKind::kRigidObject, b), InputError);
}

TEST(RobotModel, AdjacencyFollowsFixedJointsAndLinksWithoutGeometry) {
  std::vector<Body> bodies = testing::MakeBranchyFreeBase().bodies();
  CollisionGeometry g;
  g.size = Vector3(0.01, 0.01, 0.01);
  for (Body& b : bodies) b.geometries = {g};
  const RobotModel m("branchy", RobotKind::kFreeBase, bodies);
  const int a1 = *m.FindBody("a1"), a_tip = *m.FindBody("a_tip");
  const int b1 = *m.FindBody("b1"), b2 = *m.FindBody("b2"), b3 = *m.FindBody("b3");
  // a_tip is fixed to a2, so it is adjacent to a1 (a2's parent) but not to the root.
  EXPECT_TRUE(m.AreAdjacent(a1, a_tip));
  EXPECT_FALSE(m.AreAdjacent(0, a_tip));
  EXPECT_FALSE(m.AreAdjacent(a1, b3));
  EXPECT_FALSE(m.AreAdjacent(b1, b3));
  EXPECT_TRUE(m.AreAdjacent(b2, b3));
  // Without geometry on b2 (a zero-length link between two joints), b1 and b3 touch across it.
  bodies[static_cast<size_t>(b2)].geometries.clear();
  const RobotModel m2("branchy", RobotKind::kFreeBase, bodies);
  EXPECT_TRUE(m2.AreAdjacent(b1, b3));
  EXPECT_FALSE(m2.AreAdjacent(0, b3));
  EXPECT_EQ(m.nq(), 12);
  EXPECT_EQ(m.nv(), 11);
}

}  // namespace
}  // namespace mcsp

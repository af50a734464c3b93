// Contact equations (1)-(4): zero on a contact built to hold, analytic Jacobians against finite
// differences for both robots and the placement, and recovery of (x, y, theta).
#include "core/contact_equations.h"

#include <gtest/gtest.h>

#include "core/configuration.h"
#include "tests/core/test_robots.h"

namespace mcsp {
namespace {

constexpr double kStep = 1e-6;

Surface MakeSurface(int body, const Isometry3& X_BS) {
  Surface s;
  s.body = body;
  s.X_BS = X_BS;
  s.polygon = {{-0.1, -0.1}, {0.1, -0.1}, {0.1, 0.1}, {-0.1, 0.1}};
  return s;
}

SurfaceFrame FrameOf(const RobotModel& m, const Eigen::VectorXd& q, const Surface& s) {
  RobotData d = m.MakeData();
  ForwardKinematics(m, q, &d);
  return ComputeSurfaceFrame(d.X_WB[static_cast<size_t>(s.body)], s);
}

TEST(ContactEquations, ZeroForSoleOnGroundWithKnownPlacement) {
  // Ground surface: origin at the world origin, z pointing down into the ground.
  SurfaceFrame ground{Vector3::Zero(), Vector3::UnitX(), -Vector3::UnitY(), -Vector3::UnitZ()};
  // Sole: z up into the foot, rotated by theta about the vertical, at (x, y) on the ground.
  const double theta = 0.4, x = 0.3, y = -0.2;
  // x1 = c x2 + s y2 with y2 = -Y: the sole's x axis is X turned by -theta about world z.
  const Vector3 x1 = std::cos(theta) * ground.x + std::sin(theta) * ground.y;
  const Vector3 z1 = Vector3::UnitZ();
  SurfaceFrame sole{Vector3(x, -y, 0.0), x1, z1.cross(x1), z1};
  const Placement p{x, y, theta};
  EXPECT_LT(ContactEquations(sole, ground, p).norm(), 1e-12);
  const RecoveredPlacement rec = RecoverPlacement(sole, ground);
  EXPECT_NEAR(rec.placement.x, x, 1e-12);
  EXPECT_NEAR(rec.placement.y, y, 1e-12);
  EXPECT_NEAR(rec.placement.theta, theta, 1e-12);
  EXPECT_LT(rec.closure_error, 1e-12);
  // Lift the sole 5 cm: the gap shows it, the contact no longer holds.
  sole.o.z() += 0.05;
  const RecoveredPlacement lifted = RecoverPlacement(sole, ground);
  EXPECT_NEAR(lifted.gap, 0.05, 1e-12);
  EXPECT_NEAR(lifted.closure_error, 0.05, 1e-12);
}

TEST(ContactEquations, SwappedPlacementDescribesTheSameContact) {
  SurfaceFrame a{Vector3(0.1, 0.2, 0.3), Vector3::UnitX(), Vector3::UnitY(), Vector3::UnitZ()};
  const Placement p{0.25, -0.15, 1.1};
  // Build b so that a sits on b with placement p: solve (1)-(4) for b's frame.
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  SurfaceFrame b;
  b.z = -a.z;
  // x1 = c x2 + s y2 and y1 = s x2 - c y2  =>  x2 = c x1 + s y1, y2 = s x1 - c y1.
  b.x = c * a.x + s * a.y;
  b.y = s * a.x - c * a.y;
  b.o = a.o - p.x * b.x - p.y * b.y;
  ASSERT_LT(ContactEquations(a, b, p).norm(), 1e-12);
  EXPECT_LT(ContactEquations(b, a, SwappedPlacement(p)).norm(), 1e-12);
}

// Robot r1 (free base) touches robot r2 (fixed arm); random configurations need not close the
// contact: the Jacobian is checked everywhere, not only on the constraint manifold.
TEST(ContactEquations, JacobiansMatchFiniteDifferences) {
  const RobotModel m1 = testing::MakeBranchyFreeBase();
  const RobotModel m2 =
      testing::MakePlanarArm(MakeIsometry(RotationFromRpy(Vector3(0.2, 0.1, 0)), Vector3(1, 0, 0)));
  const Surface s1 = MakeSurface(
      *m1.FindBody("a_tip"),
      MakeIsometry(RotationFromRpy(Vector3(0.3, 0.1, -0.4)), Vector3(0.02, 0.03, 0.04)));
  const Surface s2 = MakeSurface(
      3, MakeIsometry(RotationFromRpy(Vector3(-0.5, 0.2, 0.9)), Vector3(0.1, -0.05, 0.0)));
  std::mt19937 rng(99);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q1 = RandomConfiguration(m1, &rng);
    const Eigen::VectorXd q2 = RandomConfiguration(m2, &rng);
    const Placement p{0.3 * trial - 1.0, 0.1 * trial, 0.5 * trial - 2.0};
    RobotData d1 = m1.MakeData(), d2 = m2.MakeData();
    ForwardKinematics(m1, q1, &d1);
    ForwardKinematics(m2, q2, &d2);
    Matrix6X J1, J2;
    PointJacobian(m1, d1, s1.body, s1.X_BS.translation(), &J1);
    PointJacobian(m2, d2, s2.body, s2.X_BS.translation(), &J2);
    const SurfaceFrame f1 = FrameOf(m1, q1, s1), f2 = FrameOf(m2, q2, s2);
    ContactEquationsJacobian jac;
    ComputeContactEquationsJacobian(f1, J1, f2, J2, p, &jac);

    Matrix12X fd1(12, m1.nv()), fd2(12, m2.nv());
    for (int i = 0; i < m1.nv(); ++i) {
      Eigen::VectorXd v = Eigen::VectorXd::Zero(m1.nv());
      v[i] = kStep;
      fd1.col(i) = (ContactEquations(FrameOf(m1, Integrate(m1, q1, v), s1), f2, p) -
                    ContactEquations(FrameOf(m1, Integrate(m1, q1, -v), s1), f2, p)) /
                   (2 * kStep);
    }
    for (int i = 0; i < m2.nv(); ++i) {
      Eigen::VectorXd v = Eigen::VectorXd::Zero(m2.nv());
      v[i] = kStep;
      fd2.col(i) = (ContactEquations(f1, FrameOf(m2, Integrate(m2, q2, v), s2), p) -
                    ContactEquations(f1, FrameOf(m2, Integrate(m2, q2, -v), s2), p)) /
                   (2 * kStep);
    }
    Eigen::Matrix<double, 12, 3> fdp;
    for (int k = 0; k < 3; ++k) {
      Placement pp = p, pm = p;
      double* fp[3] = {&pp.x, &pp.y, &pp.theta};
      double* fm[3] = {&pm.x, &pm.y, &pm.theta};
      *fp[k] += kStep;
      *fm[k] -= kStep;
      fdp.col(k) = (ContactEquations(f1, f2, pp) - ContactEquations(f1, f2, pm)) / (2 * kStep);
    }
    auto rel = [](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
      return (a - b).norm() / std::max(1.0, b.norm());
    };
    EXPECT_LT(rel(jac.d_v1, fd1), 1e-6) << "trial " << trial;
    EXPECT_LT(rel(jac.d_v2, fd2), 1e-6) << "trial " << trial;
    EXPECT_LT(rel(jac.d_placement, fdp), 1e-6) << "trial " << trial;
  }
}

TEST(ContactEquations, EnvironmentSideHasNoColumns) {
  const RobotModel cube = testing::MakeCube();
  Surface bottom =
      MakeSurface(0, MakeIsometry(RotationFromRpy(Vector3(M_PI, 0, 0)), Vector3(0, 0, -0.1)));
  bottom.X_BS.linear() = Matrix3::Identity();  // z up, into the cube
  const SurfaceFrame ground{Vector3::Zero(), Vector3::UnitX(), -Vector3::UnitY(),
                            -Vector3::UnitZ()};
  Eigen::VectorXd q = cube.NeutralConfiguration();
  q[2] = 0.1;
  RobotData d = cube.MakeData();
  ForwardKinematics(cube, q, &d);
  Matrix6X J1;
  PointJacobian(cube, d, 0, bottom.X_BS.translation(), &J1);
  const Matrix6X J2(6, 0);
  const SurfaceFrame f1 = ComputeSurfaceFrame(d.X_WB[0], bottom);
  const RecoveredPlacement rec = RecoverPlacement(f1, ground);
  EXPECT_LT(rec.closure_error, 1e-12);  // resting cube: contact holds
  ContactEquationsJacobian jac;
  ComputeContactEquationsJacobian(f1, J1, ground, J2, rec.placement, &jac);
  EXPECT_EQ(jac.d_v2.cols(), 0);
  EXPECT_EQ(jac.d_v1.cols(), 6);
}

}  // namespace
}  // namespace mcsp

// The contact equations (1)-(4) of the paper for a contact (r1, s1, r2, s2, x, y, theta):
//   (1) z1 = -z2
//   (2) x1 = cos(theta) x2 + sin(theta) y2
//   (3) y1 = sin(theta) x2 - cos(theta) y2
//   (4) o1 = o2 + x x2 + y y2
// as a 12-vector residual (zero when the contact holds), with analytic Jacobians with respect
// to the tangent vectors of the two robots and to the placement (x, y, theta); and the map
// p_{R^2 x S^1} that recovers the placement from a configuration.
#pragma once

#include <Eigen/Core>

#include "core/contact.h"
#include "core/kinematics.h"
#include "core/surface.h"

namespace mcsp {

using ContactResidual = Eigen::Matrix<double, 12, 1>;
using Matrix12X = Eigen::Matrix<double, 12, Eigen::Dynamic>;

ContactResidual ContactEquations(const SurfaceFrame& f1, const SurfaceFrame& f2,
                                 const Placement& p);

struct ContactEquationsJacobian {
  Matrix12X d_v1;                            // 12 x nv of robot r1
  Matrix12X d_v2;                            // 12 x nv of robot r2 (0 columns for environment)
  Eigen::Matrix<double, 12, 3> d_placement;  // columns x, y, theta
};

// J1 and J2 are the PointJacobian of each surface origin on its body (linear rows: velocity of
// o, angular rows: angular velocity of the body). When r1 == r2 the two blocks refer to the same
// tangent vector and the caller adds them.
void ComputeContactEquationsJacobian(const SurfaceFrame& f1, const Matrix6X& J1,
                                     const SurfaceFrame& f2, const Matrix6X& J2, const Placement& p,
                                     ContactEquationsJacobian* out);

struct RecoveredPlacement {
  Placement placement;
  // Residual norm of (1)-(4) with the recovered placement: zero when the surfaces are in
  // contact; otherwise it measures normal misalignment and the gap along the normal.
  double closure_error = 0.0;
  double gap = 0.0;  // (o1 - o2) . (-z2): signed distance of o1 in front of surface 2
};

// p_{R^2 x S^1}: x = (o1 - o2).x2, y = (o1 - o2).y2, theta = atan2(x1.y2, x1.x2).
RecoveredPlacement RecoverPlacement(const SurfaceFrame& f1, const SurfaceFrame& f2);

}  // namespace mcsp

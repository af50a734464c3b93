// Curved surfaces as the paper handles the ball: a planar patch tangent to a sphere. A contact
// on the patch at local coordinates (u, v) is projected back onto the sphere: the contact
// point is P = c + R n with n the direction from the centre c to the patch point
// o + u x + v y, the inward normal there is -n, and the tangent axes are the patch axes
// projected onto the tangent plane at P (x' = normalise(x - (x.z') z'), y' = z' x x').
#pragma once

#include <Eigen/Core>

#include "core/surface.h"

namespace mcsp {

struct ProjectedFrame {
  SurfaceFrame frame;  // in the surface's body frame
  // Derivatives by (u, v) of the origin and axes, body frame.
  Eigen::Matrix<double, 3, 2> d_o, d_x, d_y, d_z;
};

// The contact frame on a curved surface (sphere_radius > 0) at patch coordinates (u, v).
ProjectedFrame ProjectOntoSphere(const Surface& surface, double u, double v);

}  // namespace mcsp

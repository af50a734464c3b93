// Where the forces of a contact act. Of its two surfaces, the one with the smaller polygon is
// the bearer: its polygon vertices are the points where vertex forces act, and they must lie
// inside the other surface's polygon (polygon inclusion). Forces are applied to the bearer's
// body; the other body receives the opposite (Newton's third law) at the matching points of its
// own surface, given by the contact's placement.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/kinematics.h"
#include "core/robot_system.h"

namespace mcsp {

struct ContactPatch {
  int bearer = -1;  // surface index
  int other = -1;   // surface index
  ContactType type = ContactType::kUnilateral;
  double friction = 0.0;                    // min of the two surfaces' mu
  std::vector<Vector3> p_bearer;            // vertices on the bearer's body, body frame
  std::vector<Vector3> p_other;             // the same points on the other body, its body frame
  Vector3 origin_bearer = Vector3::Zero();  // bearer surface origin, bearer body frame
  Vector3 origin_other = Vector3::Zero();   // the matching point on the other body
};

ContactPatch MakeContactPatch(const RobotSystem& system, const Contact& contact);

// The bearer's vertices in the other surface's 2-D coordinates, as a function of the contact's
// placement, and their derivatives with respect to (x, y, theta): d_placement[i] is 2 x 3.
struct BearerVerticesOnOther {
  std::vector<Eigen::Vector2d> points;
  std::vector<Eigen::Matrix<double, 2, 3>> d_placement;
};
BearerVerticesOnOther ComputeBearerVerticesOnOther(const RobotSystem& system,
                                                   const SurfacePair& pair, const Placement& p);

// Signed margins of the points inside a convex counter-clockwise polygon, one per
// (point, edge): cross(b - a, p - a) / |b - a|, >= 0 inside.
std::vector<double> PolygonInclusionMargins(const std::vector<Eigen::Vector2d>& polygon,
                                            const std::vector<Eigen::Vector2d>& points);

// The frames, in their body frames, between which the contact equations (1)-(4) hold, and
// their derivatives by the placement (x, y, theta). For planar surfaces these are the surface
// frames and the contact's own placement. When the larger surface of the pair (the non-bearer)
// is curved, its frame is the projection onto the sphere at the point under the bearer's
// origin, and the equations hold with the placement (0, 0, theta) between the two frames.
struct ContactSide {
  SurfaceFrame frame_B;
  Eigen::Matrix3d d_o = Eigen::Matrix3d::Zero(), d_x = Eigen::Matrix3d::Zero(),
                  d_y = Eigen::Matrix3d::Zero(), d_z = Eigen::Matrix3d::Zero();
};
struct ContactSides {
  ContactSide s1, s2;
  Placement effective;  // the placement to use in (1)-(4)
  bool curved = false;  // effective is (0, 0, theta)
};
ContactSides ResolveContactSides(const RobotSystem& system, const SurfacePair& pair,
                                 const Placement& p);

// The residual of (1)-(4) for a contact, given the world poses of the two surfaces' bodies.
Eigen::Matrix<double, 12, 1> ContactResidualOf(const RobotSystem& system, const Contact& contact,
                                               const Isometry3& X_WB1, const Isometry3& X_WB2);

// Forces carried by one contact: world-frame forces at the bearer's vertices (unilateral), or a
// wrench about the bearer surface origin (bilateral); applied to the bearer's body.
struct ContactForce {
  std::vector<Vector3> vertex_forces;
  Wrench wrench = Wrench::Zero();
};

}  // namespace mcsp

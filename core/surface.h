// Surface (r, s) = (b, T): a convex planar polygon patch rigidly attached to body b of robot r,
// with frame T = (o, x, y, z), z the inward normal (pointing into the body), x and y tangent.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/spatial.h"

namespace mcsp {

// Unilateral contacts push (Coulomb friction, coefficient mu); bilateral contacts are fixed
// grasps that can pull as well (hands on handles or bars). A contact is bilateral when either
// of its surfaces is.
enum class ContactType { kUnilateral, kBilateral };

struct Surface {
  std::string name;  // unique within its robot
  int robot = -1;    // index into RobotSystem::robots()
  int body = -1;     // body index within that robot
  Isometry3 X_BS = Isometry3::Identity();
  std::vector<Eigen::Vector2d> polygon;  // counter-clockwise vertices in the (x, y) plane of S
  ContactType type = ContactType::kUnilateral;
  double friction = 1.0;  // Coulomb mu
  // Which surfaces this one may touch, as "robot/surface" glob patterns ('*' and '?'); empty
  // means any. A pair is a candidate only if both surfaces accept each other.
  std::vector<std::string> contact_with;
  // > 0: the patch is tangent at its origin to a sphere of this radius whose centre lies along
  // +z; contact points on it are projected back onto the sphere (core/curved_surface.h).
  double sphere_radius = 0.0;
};

// The surface frame expressed in world, for a given pose of its body.
struct SurfaceFrame {
  Vector3 o, x, y, z;
};
SurfaceFrame ComputeSurfaceFrame(const Isometry3& X_WB, const Surface& surface);

// What is wrong with a contact polygon, if anything.
enum class PolygonStatus {
  kValid,
  kTooFewVertices,      // fewer than 3
  kCoincidentVertices,  // two consecutive vertices at the same point
  kClockwise,           // negative area: listed clockwise
  kNotConvex,           // a vertex where the boundary does not turn strictly left
  kSelfIntersecting,    // left turns only, but winding more than once (a pentagram)
  kNoArea,              // 3-D points collinear or enclosing nothing
  kNotPlanar,           // 3-D points off their mean plane by more than the tolerance
};
const char* ToString(PolygonStatus s);

// The status, and for an invalid polygon the reason with the vertex it concerns, for an error
// message that the caller prefixes with the file and field.
struct PolygonCheck {
  PolygonStatus status = PolygonStatus::kValid;
  std::string message;
  bool ok() const { return status == PolygonStatus::kValid; }
};

// kValid if the polygon has at least 3 distinct vertices, is strictly convex and
// counter-clockwise.
PolygonCheck CheckConvexPolygon(const std::vector<Eigen::Vector2d>& polygon);

// Polygon from 3-D points given in the body frame. The points must be coplanar within tol and
// counter-clockwise when seen from outside the body: the outward normal follows the right-hand
// rule, so the frame z (inward) is its opposite. The frame origin is the vertex centroid and x
// points from it along the first edge direction. X_BS and polygon are meaningful only when the
// check is ok.
PolygonCheck SurfaceFromPoints(const std::vector<Vector3>& points_B, double tol, Isometry3* X_BS,
                               std::vector<Eigen::Vector2d>* polygon);

// Signed area of a polygon: > 0 when counter-clockwise.
double PolygonArea(const std::vector<Eigen::Vector2d>& polygon);

// True if name matches the glob pattern (only '*' and '?' are special).
bool GlobMatch(const std::string& pattern, const std::string& name);

}  // namespace mcsp

// Collision shapes attached to bodies: the URDF primitives, and convex hulls of mesh files.
#pragma once

#include <memory>
#include <string>

#include "core/convex_hull.h"
#include "core/spatial.h"

namespace mcsp {

struct CollisionGeometry {
  enum class Shape { kBox, kCylinder, kSphere, kConvex };
  Shape shape = Shape::kBox;
  // Box: full side lengths; cylinder: (radius, length along local z, unused); sphere: (radius).
  Vector3 size = Vector3::Zero();
  Isometry3 X_BG = Isometry3::Identity();  // geometry frame G in body frame B
  // kConvex: the hull in G (the mesh's own frame, scale applied), shared by copies of a model.
  std::shared_ptr<const ConvexHull> hull;
  // kConvex: the mesh file it was made from, as the URDF names it (for messages).
  std::string mesh;
  // The URDF <collision name>, often empty (for messages).
  std::string name;
};

// Signed distance of the point p_B (body frame) from the geometry (m): > 0 outside, < 0 inside
// (minus the distance to the surface). Decides which of a body's shapes carry a contact surface
// drawn on it, and which touch its outline.
double SignedDistanceToGeometry(const CollisionGeometry& g, const Vector3& p_B);

// |SignedDistanceToGeometry|: how far the point is from the geometry's surface, inside or out.
double DistanceToGeometrySurface(const CollisionGeometry& g, const Vector3& p_B);

// Radius of a sphere about the geometry frame's origin that holds the whole shape: a point
// farther than r + d from the origin is more than d from the shape (cheap bounds before exact
// distances, on bodies of thousands of shapes).
double BoundingRadius(const CollisionGeometry& g);

}  // namespace mcsp

// The flat faces of a collision geometry, where a contact surface can be drawn: a box's six
// sides, a cylinder's two caps, the coplanar facets of a convex hull merged into polygons.
// mcsp-surfaces proposes contact surfaces from them, so a user need not read a sole off a mesh.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/collision_geometry.h"
#include "core/surface.h"

namespace mcsp {

struct FlatFace {
  Vector3 centre = Vector3::Zero();           // area centroid, body frame
  Vector3 outward_normal = Vector3::UnitZ();  // unit, body frame, pointing out of the shape
  // Convex polygon in the face plane, body frame, counter-clockwise seen from outside.
  std::vector<Vector3> polygon;
  double area = 0.0;
};

struct FlatFaceOptions {
  // Hull facets whose normals differ by less than this (rad) and whose planes lie within
  // plane_tolerance of each other form one face: a mesh's sole is many triangles, and its hull
  // can be slightly bent.
  double angle_tolerance = 0.02;
  double plane_tolerance = 0.001;  // m
  int cylinder_cap_sides = 16;     // caps as inscribed regular polygons
  int max_polygon_vertices = 8;    // kept by dropping the vertex that costs the least area
};

// Faces of the geometry in its body's frame (X_BG applied), largest first. A sphere has none.
std::vector<FlatFace> FlatFaces(const CollisionGeometry& g, const FlatFaceOptions& options);

// The convex hull of 2-D points, counter-clockwise, without collinear points; fewer than 3
// points when they are (nearly) collinear.
std::vector<Eigen::Vector2d> ConvexHull2d(std::vector<Eigen::Vector2d> points);

// The polygon with vertices removed, each time the one whose removal loses the least area,
// until it has at most max_vertices (>= 3). The result lies inside the input.
std::vector<Eigen::Vector2d> SimplifyPolygon(std::vector<Eigen::Vector2d> polygon,
                                             int max_vertices);

}  // namespace mcsp

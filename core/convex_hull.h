// A convex polytope given by its vertices and outward-oriented triangles: the collision shape a
// mesh becomes (io/ builds it from the mesh file; solver/ hands it to FCL). Vertices are in the
// geometry frame. The hull is plain data, so it can travel inside a DDS message to a worker
// that has no mesh files.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/spatial.h"

namespace mcsp {

// Upper bounds a hull may reach, whoever made it: they bound what a hull from a file or a DDS
// sample can cost in every distance query (support functions scan all vertices).
inline constexpr int kMaxHullVertices = 1024;
inline constexpr int kMaxHullTriangles = 2 * kMaxHullVertices;

struct ConvexHull {
  std::vector<Vector3> vertices;
  // Vertex indices, counter-clockwise seen from outside: (b - a) x (c - a) points outward.
  std::vector<std::array<int, 3>> triangles;
};

// Throws InputError naming `where` unless the hull is a closed convex polytope within the
// bounds above: at least 4 vertices, finite coordinates, indices in range, triangles of
// positive area facing outward, every vertex on the inner side of every triangle's plane
// (within 1e-9 of the hull's size).
void CheckConvexHull(const ConvexHull& hull, const std::string& where);

// max over the vertices of u . v (u in the hull's frame).
double HullSupport(const ConvexHull& hull, const Vector3& u);

// Largest distance of a vertex from the frame origin.
double HullRadius(const ConvexHull& hull);

// The point of the hull's surface nearest to p: on the nearest triangle for a point outside,
// the projection onto the nearest face plane for a point inside (for a convex polytope that
// projection lies on the face). `normal` is the outward unit normal there for a point inside,
// and the unit direction from the point found to p for a point outside.
struct HullSurfacePoint {
  Vector3 point = Vector3::Zero();
  Vector3 normal = Vector3::UnitZ();
  double distance = 0.0;  // |p - point|
  bool inside = false;
};
HullSurfacePoint NearestHullSurfacePoint(const ConvexHull& hull, const Vector3& p);

}  // namespace mcsp

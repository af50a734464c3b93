// Convex hulls of mesh points (qhull), simplified to a bounded number of vertices so that a
// distance query stays cheap and smooth: the collision shape mcsp uses for a mesh.
#pragma once

#include <string>
#include <vector>

#include "core/convex_hull.h"

namespace mcsp {

struct HullOptions {
  // The hull keeps at most this many vertices. Points are added greedily, always the one
  // farthest outside the hull so far, so the kept hull lies inside the mesh's hull and the
  // farthest any mesh point lies outside it is max_deviation below.
  int max_vertices = 64;
  // A flat mesh (a plane, a sheet) is given this thickness behind its plane, in metres: a
  // convex shape needs volume.
  double flat_thickness = 1e-3;
};

struct HullResult {
  ConvexHull hull;
  int input_points = 0;
  int full_hull_vertices = 0;  // of the unsimplified hull
  // The largest distance from a mesh point to the kept hull (0 when nothing was dropped):
  // how far the collision shape may lie inside the mesh.
  double max_deviation = 0.0;
  bool flat = false;  // the points were flat and were given flat_thickness
};

// Throws InputError naming `where` for fewer than 4 points, points that span no area, or a
// qhull failure.
HullResult BuildConvexHull(const std::vector<Vector3>& points, const HullOptions& options,
                           const std::string& where);

// Distance from p to the hull (0 inside): the exact Euclidean distance to its nearest triangle.
double DistanceOutsideHull(const ConvexHull& hull, const Vector3& p);

}  // namespace mcsp

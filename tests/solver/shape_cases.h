// Shapes, objects and poses shared by the collision distance tests and the distance benchmark
// (bench/distance_bench.cc): robot-sized primitives and a hull, one rigid object per shape.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "core/collision_geometry.h"
#include "core/spatial.h"
#include "solver/collision_model.h"

namespace mcsp::testing {

CollisionGeometry Geom(CollisionGeometry::Shape shape, const Vector3& size,
                       const Isometry3& X_BG = Isometry3::Identity());
// The convex hull of the points, as a mesh becomes one.
CollisionGeometry Hull(const std::vector<Vector3>& points,
                       const Isometry3& X_BG = Isometry3::Identity());
// The corners of a box of these sides, centred at the origin.
std::vector<Vector3> BoxCorners(const Vector3& size);
// An irregular convex polytope of robot-link size: 40 points on an ellipsoid.
std::vector<Vector3> EllipsoidPoints();
RobotModel Object(const std::string& name, std::vector<CollisionGeometry> geometries);
// One single-body rigid object per entry; pair (i, j) is {{i, 0}, {j, 0}}.
CollisionModel ObjectsModel(const std::vector<std::vector<CollisionGeometry>>& objects);
CollisionPair P(int i, int j);
Isometry3 At(const Vector3& p, const Matrix3& R = Matrix3::Identity());
Matrix3 RandomRotation(std::mt19937* rng);
Vector3 RandomUnit(std::mt19937* rng);

struct ShapeCase {
  const char* name;
  CollisionGeometry geometry;
};
// Robot-sized shapes with offsets in their body frames, so that body and geometry frames
// differ: box, cylinder, sphere, box2, cylinder2, hull (indices 0..5).
std::vector<ShapeCase> RobotSizedShapes();
// Places B so that its geometry centre lies along dir from A's geometry centre, at the distance
// target (bisection on the distance; centres coinciding means penetration).
Isometry3 PlaceAtDistance(const CollisionModel& m, const CollisionPair& pair, const Isometry3& X_WA,
                          const CollisionGeometry& ga, const Matrix3& R_WB,
                          const CollisionGeometry& gb, const Vector3& dir, double target);

}  // namespace mcsp::testing

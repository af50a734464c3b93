// DistanceToGeometrySurface: known answers inside and outside each primitive and a hull.
#include "core/collision_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace mcsp {
namespace {

using Shape = CollisionGeometry::Shape;

CollisionGeometry Geom(Shape shape, const Vector3& size, const Vector3& at = Vector3::Zero()) {
  CollisionGeometry g;
  g.shape = shape;
  g.size = size;
  g.X_BG = MakeIsometry(Matrix3::Identity(), at);
  return g;
}

TEST(DistanceToGeometrySurface, Box) {
  // Sides 2 x 1 x 0.5, centred at (1, 0, 0).
  const CollisionGeometry box = Geom(Shape::kBox, Vector3(2, 1, 0.5), Vector3(1, 0, 0));
  EXPECT_NEAR(DistanceToGeometrySurface(box, Vector3(1, 0, 0)), 0.25, 1e-12);    // centre
  EXPECT_NEAR(DistanceToGeometrySurface(box, Vector3(1, 0, 0.25)), 0.0, 1e-12);  // on top
  EXPECT_NEAR(DistanceToGeometrySurface(box, Vector3(1, 0, 1.25)), 1.0, 1e-12);  // above
  EXPECT_NEAR(DistanceToGeometrySurface(box, Vector3(3, 1.5, 0)), std::sqrt(2.0), 1e-12);
}

TEST(DistanceToGeometrySurface, CylinderAndSphere) {
  const CollisionGeometry cyl = Geom(Shape::kCylinder, Vector3(0.5, 2.0, 0.0));
  EXPECT_NEAR(DistanceToGeometrySurface(cyl, Vector3(0, 0, 0)), 0.5, 1e-12);
  EXPECT_NEAR(DistanceToGeometrySurface(cyl, Vector3(0, 0, 0.9)), 0.1, 1e-12);
  EXPECT_NEAR(DistanceToGeometrySurface(cyl, Vector3(1.5, 0, 0)), 1.0, 1e-12);
  EXPECT_NEAR(DistanceToGeometrySurface(cyl, Vector3(0.8, 0, 1.4)), 0.5, 1e-12);  // 0.3, 0.4
  const CollisionGeometry ball = Geom(Shape::kSphere, Vector3(0.1, 0, 0), Vector3(0, 0, 1));
  EXPECT_NEAR(DistanceToGeometrySurface(ball, Vector3(0, 0, 1)), 0.1, 1e-12);
  EXPECT_NEAR(DistanceToGeometrySurface(ball, Vector3(0, 0.5, 1)), 0.4, 1e-12);
}

TEST(DistanceToGeometrySurface, HullLikeTheBoxItSpans) {
  // The unit cube as a hull: 8 vertices, 12 outward triangles.
  auto hull = std::make_shared<ConvexHull>();
  for (double x : {-0.5, 0.5})
    for (double y : {-0.5, 0.5})
      for (double z : {-0.5, 0.5}) hull->vertices.push_back(Vector3(x, y, z));
  // Vertex index = 4 (x > 0) + 2 (y > 0) + (z > 0).
  hull->triangles = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                     {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
  CheckConvexHull(*hull, "unit cube");
  CollisionGeometry g;
  g.shape = Shape::kConvex;
  g.hull = hull;
  const CollisionGeometry box = Geom(Shape::kBox, Vector3(1, 1, 1));
  for (const Vector3& p : {Vector3(0, 0, 0), Vector3(0.1, 0.2, 0.45), Vector3(0.2, 0, 2),
                           Vector3(1, 1, 1), Vector3(-0.7, 0.1, -0.2)}) {
    EXPECT_NEAR(DistanceToGeometrySurface(g, p), DistanceToGeometrySurface(box, p), 1e-9)
        << p.transpose();
  }
}

}  // namespace
}  // namespace mcsp

// Flat faces of collision geometries: a box's sides, a cylinder's caps and a hull's merged
// facets with known areas, normals and centres; the 2-D hull and the polygon simplification.
#include "core/flat_faces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace mcsp {
namespace {

using Shape = CollisionGeometry::Shape;

// Outward normals of the face polygons, from their vertex order.
Vector3 PolygonNormal(const std::vector<Vector3>& p) {
  Vector3 n = Vector3::Zero();
  for (size_t i = 0; i < p.size(); ++i) n += p[i].cross(p[(i + 1) % p.size()]);
  return n.normalized();
}

TEST(FlatFaces, BoxSidesLargestFirstWithOutwardNormals) {
  CollisionGeometry box;
  box.shape = Shape::kBox;
  box.size = Vector3(0.2, 0.1, 0.02);  // a sole plate
  box.X_BG = MakeIsometry(RotationFromRpy(Vector3(0, 0, M_PI / 2)), Vector3(0, 0, -0.05));
  const std::vector<FlatFace> faces = FlatFaces(box, {});
  ASSERT_EQ(faces.size(), 6u);
  EXPECT_NEAR(faces[0].area, 0.02, 1e-12);
  EXPECT_NEAR(faces[1].area, 0.02, 1e-12);
  EXPECT_NEAR(faces[2].area, 0.004, 1e-12);
  EXPECT_NEAR(faces[5].area, 0.002, 1e-12);
  for (const FlatFace& f : faces) {
    EXPECT_EQ(f.polygon.size(), 4u);
    EXPECT_NEAR(std::abs(f.outward_normal.norm() - 1.0), 0.0, 1e-12);
    EXPECT_LT((PolygonNormal(f.polygon) - f.outward_normal).norm(), 1e-9) << "not CCW outside";
    // Outward: from the box centre through the face centre.
    EXPECT_GT((f.centre - box.X_BG.translation()).dot(f.outward_normal), 0.0);
  }
  // The two big faces are the bottom (z = -0.06) and the top (z = -0.04).
  EXPECT_NEAR(std::abs(faces[0].centre.z() + 0.05), 0.01, 1e-12);
  EXPECT_NEAR(std::abs(faces[0].outward_normal.z()), 1.0, 1e-12);
}

TEST(FlatFaces, CylinderCapsAndNoFaceOnASphere) {
  CollisionGeometry cyl;
  cyl.shape = Shape::kCylinder;
  cyl.size = Vector3(0.1, 0.5, 0);
  const std::vector<FlatFace> faces = FlatFaces(cyl, {});
  ASSERT_EQ(faces.size(), 2u);
  // The inscribed 16-gon: (16/2) r^2 sin(2 pi / 16).
  EXPECT_NEAR(faces[0].area, 8 * 0.01 * std::sin(2 * M_PI / 16), 1e-12);
  EXPECT_NEAR(std::abs(faces[0].centre.z()), 0.25, 1e-12);
  CollisionGeometry ball;
  ball.shape = Shape::kSphere;
  ball.size = Vector3(0.1, 0, 0);
  EXPECT_TRUE(FlatFaces(ball, {}).empty());
}

TEST(FlatFaces, HullFacetsMergeIntoOneFacePerSide) {
  // A 0.3 x 0.1 x 0.05 box as a triangulated hull with extra points on its bottom face, as a
  // mesh's sole has: still one bottom face of the full area.
  auto hull = std::make_shared<ConvexHull>();
  const Vector3 h(0.15, 0.05, 0.025);
  for (double x : {-1.0, 1.0})
    for (double y : {-1.0, 1.0})
      for (double z : {-1.0, 1.0}) hull->vertices.push_back(Vector3(x, y, z).cwiseProduct(h));
  hull->triangles = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5},
                     {0, 5, 1}, {2, 3, 7}, {2, 7, 6}, {1, 5, 7}, {1, 7, 3}};
  // Bottom (z < 0: vertices 0, 2, 4, 6) as a fan around an extra centre vertex 8.
  hull->vertices.push_back(Vector3(0.02, 0.01, -0.025));
  hull->triangles.push_back({8, 2, 6});
  hull->triangles.push_back({8, 6, 4});
  hull->triangles.push_back({8, 4, 0});
  hull->triangles.push_back({8, 0, 2});
  CheckConvexHull(*hull, "sole");
  CollisionGeometry g;
  g.shape = Shape::kConvex;
  g.hull = hull;
  const std::vector<FlatFace> faces = FlatFaces(g, {});
  ASSERT_EQ(faces.size(), 6u);
  int bottoms = 0;
  for (const FlatFace& f : faces) {
    if (f.outward_normal.z() < -0.99) {
      ++bottoms;
      EXPECT_NEAR(f.area, 0.03, 1e-12);
      EXPECT_EQ(f.polygon.size(), 4u);
      EXPECT_NEAR(f.centre.norm() - 0.025, 0.0, 1e-12);  // (0, 0, -0.025)
    }
    EXPECT_LT((PolygonNormal(f.polygon) - f.outward_normal).norm(), 1e-9);
  }
  EXPECT_EQ(bottoms, 1);
  EXPECT_NEAR(faces[0].area, 0.03, 1e-12);
}

TEST(FlatFaces, ConvexHull2dAndSimplify) {
  const std::vector<Eigen::Vector2d> hull = ConvexHull2d(
      {{0, 0}, {1, 0}, {0.5, 0.5}, {1, 1}, {0, 1}, {0.5, 0}, {0.2, 0.7}});  // + inner, collinear
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_NEAR(PolygonArea(hull), 1.0, 1e-12);  // counter-clockwise: positive
  // An octagon loses its cheapest corners first; a square stays.
  std::vector<Eigen::Vector2d> octagon;
  for (int k = 0; k < 8; ++k) {
    const double t = 2 * M_PI * k / 8;
    octagon.emplace_back((k % 2 ? 0.9 : 1.0) * std::cos(t), (k % 2 ? 0.9 : 1.0) * std::sin(t));
  }
  const std::vector<Eigen::Vector2d> four = SimplifyPolygon(octagon, 4);
  ASSERT_EQ(four.size(), 4u);
  for (const Eigen::Vector2d& v : four) EXPECT_NEAR(v.norm(), 1.0, 1e-12) << "kept a 0.9 vertex";
  EXPECT_LT(PolygonArea(four), PolygonArea(octagon));
  EXPECT_EQ(SimplifyPolygon(four, 8).size(), 4u);
}

}  // namespace
}  // namespace mcsp

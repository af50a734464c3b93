#include "core/surface.h"

#include <gtest/gtest.h>

#include "core/contact.h"

namespace mcsp {
namespace {

TEST(ConvexPolygon, AcceptsCounterClockwiseConvex) {
  EXPECT_EQ(CheckConvexPolygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}).status, PolygonStatus::kValid);
  EXPECT_EQ(CheckConvexPolygon({{0, 0}, {1, 0}, {0, 1}}).status, PolygonStatus::kValid);
  EXPECT_EQ(CheckConvexPolygon({{0, 0}, {1, 0}, {0, 1}}).message, "");
}

TEST(ConvexPolygon, RejectsBadPolygonsEachForItsReason) {
  const PolygonCheck two = CheckConvexPolygon({{0, 0}, {1, 0}});
  EXPECT_EQ(two.status, PolygonStatus::kTooFewVertices);
  EXPECT_EQ(two.message, "a polygon needs at least 3 vertices, got 2");
  EXPECT_EQ(CheckConvexPolygon({{0, 0}, {0, 1}, {1, 1}, {1, 0}}).status, PolygonStatus::kClockwise);
  // A dart: reflex vertex at (0.5, 0.3).
  const PolygonCheck dart = CheckConvexPolygon({{0, 0}, {1, 0}, {0.5, 0.3}, {0.5, 1}});
  EXPECT_EQ(dart.status, PolygonStatus::kNotConvex);
  EXPECT_EQ(dart.message, "polygon is not strictly convex at vertex 2");
  EXPECT_EQ(CheckConvexPolygon({{0, 0}, {1, 0}, {1, 0}, {0, 1}}).status,
            PolygonStatus::kCoincidentVertices);
  // Collinear middle vertex.
  EXPECT_EQ(CheckConvexPolygon({{0, 0}, {0.5, 0}, {1, 0}, {0, 1}}).status,
            PolygonStatus::kNotConvex);
  // Pentagram: left turns only, but winds twice.
  std::vector<Eigen::Vector2d> star;
  for (int k = 0; k < 5; ++k) {
    const double a = 2 * M_PI * (2 * k) / 5.0;
    star.emplace_back(std::cos(a), std::sin(a));
  }
  EXPECT_EQ(CheckConvexPolygon(star).status, PolygonStatus::kSelfIntersecting);
}

TEST(SurfaceFromPoints, FrameFacesIntoTheBody) {
  // Top face of a unit cube centred at the origin, counter-clockwise seen from above (outside).
  const std::vector<Vector3> pts{
      {-0.5, -0.5, 0.5}, {0.5, -0.5, 0.5}, {0.5, 0.5, 0.5}, {-0.5, 0.5, 0.5}};
  Isometry3 X;
  std::vector<Eigen::Vector2d> poly;
  ASSERT_TRUE(SurfaceFromPoints(pts, 1e-9, &X, &poly).ok());
  EXPECT_NEAR((X.translation() - Vector3(0, 0, 0.5)).norm(), 0, 1e-12);
  EXPECT_NEAR((X.linear().col(2) - Vector3(0, 0, -1)).norm(), 0, 1e-12);  // inward
  EXPECT_NEAR(X.linear().determinant(), 1.0, 1e-12);
  EXPECT_EQ(poly.size(), 4u);
  for (size_t i = 0; i < poly.size(); ++i) {
    // Every stored vertex maps back onto one of the input points.
    const Vector3 p = X * Vector3(poly[i].x(), poly[i].y(), 0);
    double best = 1e9;
    for (const Vector3& q : pts) best = std::min(best, (p - q).norm());
    EXPECT_LT(best, 1e-12);
  }
}

TEST(SurfaceFromPoints, RejectsNonPlanarAndDegeneratePoints) {
  const std::vector<Vector3> pts{{0, 0, 0}, {1, 0, 0}, {1, 1, 0.01}, {0, 1, 0}};
  Isometry3 X;
  std::vector<Eigen::Vector2d> poly;
  const PolygonCheck check = SurfaceFromPoints(pts, 1e-6, &X, &poly);
  EXPECT_EQ(check.status, PolygonStatus::kNotPlanar);
  EXPECT_EQ(check.message.rfind("polygon is not planar: vertex 0 is ", 0), 0u) << check.message;
  const std::vector<Vector3> line{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  EXPECT_EQ(SurfaceFromPoints(line, 1e-6, &X, &poly).status, PolygonStatus::kNoArea);
  // The same square made planar is accepted.
  const std::vector<Vector3> square{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  EXPECT_TRUE(SurfaceFromPoints(square, 1e-6, &X, &poly).ok());
}

TEST(Glob, MatchesStarAndQuestionMark) {
  EXPECT_TRUE(GlobMatch("*", "a/b"));
  EXPECT_TRUE(GlobMatch("ground/*", "ground/floor"));
  EXPECT_TRUE(GlobMatch("h?nd*", "hand_left"));
  EXPECT_FALSE(GlobMatch("ground/*", "hill/floor"));
  EXPECT_FALSE(GlobMatch("a?", "a"));
  EXPECT_TRUE(GlobMatch("*a*b", "xxaxxb"));
}

TEST(SwappedPlacement, IsAnInvolution) {
  const Placement p{0.3, -0.7, 2.1};
  const Placement back = SwappedPlacement(SwappedPlacement(p));
  EXPECT_NEAR(back.x, p.x, 1e-12);
  EXPECT_NEAR(back.y, p.y, 1e-12);
  EXPECT_NEAR(back.theta, p.theta, 1e-12);
}

}  // namespace
}  // namespace mcsp

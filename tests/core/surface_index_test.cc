// The surface index: box distances with known answers, and Near against a scan of every
// surface on seeded fields of tilted patches, far more than a leaf holds.
#include "core/surface_index.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "tests/core/test_robots.h"

namespace mcsp {
namespace {

RobotModel Field() {
  Body b;
  b.name = "field";
  return RobotModel("field", RobotKind::kEnvironment, {b});
}

// n tilted rectangles of random size and place on the field, and one square on the cube.
RobotSystem RandomField(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> place(-20.0, 20.0), half(0.05, 0.6), angle(-0.6, 0.6);
  std::vector<Surface> surfaces;
  for (int i = 0; i < n; ++i) {
    Surface s;
    s.name = "s" + std::to_string(i);
    s.robot = 0;
    s.body = 0;
    s.X_BS = MakeIsometry(RotationFromRpy(Vector3(M_PI + angle(rng), angle(rng), angle(rng))),
                          Vector3(place(rng), place(rng), 0.1 * place(rng)));
    const double hx = half(rng), hy = half(rng);
    // An origin off its polygon too: the index must cover both.
    const double dx = i % 3 == 0 ? 1.0 : 0.0;
    s.polygon = {{dx - hx, -hy}, {dx + hx, -hy}, {dx + hx, hy}, {dx - hx, hy}};
    surfaces.push_back(s);
  }
  surfaces.push_back(testing::MakeCubeBottom(1));
  return RobotSystem({Field(), testing::MakeCube()}, std::move(surfaces));
}

SystemConfiguration Neutral(const RobotSystem& sys) {
  SystemConfiguration q;
  for (int r = 0; r < sys.num_robots(); ++r) q.push_back(sys.robot(r).NeutralConfiguration());
  return q;
}

TEST(Aabb, DistanceIsZeroInsideAndEuclideanOutside) {
  Aabb box;
  box.Extend(Vector3(0, 0, 0));
  box.Extend(Vector3(1, 2, 3));
  EXPECT_DOUBLE_EQ(box.Distance(Vector3(0.5, 1, 1)), 0.0);
  EXPECT_DOUBLE_EQ(box.Distance(Vector3(2, 1, 1)), 1.0);
  EXPECT_DOUBLE_EQ(box.Distance(Vector3(4, 6, 3)), 5.0);  // a corner: 3-4-5
  EXPECT_DOUBLE_EQ(box.Distance(Vector3(-1, -2, 5)), 3.0);
  EXPECT_TRUE(std::isinf(Aabb{}.Distance(Vector3::Zero())));
}

TEST(SurfaceIndex, NearFindsWhatAScanOfEverySurfaceFinds) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const RobotSystem sys = RandomField(500, seed);
    const SurfaceIndex index(sys);
    const SystemConfiguration q = Neutral(sys);
    ASSERT_EQ(index.size(), 500);  // the cube's surface is not the environment's
    EXPECT_FALSE(index.Indexed(500));
    std::mt19937 rng(seed + 100);
    std::uniform_real_distribution<double> place(-22.0, 22.0), radius(0.0, 4.0);
    int found = 0;
    for (int k = 0; k < 200; ++k) {
      const Vector3 c(place(rng), place(rng), 0.2 * place(rng));
      const double r = radius(rng);
      std::vector<int> scan;
      for (int s = 0; s < 500; ++s) {
        if (SurfaceBounds(sys, s, q).Distance(c) <= r) scan.push_back(s);
      }
      const std::vector<int> near = index.Near(c, r);
      EXPECT_EQ(near, scan) << "seed " << seed << ", query " << k;
      found += static_cast<int>(near.size());
    }
    EXPECT_GT(found, 200);  // the queries do find surfaces, not only empty answers
  }
}

TEST(SurfaceIndex, BoundsHoldEveryVertexAndTheOrigin) {
  const RobotSystem sys = RandomField(50, 7);
  const SurfaceIndex index(sys);
  const SystemConfiguration q = Neutral(sys);
  for (int s = 0; s < 50; ++s) {
    const SurfaceFrame f = sys.ComputeSurfaceFrameAt(s, q);
    EXPECT_EQ(index.Bounds(s).Distance(f.o), 0.0);
    for (const Eigen::Vector2d& v : sys.surface(s).polygon)
      EXPECT_LE(index.Bounds(s).Distance(f.o + v.x() * f.x + v.y() * f.y), 1e-12);
  }
}

TEST(SurfaceIndex, AnUnboundedQueryKeepsEverySurface) {
  const RobotSystem sys = RandomField(40, 9);
  const SurfaceIndex index(sys);
  EXPECT_EQ(index.Near(Vector3::Zero(), std::nan("")).size(), 40u);
  EXPECT_EQ(index.Near(Vector3::Constant(std::nan("")), 1.0).size(), 40u);
  EXPECT_EQ(index.Near(Vector3::Zero(), std::numeric_limits<double>::infinity()).size(), 40u);
  EXPECT_TRUE(index.Near(Vector3::Zero(), -1.0).empty());
  EXPECT_TRUE(index.Bounds(-1).Distance(Vector3::Zero()) > 1e300);
  EXPECT_TRUE(index.Bounds(1000).Distance(Vector3::Zero()) > 1e300);
}

TEST(SurfaceIndex, ASystemWithoutEnvironmentHasNothingToFind) {
  const RobotSystem sys({testing::MakeCube()}, {testing::MakeCubeBottom(0)});
  const SurfaceIndex index(sys);
  EXPECT_EQ(index.size(), 0);
  EXPECT_TRUE(index.Near(Vector3::Zero(), 100.0).empty());
}

}  // namespace
}  // namespace mcsp

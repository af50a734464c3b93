// Collision distances per call (CollisionModel::Distance), the primitive and hull pairs a
// posture solve evaluates, separated by 5 cm or penetrating by 1 cm, over 50 random poses:
//   build/bin/mcsp-bench-solver --benchmark_filter=BM_Distance
#include <benchmark/benchmark.h>

#include <random>
#include <utility>
#include <vector>

#include "tests/solver/shape_cases.h"

namespace mcsp {
namespace {

using testing::ObjectsModel;
using testing::P;

void BM_Distance(benchmark::State& state, int a, int b, double distance) {
  const std::vector<testing::ShapeCase> shapes = testing::RobotSizedShapes();
  std::vector<std::vector<CollisionGeometry>> objects;
  for (const testing::ShapeCase& s : shapes) objects.push_back({s.geometry});
  const CollisionModel m = ObjectsModel(objects);
  const CollisionPair pair = P(a, b);
  std::mt19937 rng(3);
  std::vector<std::pair<Isometry3, Isometry3>> poses;
  for (int i = 0; i < 50; ++i) {
    const Isometry3 X_WA = testing::At(Vector3::Zero(), testing::RandomRotation(&rng));
    const Matrix3 R_WB = testing::RandomRotation(&rng);
    poses.emplace_back(
        X_WA, testing::PlaceAtDistance(m, pair, X_WA, objects[static_cast<size_t>(a)][0], R_WB,
                                       objects[static_cast<size_t>(b)][0],
                                       testing::RandomUnit(&rng), distance));
  }
  size_t k = 0;
  for (auto _ : state) {
    const auto& [X_WA, X_WB] = poses[k++ % poses.size()];
    benchmark::DoNotOptimize(m.Distance(pair, X_WA, X_WB).distance);
  }
}

// Shape indices of RobotSizedShapes: 0 box, 1 cylinder, 2 sphere, 3 box2, 4 cylinder2, 5 hull.
BENCHMARK_CAPTURE(BM_Distance, box_box_separated, 0, 3, 0.05);
BENCHMARK_CAPTURE(BM_Distance, cylinder_box_separated, 1, 0, 0.05);
BENCHMARK_CAPTURE(BM_Distance, cylinder_cylinder_separated, 1, 4, 0.05);
BENCHMARK_CAPTURE(BM_Distance, sphere_box_separated, 2, 0, 0.05);
BENCHMARK_CAPTURE(BM_Distance, hull_box_separated, 5, 0, 0.05);
BENCHMARK_CAPTURE(BM_Distance, box_box_penetrating, 0, 3, -0.01);
BENCHMARK_CAPTURE(BM_Distance, cylinder_box_penetrating, 1, 0, -0.01);
BENCHMARK_CAPTURE(BM_Distance, sphere_box_penetrating, 2, 0, -0.01);
BENCHMARK_CAPTURE(BM_Distance, hull_box_penetrating, 5, 0, -0.01);
BENCHMARK_CAPTURE(BM_Distance, cylinder_hull_penetrating, 1, 5, -0.01);

}  // namespace
}  // namespace mcsp

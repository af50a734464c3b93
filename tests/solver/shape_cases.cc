#include "tests/solver/shape_cases.h"

#include <utility>

#include "core/kinematics.h"
#include "core/robot_system.h"
#include "io/convex_hull_builder.h"

namespace mcsp::testing {

using Shape = CollisionGeometry::Shape;

CollisionGeometry Geom(Shape shape, const Vector3& size, const Isometry3& X_BG) {
  CollisionGeometry g;
  g.shape = shape;
  g.size = size;
  g.X_BG = X_BG;
  return g;
}

CollisionGeometry Hull(const std::vector<Vector3>& points, const Isometry3& X_BG) {
  CollisionGeometry g;
  g.shape = Shape::kConvex;
  g.hull = std::make_shared<const ConvexHull>(BuildConvexHull(points, HullOptions{}, "test").hull);
  g.X_BG = X_BG;
  return g;
}

std::vector<Vector3> BoxCorners(const Vector3& size) {
  std::vector<Vector3> out;
  for (double x : {-0.5, 0.5})
    for (double y : {-0.5, 0.5})
      for (double z : {-0.5, 0.5}) out.push_back(Vector3(x, y, z).cwiseProduct(size));
  return out;
}

std::vector<Vector3> EllipsoidPoints() {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Vector3> out;
  for (int i = 0; i < 40; ++i) {
    out.push_back(
        Vector3(n(rng), n(rng), n(rng)).normalized().cwiseProduct(Vector3(0.12, 0.06, 0.04)));
  }
  return out;
}

RobotModel Object(const std::string& name, std::vector<CollisionGeometry> geometries) {
  Body b;
  b.name = name;
  b.mass = 1.0;
  b.inertia = Matrix3::Identity();
  b.geometries = std::move(geometries);
  return RobotModel(name, RobotKind::kRigidObject, {b});
}

CollisionModel ObjectsModel(const std::vector<std::vector<CollisionGeometry>>& objects) {
  std::vector<RobotModel> robots;
  for (size_t i = 0; i < objects.size(); ++i) {
    robots.push_back(Object("object" + std::to_string(i), objects[i]));
  }
  return CollisionModel(RobotSystem(std::move(robots), {}));
}

CollisionPair P(int i, int j) { return {{i, 0}, {j, 0}}; }

Isometry3 At(const Vector3& p, const Matrix3& R) { return MakeIsometry(R, p); }

Matrix3 RandomRotation(std::mt19937* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(*rng), n(*rng), n(*rng), n(*rng));
  return q.normalized().toRotationMatrix();
}

Vector3 RandomUnit(std::mt19937* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Vector3(n(*rng), n(*rng), n(*rng)).normalized();
}

std::vector<ShapeCase> RobotSizedShapes() {
  const Isometry3 offset = At({0.02, -0.03, 0.05}, RotationFromRpy(Vector3(0.3, -0.2, 0.5)));
  return {{"box", Geom(Shape::kBox, Vector3(0.23, 0.131, 0.03), offset)},
          {"cylinder", Geom(Shape::kCylinder, Vector3(0.05, 0.22, 0), offset)},
          {"sphere", Geom(Shape::kSphere, Vector3(0.045, 0, 0), offset)},
          {"box2", Geom(Shape::kBox, Vector3(0.22, 0.24, 0.24), offset.inverse())},
          {"cylinder2", Geom(Shape::kCylinder, Vector3(0.045, 0.08, 0), offset.inverse())},
          {"hull", Hull(EllipsoidPoints(), offset)}};
}

Isometry3 PlaceAtDistance(const CollisionModel& m, const CollisionPair& pair, const Isometry3& X_WA,
                          const CollisionGeometry& ga, const Matrix3& R_WB,
                          const CollisionGeometry& gb, const Vector3& dir, double target) {
  const Vector3 centre_a = X_WA * ga.X_BG.translation();
  auto place = [&](double t) {
    return At(centre_a + t * dir - R_WB * gb.X_BG.translation(), R_WB);
  };
  double lo = 0.0;
  double hi = 2.0;
  for (int k = 0; k < 80; ++k) {
    const double mid = 0.5 * (lo + hi);
    (m.Distance(pair, X_WA, place(mid)).distance < target ? lo : hi) = mid;
  }
  return place(hi);
}

}  // namespace mcsp::testing

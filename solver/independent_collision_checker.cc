#include "solver/independent_collision_checker.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/kinematics.h"

namespace mcsp {
namespace {

using Shape = CollisionGeometry::Shape;

// FCL's default GJK tolerance (1e-6) leaves round shapes' distances a few micrometres long;
// the validator's collision tolerance is 1e-4 m, so a tighter stop costs time for nothing
// measurable, but the default is close enough to that tolerance to tighten it.
constexpr double kGjkTolerance = 1e-9;

struct Placed {
  std::shared_ptr<fcl::CollisionGeometryd> shape;
  Isometry3 X_BG = Isometry3::Identity();
};

std::shared_ptr<fcl::CollisionGeometryd> FclShape(const CollisionGeometry& g,
                                                  const std::string& where) {
  switch (g.shape) {
    case Shape::kBox:
      MCSP_THROW_UNLESS(g.size.minCoeff() > 0.0, where + ": box sides must be positive");
      return std::make_shared<fcl::Boxd>(g.size.x(), g.size.y(), g.size.z());
    case Shape::kCylinder:
      MCSP_THROW_UNLESS(g.size.x() > 0.0 && g.size.y() > 0.0,
                        where + ": cylinder radius and length must be positive");
      return std::make_shared<fcl::Cylinderd>(g.size.x(), g.size.y());
    case Shape::kSphere:
      MCSP_THROW_UNLESS(g.size.x() > 0.0, where + ": sphere radius must be positive");
      return std::make_shared<fcl::Sphered>(g.size.x());
    case Shape::kConvex: {
      MCSP_THROW_UNLESS(g.hull != nullptr && !g.hull->triangles.empty(),
                        where + ": convex geometry without a hull");
      auto vertices = std::make_shared<std::vector<fcl::Vector3d>>(g.hull->vertices.begin(),
                                                                   g.hull->vertices.end());
      // FCL's face list: a vertex count before each face's indices.
      auto faces = std::make_shared<std::vector<int>>();
      for (const std::array<int, 3>& t : g.hull->triangles) {
        faces->push_back(3);
        faces->insert(faces->end(), t.begin(), t.end());
      }
      return std::make_shared<fcl::Convexd>(vertices, static_cast<int>(g.hull->triangles.size()),
                                            faces, true);
    }
  }
  throw InputError(where + ": unknown collision shape");
}

double ShapeDistance(const Placed& a, const Isometry3& X_WA, const Placed& b,
                     const Isometry3& X_WB) {
  const fcl::Transform3d X_WGa(X_WA * a.X_BG);
  const fcl::Transform3d X_WGb(X_WB * b.X_BG);
  const fcl::CollisionObjectd oa(a.shape, X_WGa);
  const fcl::CollisionObjectd ob(b.shape, X_WGb);
  fcl::CollisionRequestd touch;  // one contact, no contact points: GJK's test, never EPA
  fcl::CollisionResultd touched;
  fcl::collide(&oa, &ob, touch, touched);
  if (touched.isCollision()) return -std::numeric_limits<double>::infinity();
  double best = std::numeric_limits<double>::infinity();
  for (const fcl::GJKSolverType solver : {fcl::GST_INDEP, fcl::GST_LIBCCD}) {
    fcl::DistanceRequestd request;
    request.gjk_solver_type = solver;
    request.distance_tolerance = kGjkTolerance;
    fcl::DistanceResultd result;
    fcl::distance(&oa, &ob, request, result);
    // FCL answers -1 for shapes its distance query finds touching, which collide did not:
    // shapes closer than its tolerance, at distance zero for the validator.
    best = std::min(best, std::max(0.0, result.min_distance));
  }
  return best;
}

}  // namespace

struct IndependentCollisionChecker::Shapes {
  std::vector<std::vector<std::vector<Placed>>> of;  // [robot][body][geometry]
};

IndependentCollisionChecker::IndependentCollisionChecker(const RobotSystem& system,
                                                         const FclCollisionChecker& pairs)
    : system_(system), pairs_(pairs) {
  auto shapes = std::make_unique<Shapes>();
  for (int r = 0; r < system.num_robots(); ++r) {
    const RobotModel& m = system.robot(r);
    shapes->of.emplace_back();
    for (int b = 0; b < m.num_bodies(); ++b) {
      shapes->of.back().emplace_back();
      const std::vector<CollisionGeometry>& geometries = m.body(b).geometries;
      for (size_t g = 0; g < geometries.size(); ++g) {
        const std::string where =
            "robot " + m.name() + ", body " + m.body(b).name + ", geometry " + std::to_string(g);
        shapes->of.back().back().push_back(
            Placed{FclShape(geometries[g], where), geometries[g].X_BG});
      }
    }
  }
  shapes_ = std::move(shapes);
}

IndependentCollisionChecker::~IndependentCollisionChecker() = default;

double IndependentCollisionChecker::Distance(const CollisionPair& pair, const Isometry3& X_WA,
                                             const Isometry3& X_WB) const {
  if (!X_WA.matrix().allFinite() || !X_WB.matrix().allFinite()) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  auto body = [&](const BodyRef& ref) -> const std::vector<Placed>& {
    MCSP_THROW_UNLESS(ref.robot >= 0 && ref.robot < static_cast<int>(shapes_->of.size()) &&
                          ref.body >= 0 &&
                          ref.body < static_cast<int>(shapes_->of[ref.robot].size()),
                      "collision pair names a body the system lacks");
    return shapes_->of[static_cast<size_t>(ref.robot)][static_cast<size_t>(ref.body)];
  };
  const std::vector<Placed>& ga = body(pair.a);
  const std::vector<Placed>& gb = body(pair.b);
  MCSP_THROW_UNLESS(pair.geometry_a < static_cast<int>(ga.size()) &&
                        pair.geometry_b < static_cast<int>(gb.size()),
                    "collision pair names a geometry its body lacks");
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < ga.size(); ++i) {
    if (pair.geometry_a >= 0 && static_cast<int>(i) != pair.geometry_a) continue;
    for (size_t j = 0; j < gb.size(); ++j) {
      if (pair.geometry_b >= 0 && static_cast<int>(j) != pair.geometry_b) continue;
      best = std::min(best, ShapeDistance(ga[i], X_WA, gb[j], X_WB));
    }
  }
  return best;
}

CollisionCheck IndependentCollisionChecker::Check(const SystemConfiguration& q,
                                                  const Stance& geometry,
                                                  const std::vector<int>& robots) const {
  const std::vector<CollisionPair> pairs = pairs_.PairsFor(geometry, robots);
  std::vector<RobotData> data;
  for (int r = 0; r < system_.num_robots(); ++r) {
    data.push_back(system_.robot(r).MakeData());
    ForwardKinematics(system_.robot(r), q[static_cast<size_t>(r)], &data.back());
  }
  CollisionCheck out;
  out.min_distance = std::numeric_limits<double>::infinity();
  out.pairs_per_robot.assign(static_cast<size_t>(system_.num_robots()), 0);
  out.pairs = static_cast<int>(pairs.size());
  for (const CollisionPair& p : pairs) {
    ++out.pairs_per_robot[static_cast<size_t>(p.a.robot)];
    if (p.b.robot != p.a.robot) ++out.pairs_per_robot[static_cast<size_t>(p.b.robot)];
    if (std::isnan(out.min_distance)) continue;  // the worst answer already
    const double d =
        Distance(p, data[static_cast<size_t>(p.a.robot)].X_WB[static_cast<size_t>(p.a.body)],
                 data[static_cast<size_t>(p.b.robot)].X_WB[static_cast<size_t>(p.b.body)]);
    if (std::isnan(d) || d < out.min_distance) {
      out.min_distance = d;
      out.pair = CollisionPairName(system_, p);
    }
  }
  return out;
}

}  // namespace mcsp

#include "solver/fcl_collision_checker.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/collision_geometry.h"
#include "core/kinematics.h"

namespace mcsp {
namespace {

// One side of a contact's exemption: (body, geometry) with geometry -1 for all of the body's.
std::vector<std::pair<int, int>> ExemptShapesOf(const RobotSystem& system, int surface) {
  const Surface& s = system.surface(surface);
  const RobotModel& m = system.robot(s.robot);
  std::vector<std::pair<int, int>> out;
  const ContactShapes shapes = ContactShapesOf(system, surface);
  if (shapes.carrying.empty()) out.emplace_back(s.body, -1);
  for (int g : shapes.carrying) out.emplace_back(s.body, g);
  for (int g : shapes.neighbours) out.emplace_back(s.body, g);
  for (int b = 0; b < m.num_bodies(); ++b) {
    if (b != s.body && m.AreAdjacent(b, s.body)) out.emplace_back(b, -1);
  }
  return out;
}

// Every body's world pose at q, by (robot, body).
class BodyPoses {
 public:
  BodyPoses(const RobotSystem& system, const SystemConfiguration& q) {
    for (int r = 0; r < system.num_robots(); ++r) {
      data_.push_back(system.robot(r).MakeData());
      ForwardKinematics(system.robot(r), q[static_cast<size_t>(r)], &data_.back());
    }
  }
  const Isometry3& operator()(const BodyRef& b) const {
    return data_[static_cast<size_t>(b.robot)].X_WB[static_cast<size_t>(b.body)];
  }

 private:
  std::vector<RobotData> data_;
};

}  // namespace

ContactShapes ContactShapesOf(const RobotSystem& system, int surface) {
  const Surface& s = system.surface(surface);
  const std::vector<CollisionGeometry>& shapes = system.robot(s.robot).body(s.body).geometries;
  ContactShapes out;
  if (shapes.empty() || s.polygon.empty()) return out;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& v : s.polygon) centre += v;
  centre /= static_cast<double>(s.polygon.size());
  const Vector3 p_B = s.X_BS * Vector3(centre.x(), centre.y(), 0.0);
  // Bounding spheres first: a body of thousands of shapes (a terrain of stepping stones, each
  // stone a surface) would otherwise cost the product of the two counts in exact distances.
  // lower[g] is at most the distance from p_B to g's surface; exact ones are computed only
  // where a bound cannot decide, so the answer is the one of computing every distance.
  const size_t n = shapes.size();
  std::vector<double> lower(n), radius(n), centre_distance(n);
  for (size_t g = 0; g < n; ++g) {
    radius[g] = BoundingRadius(shapes[g]);
    centre_distance[g] = (p_B - shapes[g].X_BG.translation()).norm();
    lower[g] = std::max(0.0, centre_distance[g] - radius[g]);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> d(n, nan);
  auto exact = [&](size_t g) {
    if (std::isnan(d[g])) d[g] = DistanceToGeometrySurface(shapes[g], p_B);
    return d[g];
  };
  double nearest =
      exact(static_cast<size_t>(std::min_element(lower.begin(), lower.end()) - lower.begin()));
  for (size_t g = 0; g < n; ++g) {
    if (lower[g] < nearest) nearest = std::min(nearest, exact(g));
  }
  // Points along the outline, nine per edge, and a sphere about p_B holding them.
  std::vector<Vector3> outline;
  double outline_radius = 0.0;
  for (size_t i = 0; i < s.polygon.size(); ++i) {
    const Eigen::Vector2d& a = s.polygon[i];
    const Eigen::Vector2d& b = s.polygon[(i + 1) % s.polygon.size()];
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector2d q = a + (b - a) * (k / 8.0);
      outline.push_back(s.X_BS * Vector3(q.x(), q.y(), 0.0));
      outline_radius = std::max(outline_radius, (outline.back() - p_B).norm());
    }
  }
  for (size_t g = 0; g < n; ++g) {
    if (lower[g] <= nearest + kCarryTolerance && exact(g) <= nearest + kCarryTolerance) {
      out.carrying.push_back(static_cast<int>(g));
      continue;
    }
    // Every outline point is farther than kCarryTolerance from a shape whose bounding sphere
    // is farther than that from the outline's sphere.
    if (centre_distance[g] - radius[g] - outline_radius > kCarryTolerance) continue;
    const bool reaches = std::any_of(outline.begin(), outline.end(), [&](const Vector3& p) {
      return SignedDistanceToGeometry(shapes[g], p) <= kCarryTolerance;
    });
    if (reaches) out.neighbours.push_back(static_cast<int>(g));
  }
  return out;
}

FclCollisionChecker::FclCollisionChecker(const RobotSystem& system, const CollisionModel& model)
    : system_(system), model_(model) {
  for (int s = 0; s < system.num_surfaces(); ++s) exempt_.push_back(ExemptShapesOf(system, s));
}

std::vector<CollisionPair> FclCollisionChecker::ContactExclusions(const Stance& stance) const {
  std::vector<CollisionPair> out;
  for (const Contact& c : stance.contacts()) {
    const int r1 = system_.surface(c.pair.s1).robot;
    const int r2 = system_.surface(c.pair.s2).robot;
    for (const auto& [a, ga] : exempt_[static_cast<size_t>(c.pair.s1)]) {
      for (const auto& [b, gb] : exempt_[static_cast<size_t>(c.pair.s2)]) {
        out.push_back(CollisionPair{BodyRef{r1, a}, BodyRef{r2, b}, ga, gb});
      }
    }
  }
  return out;
}

std::vector<CollisionPair> FclCollisionChecker::PairsFor(const Stance& geometry,
                                                         const std::vector<int>& robots) const {
  CollisionPairOptions options;
  options.excluded = ContactExclusions(geometry);
  std::vector<CollisionPair> pairs = model_.Pairs(options);
  if (robots.empty()) return pairs;
  auto involved = [&](int r) { return std::find(robots.begin(), robots.end(), r) != robots.end(); };
  pairs.erase(std::remove_if(pairs.begin(), pairs.end(),
                             [&](const CollisionPair& p) {
                               return !involved(p.a.robot) && !involved(p.b.robot);
                             }),
              pairs.end());
  return pairs;
}

std::vector<CollisionDistance> FclCollisionChecker::Distances(
    const SystemConfiguration& q, const std::vector<CollisionPair>& pairs, double beyond) const {
  const BodyPoses pose(system_, q);
  std::vector<CollisionDistance> out;
  out.reserve(pairs.size());
  for (const CollisionPair& p : pairs) {
    if (beyond < std::numeric_limits<double>::infinity()) {
      const double bound = model_.LowerBound(p, pose(p.a), pose(p.b));
      if (bound > beyond) {
        CollisionDistance far;
        far.distance = bound;
        out.push_back(far);
        continue;
      }
    }
    out.push_back(model_.Distance(p, pose(p.a), pose(p.b)));
  }
  return out;
}

CollisionCheck FclCollisionChecker::Check(const SystemConfiguration& q, const Stance& geometry,
                                          const std::vector<int>& robots) const {
  const std::vector<CollisionPair> pairs = PairsFor(geometry, robots);
  CollisionCheck out;
  out.min_distance = std::numeric_limits<double>::infinity();
  out.pairs_per_robot.assign(static_cast<size_t>(system_.num_robots()), 0);
  out.pairs = static_cast<int>(pairs.size());
  for (const CollisionPair& p : pairs) {
    ++out.pairs_per_robot[static_cast<size_t>(p.a.robot)];
    if (p.b.robot != p.a.robot) ++out.pairs_per_robot[static_cast<size_t>(p.b.robot)];
  }
  const BodyPoses pose(system_, q);
  // Nearest bounds first; a pair whose bound is above the smallest distance so far cannot be
  // the closest, so most of a large terrain's shapes need no FCL call. NaN bounds sort first.
  std::vector<std::pair<double, size_t>> order;
  order.reserve(pairs.size());
  for (size_t i = 0; i < pairs.size(); ++i) {
    const double b = model_.LowerBound(pairs[i], pose(pairs[i].a), pose(pairs[i].b));
    order.emplace_back(std::isnan(b) ? -std::numeric_limits<double>::infinity() : b, i);
  }
  std::sort(order.begin(), order.end());
  // Ties go to the pair listed first, as a scan in list order would have it.
  size_t closest = pairs.size();
  for (const auto& [bound, i] : order) {
    if (bound > out.min_distance) break;
    const CollisionPair& p = pairs[i];
    const double d = model_.Distance(p, pose(p.a), pose(p.b)).distance;
    // A NaN distance (a non-finite pose) is the worst answer, not one to skip.
    if (std::isnan(d)) {
      out.min_distance = d;
      closest = i;
      break;
    }
    if (d < out.min_distance || (d == out.min_distance && i < closest)) {
      out.min_distance = d;
      closest = i;
    }
  }
  if (closest < pairs.size()) out.pair = CollisionPairName(system_, pairs[closest]);
  return out;
}

}  // namespace mcsp

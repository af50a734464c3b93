#include "solver/fcl_collision_checker.h"

#include <algorithm>
#include <limits>

#include "core/kinematics.h"

namespace mcsp {
namespace {

std::vector<int> NearBodies(const RobotModel& m, int body) {
  std::vector<int> out;
  for (int b = 0; b < m.num_bodies(); ++b) {
    if (b == body || m.AreAdjacent(b, body)) out.push_back(b);
  }
  return out;
}

}  // namespace

std::vector<CollisionPair> ContactExclusions(const RobotSystem& system, const Stance& stance) {
  std::vector<CollisionPair> out;
  for (const Contact& c : stance.contacts()) {
    const Surface& s1 = system.surface(c.pair.s1);
    const Surface& s2 = system.surface(c.pair.s2);
    for (int a : NearBodies(system.robot(s1.robot), s1.body)) {
      for (int b : NearBodies(system.robot(s2.robot), s2.body)) {
        out.push_back(CollisionPair{BodyRef{s1.robot, a}, BodyRef{s2.robot, b}});
      }
    }
  }
  return out;
}

FclCollisionChecker::FclCollisionChecker(const RobotSystem& system, const CollisionModel& model)
    : system_(system), model_(model) {}

std::vector<CollisionPair> FclCollisionChecker::PairsFor(const Stance& geometry,
                                                         const std::vector<int>& robots) const {
  CollisionPairOptions options;
  options.excluded = ContactExclusions(system_, geometry);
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
    const SystemConfiguration& q, const std::vector<CollisionPair>& pairs) const {
  std::vector<RobotData> data;
  for (int r = 0; r < system_.num_robots(); ++r) {
    data.push_back(system_.robot(r).MakeData());
    ForwardKinematics(system_.robot(r), q[static_cast<size_t>(r)], &data.back());
  }
  std::vector<CollisionDistance> out;
  out.reserve(pairs.size());
  for (const CollisionPair& p : pairs) {
    out.push_back(
        model_.Distance(p, data[static_cast<size_t>(p.a.robot)].X_WB[static_cast<size_t>(p.a.body)],
                        data[static_cast<size_t>(p.b.robot)].X_WB[static_cast<size_t>(p.b.body)]));
  }
  return out;
}

CollisionCheck FclCollisionChecker::Check(const SystemConfiguration& q, const Stance& geometry,
                                          const std::vector<int>& robots) const {
  const std::vector<CollisionPair> pairs = PairsFor(geometry, robots);
  const std::vector<CollisionDistance> d = Distances(q, pairs);
  CollisionCheck out;
  out.min_distance = std::numeric_limits<double>::infinity();
  out.pairs_per_robot.assign(static_cast<size_t>(system_.num_robots()), 0);
  out.pairs = static_cast<int>(pairs.size());
  for (size_t i = 0; i < d.size(); ++i) {
    const CollisionPair& p = pairs[i];
    ++out.pairs_per_robot[static_cast<size_t>(p.a.robot)];
    if (p.b.robot != p.a.robot) ++out.pairs_per_robot[static_cast<size_t>(p.b.robot)];
    if (d[i].distance < out.min_distance) {
      out.min_distance = d[i].distance;
      out.pair = system_.robot(p.a.robot).name() + "/" +
                 system_.robot(p.a.robot).body(p.a.body).name + " - " +
                 system_.robot(p.b.robot).name() + "/" +
                 system_.robot(p.b.robot).body(p.b.body).name;
    }
  }
  return out;
}

}  // namespace mcsp

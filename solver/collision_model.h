// Signed distances between the collision geometries of a RobotSystem's bodies, for the
// collision-avoidance constraints of the inverse stance solver (DESIGN.md section 4).
//
// Separated geometries use FCL 0.7's distance query (exact for spheres against anything,
// GJK otherwise: exact for box-box, converged to about 1e-12 for cylinders). Penetrating or
// touching ones never use FCL's signed distance: its libccd EPA aborts the process on an
// internal assertion (uncatchable) for sphere and cylinder pairs in shallow contact and for
// axis-aligned touching boxes, and its GST_INDEP variant returns wrong depths. Instead, FCL's
// collision query (analytic for spheres and box-box, MPR otherwise) supplies candidate normals,
// and the depth is the smallest overlap of the two shapes' projections over those candidates,
// the box faces, the edge-edge axes and a local search on the sphere of directions. Every
// candidate overlap is an exact upper bound of the penetration depth, so:
//   * sphere-sphere, sphere-box, sphere-cylinder and box-box depths are exact;
//   * depths involving a cylinder and a box or cylinder are exact or conservative (too deep);
//     FCL's own MPR estimate is never improved upon by less than nothing, and is often several
//     millimetres too deep for 2 cm penetrations;
// so the distance is never larger than the true signed distance, beyond about 1e-9.
//
// Contract of CollisionDistance, in every case: p_WB - p_WA = distance * normal_W, with both
// points on their bodies' supporting planes along normal_W, and
//   d(distance) = normal_W . (dp_B - dp_A)
// to first order, where dp is the motion of a witness point held fixed on its body. Where the
// closest (or deepest) features are not unique (parallel faces or edges) the distance is not
// differentiable and this is one valid one-sided derivative.
//
// Thread safety: a CollisionModel is immutable after construction; copies share their shapes
// and may be used from several threads at once. Distance keeps no state between calls.
#pragma once

#include <memory>
#include <vector>

#include "core/robot_system.h"
#include "core/spatial.h"

namespace mcsp {

// A body of the system: index into RobotSystem::robots(), body index in that RobotModel.
struct BodyRef {
  int robot = -1;
  int body = -1;
};

inline bool operator==(const BodyRef& x, const BodyRef& y) {
  return x.robot == y.robot && x.body == y.body;
}
inline bool operator!=(const BodyRef& x, const BodyRef& y) { return !(x == y); }
inline bool operator<(const BodyRef& x, const BodyRef& y) {
  return x.robot != y.robot ? x.robot < y.robot : x.body < y.body;
}

struct CollisionPair {
  BodyRef a, b;
};

// Same two bodies, in either order.
inline bool SameBodies(const CollisionPair& x, const CollisionPair& y) {
  return (x.a == y.a && x.b == y.b) || (x.a == y.b && x.b == y.a);
}

struct CollisionDistance {
  // Signed: > 0 separated, < 0 penetrating (minus the penetration depth).
  double distance = 0.0;
  Vector3 p_WA = Vector3::Zero();  // witness point on A, world
  Vector3 p_WB = Vector3::Zero();  // witness point on B, world
  // Unit; d(distance) = normal_W . (dp_B - dp_A). Separated: (p_WB - p_WA) / |p_WB - p_WA|.
  // Penetrating: the direction in which translating B out of A is cheapest.
  Vector3 normal_W = Vector3::UnitZ();
};

struct CollisionPairOptions {
  // Pairs of bodies that must not be checked (e.g. two bodies touching through a contact);
  // order-insensitive.
  std::vector<CollisionPair> excluded;
};

class CollisionModel {
 public:
  // Builds the FCL shape of every CollisionGeometry (box, cylinder, sphere) of every body.
  // Bodies without geometry are ignored. Throws InputError on a non-positive shape dimension.
  explicit CollisionModel(const RobotSystem& system);

  // Every pair worth checking: self pairs of one robot whose bodies are not adjacent
  // (RobotModel::AreAdjacent), every body pair between two different robots except between two
  // environment robots; only bodies with geometry; minus options.excluded. Each pair has
  // a < b, and pairs are sorted by (a, b).
  std::vector<CollisionPair> Pairs(const CollisionPairOptions& options) const;

  // Signed distance between the bodies of pair posed at X_WA, X_WB (world poses of the body
  // frames): the minimum over their geometry pairs, with that pair's witness points and normal.
  // Throws InputError if either body is unknown or has no geometry.
  CollisionDistance Distance(const CollisionPair& pair, const Isometry3& X_WA,
                             const Isometry3& X_WB) const;

  bool HasGeometry(const BodyRef& b) const;
  // Number of collision geometries of a body (0 for an unknown body).
  int NumGeometries(const BodyRef& b) const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace mcsp

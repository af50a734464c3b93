// Signed distances between the collision geometries of a RobotSystem's bodies, for the
// collision-avoidance constraints of the inverse stance solver (DESIGN.md section 4).
//
// How a distance is computed, and why (FCL 0.7.0 as packaged by Debian):
//   * Separated shapes: FCL's unsigned distance query, GJK solver GST_INDEP, then GST_LIBCCD.
//     Each answer is certified before use: the witness points bound the distance from above,
//     the gap between the projections of the shapes along the witness direction bounds it from
//     below, and the two must agree within 1e-8 m. Both GJKs fail that test in some poses and
//     then return too large a distance: libccd for boxes turned by 45 degrees and axis-aligned
//     cylinders (errors of centimetres, e.g. 0.937 instead of 0.793 for unit boxes), GST_INDEP
//     for about 1 random box-box pose in 200 (below a millimetre). Spheres use FCL's closed
//     forms.
//   * Penetrating or touching shapes: never FCL's signed distance. With enable_signed_distance
//     libccd runs EPA, which aborts the process on an internal assertion (uncatchable) for
//     spheres and cylinders in shallow contact and even for some axis-aligned boxes in contact,
//     and under-estimates the depths of round shapes; GST_INDEP returns wrong depths. Instead
//     the depth is the smallest overlap h_A(u) + h_B(-u) of the projections of the two shapes
//     on a direction u, minimised over FCL's collision normals (closed forms for spheres, SAT
//     for box-box, MPR otherwise), the SAT axes, the centre line, and a local search on the
//     sphere of directions. Every overlap is the length of a translation along u that
//     separates the shapes, so the depth can only be too large, never too small; it is exact
//     for box-box and sphere pairs, and in tests the search matched a global search over 20000
//     directions in all of 600 random cylinder-box and cylinder-cylinder penetrations. The same
//     search serves, as a last resort, separated shapes whose FCL distance was not certified.
//
//   * Convex hulls (from meshes): separated distances as above (GJK on FCL's Convex, certified
//     by the hull's support function). Penetration with a box or another hull is exact: the
//     SAT over both shapes' face normals and the cross products of their edge directions,
//     whose cost grows with the product of the edge counts (two 40-vertex hulls: about 13000
//     axes). A sphere and a hull use the hull's surface point nearest to the centre, exact
//     either way. A cylinder and a hull use the search from the three best seeds (hull face
//     normals, edge crosses with the axis, radial directions to the hull's vertices); its
//     depth is a tight upper bound along its normal but its derivative is not yet checked.
//
// Contract of CollisionDistance, in every case: p_WB - p_WA = distance * normal_W, and
//   d(distance) = normal_W . (dp_B - dp_A)
// to first order, where dp is the motion of a witness point held fixed on its body. Where the
// closest (or deepest) features are not unique (parallel faces or edges) the distance is not
// differentiable and this is one valid one-sided derivative. Touching shapes (distance ~ 0)
// still get the normal of the touching faces.
//
// Cost, per geometry pair (2 shared cores, RelWithDebInfo): about 1 us box-box, 3 us cylinder-box,
// 0.2 us with a sphere when separated; penetration costs 5 us box-box and 20-30 us with a
// cylinder (the search).
//
// Thread safety: a CollisionModel is immutable after construction; copies share their shapes
// and may be used from several threads at once. Distance keeps no state between calls.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/collision_rules.h"
#include "core/robot_system.h"
#include "core/spatial.h"

namespace mcsp {

// A pair of bodies, or of two of their collision geometries: geometry_a and geometry_b index
// Body::geometries of a and b, -1 meaning all of them. A contact leaves out only the shapes that
// carry its surfaces, so the rest of two touching bodies becomes geometry pairs.
struct CollisionPair {
  BodyRef a, b;
  int geometry_a = -1;
  int geometry_b = -1;
};

// Same two bodies, whatever their geometries, in either order.
inline bool SameBodies(const CollisionPair& x, const CollisionPair& y) {
  return SameBodies(BodyPair{x.a, x.b}, BodyPair{y.a, y.b});
}

// Same two bodies and the same geometries, in either order.
inline bool SamePair(const CollisionPair& x, const CollisionPair& y) {
  return (x.a == y.a && x.b == y.b && x.geometry_a == y.geometry_a &&
          x.geometry_b == y.geometry_b) ||
         (x.a == y.b && x.b == y.a && x.geometry_a == y.geometry_b && x.geometry_b == y.geometry_a);
}

// "robot/body - robot/body", a geometry as body[name] or body[index] where the pair names one.
std::string CollisionPairName(const RobotSystem& system, const CollisionPair& pair);

struct CollisionDistance {
  // Signed: > 0 separated, < 0 penetrating (minus the penetration depth). NaN for a pose that
  // is not finite (FCL is not called).
  double distance = 0.0;
  Vector3 p_WA = Vector3::Zero();  // witness point on A, world
  Vector3 p_WB = Vector3::Zero();  // witness point on B, world
  // Unit; d(distance) = normal_W . (dp_B - dp_A). Separated: (p_WB - p_WA) / |p_WB - p_WA|.
  // Penetrating: the direction in which translating B out of A is cheapest.
  Vector3 normal_W = Vector3::UnitZ();
};

// Why a self pair of a robot is never checked (beyond adjacency).
enum class TouchingReason {
  kAtNeutral,  // its bodies overlap at the robot's neutral configuration
  kAlways,     // they overlap in every sampled configuration within the joint limits
};
struct TouchingPair {
  CollisionPair pair;
  TouchingReason reason = TouchingReason::kAtNeutral;
};
// Sampled configurations (besides the neutral one) that decide kAlways; seeded, so every
// process that builds the model leaves out the same pairs.
inline constexpr int kTouchSamples = 20;

struct CollisionPairOptions {
  // Pairs that must not be checked (e.g. the shapes of two bodies touching through a contact);
  // order-insensitive; geometry -1 stands for every geometry of its body.
  std::vector<CollisionPair> excluded;
};

class CollisionModel {
 public:
  // Builds the FCL shape of every CollisionGeometry (box, cylinder, sphere, convex hull) of
  // every body. Bodies without geometry are ignored. Throws InputError on a non-positive shape
  // dimension or a hull that is not a closed convex polytope (CheckConvexHull).
  explicit CollisionModel(const RobotSystem& system);

  // Every pair worth checking: self pairs of one robot whose bodies are not adjacent
  // (RobotModel::AreAdjacent) and not touching (TouchingPairs), every body pair between two
  // different robots except between two environment robots; only bodies with geometry; plus the
  // system's CollisionRules::check pairs, minus its ignore pairs and options.excluded. A body
  // pair some of whose geometry pairs are excluded comes as its remaining geometry pairs. Each
  // pair has a < b, and pairs are sorted by (a, b, geometry_a, geometry_b).
  std::vector<CollisionPair> Pairs(const CollisionPairOptions& options) const;

  // The self pairs left out because their bodies overlap by design (MoveIt's set-up assistant
  // leaves out the same kinds): sorted by (a, b).
  const std::vector<TouchingPair>& TouchingPairs() const;

  // Signed distance between the bodies of pair posed at X_WA, X_WB (world poses of the body
  // frames): the minimum over their geometry pairs (only the pair's own geometries where it
  // names them), with that pair's witness points and normal.
  // Throws InputError if either body is unknown or has no geometry.
  CollisionDistance Distance(const CollisionPair& pair, const Isometry3& X_WA,
                             const Isometry3& X_WB) const;

  // At most Distance(pair, X_WA, X_WB), from bounding spheres (no FCL call): the smallest gap
  // between the spheres of the pair's geometries. NaN for a pose that is not finite.
  double LowerBound(const CollisionPair& pair, const Isometry3& X_WA, const Isometry3& X_WB) const;

  bool HasGeometry(const BodyRef& b) const;
  // Number of collision geometries of a body (0 for an unknown body).
  int NumGeometries(const BodyRef& b) const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace mcsp

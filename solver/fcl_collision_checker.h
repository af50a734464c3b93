// Collision questions of the solver and of the validator, answered with the FCL model: which
// pairs to check given a stance (the shapes carrying two touching surfaces are exempt, together
// with the bodies adjacent to them), and the distances at a configuration.
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/validator.h"
#include "solver/collision_model.h"

namespace mcsp {

// The geometries of a surface's body a contact on it exempts: those carrying the surface (the
// one whose surface is nearest the polygon's centre, and any other within kCarryTolerance of
// that: a sole drawn on two overlapping shapes) and its immediate neighbours, the other shapes
// of the body that reach its outline (within kCarryTolerance of a point of a polygon edge: the
// next patch of a terrain at a crease, a toe box beside a sole box). A platform standing inside
// a ground's outline is neither. Both lists are empty when the body has no geometry.
inline constexpr double kCarryTolerance = 0.01;  // m
struct ContactShapes {
  std::vector<int> carrying;
  std::vector<int> neighbours;
};
ContactShapes ContactShapesOf(const RobotSystem& system, int surface);

class FclCollisionChecker : public CollisionChecker {
 public:
  FclCollisionChecker(const RobotSystem& system, const CollisionModel& model);

  // Pairs to check at this stance that involve at least one of `robots` (empty: all). A
  // contact exempts, on each side, the geometries ContactShapesOf names and every geometry of
  // the bodies adjacent to the surface's body, each side's against the other's; the body's
  // other shapes (a platform on the ground's link) are still checked.
  std::vector<CollisionPair> PairsFor(const Stance& geometry, const std::vector<int>& robots) const;

  CollisionCheck Check(const SystemConfiguration& q, const Stance& geometry,
                       const std::vector<int>& robots) const override;

  // Distances of the pairs at q (kinematics computed here). A pair whose bounding spheres are
  // farther apart than `beyond` gets that gap instead (a distance known to exceed beyond, no
  // witness points): callers that only compare with a threshold pass it, and the thousands of
  // far shapes of a large terrain cost no FCL call.
  std::vector<CollisionDistance> Distances(
      const SystemConfiguration& q, const std::vector<CollisionPair>& pairs,
      double beyond = std::numeric_limits<double>::infinity()) const;

 private:
  // Per surface, one side of a contact's exemption: (body, geometry), geometry -1 for all of
  // the body's. Fixed by the geometry, so found once here rather than for every query.
  using ExemptShapes = std::vector<std::pair<int, int>>;
  std::vector<CollisionPair> ContactExclusions(const Stance& stance) const;

  const RobotSystem& system_;
  const CollisionModel& model_;
  std::vector<ExemptShapes> exempt_;
};

}  // namespace mcsp

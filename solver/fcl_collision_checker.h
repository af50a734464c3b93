// Collision questions of the solver and of the validator, answered with the FCL model: which
// pairs to check given a stance (bodies touching through a contact are exempt, together with
// the bodies adjacent to them), and the distances at a configuration.
#pragma once

#include <string>
#include <vector>

#include "core/validator.h"
#include "solver/collision_model.h"

namespace mcsp {

// Pairs exempt because of the stance: for each contact, every body of one side's surface body
// or adjacent to it against every such body of the other side.
std::vector<CollisionPair> ContactExclusions(const RobotSystem& system, const Stance& stance);

class FclCollisionChecker : public CollisionChecker {
 public:
  FclCollisionChecker(const RobotSystem& system, const CollisionModel& model);

  // Pairs to check at this stance that involve at least one of `robots` (empty: all).
  std::vector<CollisionPair> PairsFor(const Stance& geometry, const std::vector<int>& robots) const;

  CollisionCheck Check(const SystemConfiguration& q, const Stance& geometry,
                       const std::vector<int>& robots) const override;

  // Distances of the pairs at q (kinematics computed here).
  std::vector<CollisionDistance> Distances(const SystemConfiguration& q,
                                           const std::vector<CollisionPair>& pairs) const;

 private:
  const RobotSystem& system_;
  const CollisionModel& model_;
};

}  // namespace mcsp

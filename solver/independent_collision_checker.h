// The validator's collision distances, by a second path: FCL's own boolean intersection test
// and its distance query, run on shapes built here from the RobotSystem's geometry, sharing no
// code with CollisionModel's certified distances and penetration search. A defect in that
// model (a wrong witness, a depth found too small, a pose transformed twice) then shows as a
// disagreement in validation instead of being repeated by it.
//
// What each answer means:
//   * Separated shapes: the smaller of FCL's GJK distances with its two solvers (GST_INDEP and
//     GST_LIBCCD). A GJK that stops early overestimates, never underestimates, so the smaller
//     of two is the better bound; the closed forms for spheres are FCL's.
//   * Intersecting shapes (FCL's collide, no contact points asked: no EPA, which can abort the
//     process on shallow contacts): -infinity. The depth is not measured; any penetration fails
//     validation whatever its depth.
//   * A non-finite pose: NaN, without calling FCL (its asserts would abort).
//
// Which pairs are checked is the solver's rule (FclCollisionChecker::PairsFor: adjacency,
// overlap by design, the scenario's collision rules, contact exemptions): a policy the plan was
// made under, not a computation to repeat.
#pragma once

#include <memory>
#include <vector>

#include "core/validator.h"
#include "solver/collision_model.h"
#include "solver/fcl_collision_checker.h"

namespace mcsp {

class IndependentCollisionChecker : public CollisionChecker {
 public:
  // `pairs` must outlive this checker. Throws InputError on a shape FCL cannot represent (a
  // non-positive dimension, a convex geometry without its hull).
  IndependentCollisionChecker(const RobotSystem& system, const FclCollisionChecker& pairs);
  ~IndependentCollisionChecker() override;

  CollisionCheck Check(const SystemConfiguration& q, const Stance& geometry,
                       const std::vector<int>& robots) const override;

  // Distance between the pair's bodies (only its own geometries where it names them) with the
  // bodies' world poses: > 0 separated, -infinity intersecting, NaN for a non-finite pose.
  double Distance(const CollisionPair& pair, const Isometry3& X_WA, const Isometry3& X_WB) const;

 private:
  struct Shapes;
  const RobotSystem& system_;
  const FclCollisionChecker& pairs_;
  std::unique_ptr<const Shapes> shapes_;
};

// The second path with what it stands on (the model whose pair rule it follows), built once
// per plan by the checks of a plan's steps and of its motion.
class PlanCollisionChecker {
 public:
  explicit PlanCollisionChecker(const RobotSystem& system)
      : model_(system), pairs_(system, model_), checker_(system, pairs_) {}
  const CollisionChecker& checker() const { return checker_; }

 private:
  CollisionModel model_;
  FclCollisionChecker pairs_;
  IndependentCollisionChecker checker_;
};

}  // namespace mcsp

// The independent validator: re-checks a transition configuration from kinematics alone, with
// its own code path (not the solver's constraint code): contact residuals and polygon inclusion
// of the geometric stance, static equilibrium of every free-flying robot and object under the
// forces of the force-bearing stance, Coulomb friction, joint limits, joint torques, and
// collision distances through a CollisionChecker. Every plan step must pass it.
#pragma once

#include <string>
#include <vector>

#include "core/contact_patch.h"
#include "core/robot_system.h"
#include "core/stance.h"

namespace mcsp {

// All validation tolerances, in one place.
struct ValidationTolerances {
  double contact = 1e-5;      // contact equation residual (m, unit vectors)
  double inclusion = 1e-5;    // m outside the other polygon
  double equilibrium = 1e-3;  // N and N m on free-flyer rows
  double friction = 1e-4;     // N outside the friction cone
  double joint_limit = 1e-6;  // rad or m
  double torque = 1e-3;       // N m over the effort limit
  double collision = 1e-4;    // m of penetration below the margin
};

// What a collision check saw at one configuration.
struct CollisionCheck {
  // +inf when no pair was checked; -inf when some pair's shapes intersect and the checker does
  // not measure depths; NaN for a pose it could not evaluate.
  double min_distance = 0.0;
  std::string pair;  // the closest pair, "robot/body - robot/body"
  int pairs = 0;     // pairs checked
  // Per robot of the system, how many checked pairs involve one of its bodies.
  std::vector<int> pairs_per_robot;
};

// Answers the collision question for the validator; implemented in solver/ with FCL.
class CollisionChecker {
 public:
  virtual ~CollisionChecker() = default;
  // Signed distances of the checked pairs of bodies at q, bodies touching through a contact of
  // `geometry` exempt for that pair. Only pairs involving one of `robots` count (empty: all).
  virtual CollisionCheck Check(const SystemConfiguration& q, const Stance& geometry,
                               const std::vector<int>& robots) const = 0;
};

struct ValidationInput {
  const Stance* geometry = nullptr;  // contacts whose equations must hold (sigma ∪ sigma')
  const Stance* forces = nullptr;    // contacts that carry force (sigma ∩ sigma')
  const std::vector<ContactForce>* contact_forces = nullptr;  // aligned with forces->contacts()
  const SystemConfiguration* q = nullptr;
  std::vector<int> robots;                       // robots to check; empty means all
  const CollisionChecker* collisions = nullptr;  // null: collisions not checked
  double collision_margin = 0.0;
  // Contacts whose bodies are exempt from collisions; null: those of geometry. A motion sample
  // whose contact is lifted off by a clearance exempts that pair too (core/motion_validator.h).
  const Stance* collision_exempt = nullptr;
};

struct ValidationReport {
  bool ok = true;
  std::vector<std::string> failures;  // one line per violated check
  double max_contact_residual = 0.0;
  double max_inclusion_violation = 0.0;
  double max_equilibrium_residual = 0.0;
  double max_friction_violation = 0.0;
  double max_joint_limit_violation = 0.0;
  double max_torque_violation = 0.0;
  double min_distance = 0.0;  // +inf if collisions were not checked
  int collision_pairs = 0;    // pairs checked (the fewest of any step, over a plan)
};

// Throws InputError unless every contact of stance names surfaces of the system, each of the
// robot the pair says: a stance read from a file or a peer may name anything.
void CheckStanceIndices(const RobotSystem& system, const Stance& stance);

// tau = g(q) - sum_k J_k^T w_k of every robot under the forces of the force-bearing stance
// (bearer +w, other -w); empty vectors for robots without degrees of freedom.
std::vector<Eigen::VectorXd> ContactGeneralizedForces(
    const RobotSystem& system, const SystemConfiguration& q, const Stance& forces,
    const std::vector<ContactForce>& contact_forces);

// Folds r's worst values into *worst (its failures and counts left alone): the report of many
// postures holds the worst of each kind.
void MergeWorst(const ValidationReport& r, ValidationReport* worst);

ValidationReport Validate(const RobotSystem& system, const ValidationInput& input,
                          const ValidationTolerances& tol = ValidationTolerances());

}  // namespace mcsp

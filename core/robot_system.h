// RobotSystem: all robots of a problem (environment pieces first, then humanoids, fingers and
// objects) and all their surfaces. It decides which surface pairs can form a contact
// (Definition 1 plus the scenario's contact_with rules) and orders them canonically.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/collision_rules.h"
#include "core/contact.h"
#include "core/robot_model.h"
#include "core/surface.h"

namespace mcsp {

// q = (q_1 ... q_N): one configuration per robot, indexed like RobotSystem::robots();
// environment robots have empty entries.
using SystemConfiguration = std::vector<Eigen::VectorXd>;

// Whether a robot's surfaces may touch other surfaces of the same robot.
enum class SelfContact { kExcluded, kAllowed };

// Why two surfaces cannot form a contact under Definition 1, if they cannot.
enum class ContactPairStatus {
  kPossible,
  kSameSurface,      // a surface and itself
  kBothEnvironment,  // two surfaces of the environment
  kSameBody,         // two surfaces of one body
};
struct ContactPairCheck {
  ContactPairStatus status = ContactPairStatus::kPossible;
  std::string message;  // empty when possible
  bool possible() const { return status == ContactPairStatus::kPossible; }
};

class RobotSystem {
 public:
  // Throws InputError if an environment robot comes after a non-environment one, if robot names
  // repeat, if a surface names an unknown robot or body, if surface names repeat within a robot,
  // or if a polygon is not convex. Surfaces are reordered by robot, keeping their relative order.
  RobotSystem(std::vector<RobotModel> robots, std::vector<Surface> surfaces);

  const std::vector<RobotModel>& robots() const { return robots_; }
  const RobotModel& robot(int r) const { return robots_.at(static_cast<size_t>(r)); }
  int num_robots() const { return static_cast<int>(robots_.size()); }
  const std::vector<Surface>& surfaces() const { return surfaces_; }
  const Surface& surface(int s) const { return surfaces_.at(static_cast<size_t>(s)); }
  int num_surfaces() const { return static_cast<int>(surfaces_.size()); }

  std::optional<int> FindRobot(const std::string& name) const;
  // "robot/surface"
  std::optional<int> FindSurface(const std::string& qualified_name) const;
  std::string SurfaceName(int s) const;  // "robot/surface"
  std::string PairName(const SurfacePair& p) const;

  // Whether surfaces a and b can form a contact under Definition 1, and if not why (for an
  // error message). Does not look at contact_with rules.
  ContactPairCheck CheckContactPair(int a, int b) const;
  // The canonical pair of surfaces a and b (order of Definition 1); throws InputError if they
  // cannot form a contact. *swapped tells whether a became s2.
  SurfacePair MakePair(int a, int b, bool* swapped = nullptr) const;
  // Every pair that satisfies Definition 1 and the contact_with rules of both surfaces, and is
  // not between two surfaces of one robot unless that robot allows self contact. Sorted.
  std::vector<SurfacePair> CandidatePairs() const;

  // Self contact is excluded for every robot by default.
  void SetSelfContact(int robot, SelfContact mode);
  SelfContact self_contact(int robot) const { return self_contact_.at(static_cast<size_t>(robot)); }

  // Body pairs the collision checks leave out or keep beyond the automatic rules. Throws
  // InputError for a body that does not exist, or a check pair of two environment bodies
  // (neither moves, so there is nothing to check).
  void SetCollisionRules(CollisionRules rules);
  const CollisionRules& collision_rules() const { return collision_rules_; }

  // Degrees of freedom of the whole system, sum of nq and of nv.
  int total_nq() const;
  int total_nv() const;

  // Surface frame in world for a system configuration (runs forward kinematics of its robot).
  SurfaceFrame ComputeSurfaceFrameAt(int s, const SystemConfiguration& q) const;

 private:
  std::vector<RobotModel> robots_;
  std::vector<Surface> surfaces_;
  std::vector<SelfContact> self_contact_;
  CollisionRules collision_rules_;
};

}  // namespace mcsp

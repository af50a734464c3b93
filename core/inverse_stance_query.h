// The paper's FindBestConfig queries (section III-B) as data: what to solve, and what came out.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/contact_patch.h"
#include "core/robot_system.h"
#include "core/scenario.h"
#include "core/stance.h"

namespace mcsp {

enum class QueryType {
  kType1,  // F_sigma: a configuration realising sigma (the start)
  kType2,  // Q_sigma ∩ F_sigma': sigma's geometry, equilibrium without the removed contact
  kType3,  // F_sigma ∩ Q_{sigma ∪ {c}}: the new contact closed (placement free), no force on it
};

// A surface pair held apart without force: the surfaces parallel and facing as in contact at
// `placement`, the bearer-side surface s1 `gap` m in front of s2 along s2's outward normal.
// Quasi-static motion lifts a contact off and sets it down through these (issue 22).
struct ContactClearance {
  SurfacePair pair;
  Placement placement;
  double gap = 0.0;
};

// A surface's origin pulled toward a world point (weights.surface_position): where quasi-static
// motion wants a moving contact surface to travel, over the terrain rather than through it.
struct SurfaceTarget {
  int surface = -1;
  Vector3 point_W = Vector3::Zero();
};
inline constexpr size_t kMaxSurfaceTargets = 8;

struct InverseStanceQuery {
  QueryType type = QueryType::kType1;
  Stance stance;        // sigma
  SurfacePair removed;  // type 2: the contact of sigma that stops carrying force
  SurfacePair added;    // type 3: the surface pair of the new contact
  // Contacts that must never be removed (the scenario's persistent contacts): a type 2 query
  // removing one is malformed.
  std::vector<SurfacePair> persistent;
  // Robots whose configuration the solver may change (a contact component, see
  // core/contact_component.h); every other robot stays at warm_start and is an obstacle.
  std::vector<int> component;
  SystemConfiguration warm_start;  // the parent configuration, every robot
  SystemConfiguration goal;        // q_goal: a goal configuration or a guide milestone
  CostWeights weights;
  // Type 1 only: a pair not in the stance held at a clearance (geometry, no force).
  std::optional<ContactClearance> clearance;
  // Type 1 only: at most kMaxSurfaceTargets surface targets.
  std::vector<SurfaceTarget> surface_targets;
  // Solve to convergence: without the scenario's stall rule and with at least the default
  // iteration limit. Quasi-static motion's projections need it: a solve cut short stops near
  // its warm start, and halving an interval between two samples then never closes it.
  bool to_convergence = false;
};

enum class InverseStanceStatus {
  kSolved,
  kInfeasible,  // Ipopt found the constraints locally infeasible
  kIterationLimit,
  kTimeLimit,
  kNumericalTrouble,  // restoration failure, NaN, or any other Ipopt failure
  kInvalid,           // converged, but the validator rejected the result
  kScreened,          // shown infeasible before any NLP (solver/candidate_screen.h)
  kRejected,          // a worker refused the query, or its plan's scenario, as malformed
};
const char* ToString(InverseStanceStatus s);

struct InverseStanceResult {
  InverseStanceStatus status = InverseStanceStatus::kNumericalTrouble;
  bool solved() const { return status == InverseStanceStatus::kSolved; }
  SystemConfiguration q;
  // The geometric stance realised by q (type 3: sigma with the new contact and its placement)
  // and the force-bearing stance with its forces, aligned.
  Stance geometry;
  Stance force_stance;
  std::vector<ContactForce> forces;
  Placement added_placement;  // type 3
  double cost = 0.0;
  int iterations = 0;
  int ipopt_status = 0;  // raw Ipopt ApplicationReturnStatus
  double solve_time_s = 0.0;
  std::string message;
};

// The type 1 query of a scenario's start (F_sigma of the start stance): its start guess as warm
// start and goal, its cost weights and persistent contacts, every robot but the environment.
InverseStanceQuery StartQuery(const Scenario& scenario);

}  // namespace mcsp

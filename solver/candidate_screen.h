// Candidates screened before any NLP (the paper's agents screen their own chain's contacts):
// cheap geometric tests that prove a query infeasible. A type 2 query whose removal leaves a
// free-flying body with mass without a force path to the environment or a fixed base; a type 3
// query whose new contact is farther than the chains can bring its surfaces (from the robots'
// roots, and from each environment contact the robot keeps, which stays put; for a carried
// object, through the contacts it keeps: resting on the environment it cannot move at all, held
// by a robot it stays within that robot's chain of the robot's environment contacts); and a new
// contact for a surface already resting on another one, when the new partner is not coplanar
// with it and the two partners keep their relative pose (both environment, or one body; two
// patches of one sphere never agree). Every test is conservative: a screened query has no
// solution.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/inverse_stance_query.h"
#include "core/robot_system.h"
#include "core/surface_index.h"

namespace mcsp {

// Length of the kinematic chain from a surface to its robot's root: a bound on how far the
// surface can move while the root stays put.
double ChainLength(const RobotSystem& system, int surface);

// Why a query is not worth solving, if it is not.
enum class ScreenReason {
  kWorthSolving,
  kNoForcePath,  // type 2: without the removed contact a body with mass has no support
  kOutOfReach,   // type 3: the chains cannot bring the new contact's surfaces together
  kNotCoplanar,  // type 3: the surface rests on a partner the new one is not coplanar with
};
const char* ToString(ScreenReason reason);

struct ScreenVerdict {
  ScreenReason reason = ScreenReason::kWorthSolving;
  std::string message;  // naming the contact, for the result's message; empty when worth solving
  bool worth_solving() const { return reason == ScreenReason::kWorthSolving; }
};

ScreenVerdict ScreenQuery(const RobotSystem& system, const InverseStanceQuery& query);

// The environment surfaces that can pass ScreenQuery's reach tests as the new partner of
// `surface` (a surface of a robot, not of the environment) in a type 3 query from `stance` at
// warm start q: a superset of them, ascending, found through the index without looking at the
// others; nullopt when the tests give no bound (a carried object's surface). A planner that
// leaves out the other pairs sends only queries the screen could not refuse by reach, and gets
// the plan it would have got.
std::optional<std::vector<int>> EnvironmentPartnersInReach(const RobotSystem& system,
                                                           const SurfaceIndex& index, int surface,
                                                           const Stance& stance,
                                                           const SystemConfiguration& q);

// The same question pair by pair, for one stance and warm start: each robot surface's partners
// are looked up once. Pairs of two robots, or of two environment surfaces, always may reach.
class ReachLookup {
 public:
  ReachLookup(const RobotSystem& system, const SurfaceIndex& index, const Stance& stance,
              const SystemConfiguration& q)
      : system_(system), index_(index), stance_(stance), q_(q) {}
  bool MayReach(const SurfacePair& pair);

 private:
  const RobotSystem& system_;
  const SurfaceIndex& index_;
  const Stance& stance_;
  const SystemConfiguration& q_;
  std::map<int, std::optional<std::vector<int>>> partners_;  // by robot surface
};

}  // namespace mcsp

// Plan (Definition 4): a feasible sequence of stances sigma_1 ... sigma_n, each adjacent to the
// previous, with a transition configuration q'_i in F_sigma_{i-1} ∩ F_sigma_i and its contact
// forces. Step 0 holds the start stance and its type 1 configuration.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/contact_patch.h"
#include "core/inverse_stance_query.h"
#include "core/robot_system.h"
#include "core/stance.h"

namespace mcsp {

struct PlanStep {
  Stance stance;                     // sigma_i
  Stance geometry;                   // sigma_{i-1} ∪ sigma_i: contacts closed at q
  Stance force_stance;               // sigma_{i-1} ∩ sigma_i: contacts carrying force at q
  std::vector<ContactForce> forces;  // aligned with force_stance
  SystemConfiguration q;             // q'_i
  std::string change;                // "start", "add ..." or "remove ..."
};

// Quasi-static motion between consecutive steps (issue 22, core/quasi_static_motion.h).
enum class MotionPhase {
  kStep,      // a plan step's own posture (the transition's first and last samples)
  kLiftOff,   // the released contact rising along its partner's normal
  kTransfer,  // between lift-off and approach
  kApproach,  // the added contact descending onto its surface
};
const char* ToString(MotionPhase phase);

struct MotionSample {
  MotionPhase phase = MotionPhase::kTransfer;
  double time_s = 0.0;  // from the plan's start
  SystemConfiguration q;
  Stance geometry;      // contacts closed at q
  Stance force_stance;  // contacts carrying force at q
  std::vector<ContactForce> forces;
  std::optional<ContactClearance> clearance;  // lift-off and approach: the moving pair's gap
};

struct TransitionMotion {
  int from_step = 0, to_step = 1;
  InverseStanceStatus status = InverseStanceStatus::kSolved;
  std::string message;                // why it failed, naming the sample
  std::vector<MotionSample> samples;  // from the step `from` posture to the step `to` posture
  int solves = 0;
  double solve_time_s = 0.0;
  bool solved() const { return status == InverseStanceStatus::kSolved; }
};

enum class PlanStatus {
  kSolved,
  kTimeLimit,
  kExpansionLimit,
  kExhausted,        // queue emptied before the goal
  kStartInfeasible,  // the type 1 query found no start posture
  kInvalid,          // a step failed the validator
};
const char* ToString(PlanStatus s);

// What the fleet's scheduler did in a run (coordinator/dds_evaluator.h); absent in-process.
struct FleetStatistics {
  int requests = 0;          // queries the search asked of the fleet
  int reassigned = 0;        // requests moved to another worker, for any reason
  int timed_out = 0;         // of those, moved because the worker missed the deadline
  int rejected = 0;          // results dropped as invalid, unsent or from the wrong sender
  int duplicates = 0;        // valid results for a request already answered
  int speculative = 0;       // look-ahead requests sent
  int speculative_hits = 0;  // queries answered by (or waiting on) a look-ahead solve
};

struct PlanStatistics {
  int steps = 0;
  int tree_size = 0;  // nodes in V
  int expansions = 0;
  int solves_type1 = 0, solves_type2 = 0, solves_type3 = 0;
  int solved = 0;          // queries that came back feasible
  int screened = 0;        // candidates skipped before any NLP
  int rejected_close = 0;  // feasible results closer than epsilon to the tree
  double solve_time_s = 0.0;
  double wall_time_s = 0.0;
  std::optional<FleetStatistics> fleet;
  int solves() const { return solves_type1 + solves_type2 + solves_type3; }
};

struct Plan {
  PlanStatus status = PlanStatus::kExhausted;
  std::string planner;  // "continuous" or "discrete"
  std::vector<PlanStep> steps;
  PlanStatistics stats;
  double best_cost = 0.0;
  std::string message;
  // One per pair of consecutive steps when the motion was asked for (mcsp-motion, mcsp-plan
  // --motion); empty otherwise.
  std::vector<TransitionMotion> motion;
  MotionOptions motion_options;  // what the motion was sampled with (its bounds are checked)
};

}  // namespace mcsp

// The quasi-static motion of a whole plan (issue 22): one TransitionMotionBuilder per pair of
// consecutive steps, their queries solved together, round after round, through an Evaluator
// (in-process or the DDS fleet): every transition is independent of the others, so a round
// holds as many queries as there are transitions still working, and the motion is the same for
// any number of workers.
#pragma once

#include <chrono>
#include <functional>
#include <vector>

#include "coordinator/evaluator.h"
#include "core/motion_validator.h"
#include "core/plan.h"
#include "core/quasi_static_motion.h"

namespace mcsp {

struct MotionRunOptions {
  // Queries not answered by then come back as kTimeLimit and fail their transition.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  // After each round: its number, the queries it held, transitions done so far.
  std::function<void(int round, int queries, int done)> on_round;
};

struct MotionRunStatistics {
  int rounds = 0;
  int solves = 0;
  double solve_time_s = 0.0;
  double wall_time_s = 0.0;
  int failed = 0;  // transitions without a motion
};

// The motion of every transition of the plan, timed from the plan's start (AssignTimes).
// Throws InputError on options out of range or a plan whose steps do not chain.
std::vector<TransitionMotion> SolvePlanMotion(const RobotSystem& system, const Plan& plan,
                                              Evaluator* evaluator, const MotionOptions& options,
                                              const MotionRunOptions& run = MotionRunOptions(),
                                              MotionRunStatistics* stats = nullptr);

// Checks plan.motion with core/motion_validator.h, collisions through the independent
// checker's second path (as ValidatePlanSteps does) when margin >= 0. A plan without motion,
// or with a transition missing or failed, fails. Failures are prefixed by their transition.
MotionValidationReport ValidatePlanMotion(const RobotSystem& system, const Plan& plan,
                                          const MotionOptions& options, double collision_margin);

}  // namespace mcsp

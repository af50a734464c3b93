// The independent check of a quasi-static motion (issue 22): every sample as a plan step is
// checked (core/validator.h: contacts, equilibrium, friction, limits, torques, collisions), and
// what makes the samples a motion — the transition's first and last samples are its plan
// steps' postures, the stance of the transition closed at every sample, a lift-off or approach
// sample holding its moving surface parallel to its partner at the stated gap within the
// clearance, robots outside the transition's component still, consecutive samples within the
// step bounds, phases in order and time never running backwards.
#pragma once

#include <string>
#include <vector>

#include "core/quasi_static_motion.h"
#include "core/validator.h"

namespace mcsp {

struct MotionValidationInput {
  const TransitionProblem* transition = nullptr;
  const TransitionMotion* motion = nullptr;
  const MotionOptions* options = nullptr;
  const CollisionChecker* collisions = nullptr;  // null: collisions not checked
  double collision_margin = 0.0;
};

struct MotionValidationReport {
  bool ok = true;
  std::vector<std::string> failures;  // "sample K (phase): what", one per violation
  ValidationReport worst;             // the samples' worst residuals of each kind
  double max_clearance_residual = 0.0;
  MotionStep largest_step;
  int samples = 0;
};

MotionValidationReport ValidateMotion(const RobotSystem& system, const MotionValidationInput& input,
                                      const ValidationTolerances& tol = ValidationTolerances());

}  // namespace mcsp

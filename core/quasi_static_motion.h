// Quasi-static motion between the postures of a stance plan (issue 22). Consecutive plan steps
// i-1 and i both hold stance sigma_{i-1}: q'_{i-1} in F_sigma_{i-2} ∩ F_sigma_{i-1} and q'_i in
// F_sigma_{i-1} ∩ F_sigma_i. So the motion of transition i stays in sigma_{i-1}: its contacts
// closed and carrying the weight, while the contact released at step i-1 lifts off and the one
// added at step i approaches (Proposition 1: a moving contact carries no force). Each sample is a
// posture in static equilibrium, within limits, collision-free; lift-off and approach move the
// surface along its partner's normal up to a stated clearance.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/contact_patch.h"
#include "core/inverse_stance_query.h"
#include "core/plan.h"
#include "core/robot_system.h"
#include "core/stance.h"

namespace mcsp {

// Throws InputError naming the field unless every option is finite and in range (the clearance
// must exceed the collision margin the samples are held to).
void CheckMotionOptions(const MotionOptions& options, double collision_margin);

// What one transition is: the two plan steps it joins and what moves between them.
struct TransitionProblem {
  int from_step = 0, to_step = 1;
  Stance stance;                    // sigma_{from}: held throughout
  std::optional<Contact> lift_off;  // released at step `from`, closed at its posture
  std::optional<Contact> approach;  // added at step `to`, closed at its posture
  std::vector<int> component;       // robots that move (closed under the contacts)
  MotionSample from, to;            // the steps' postures as samples (phase kStep)
};

// The transitions of a plan, one per pair of consecutive steps. Throws InputError on a plan
// whose steps do not chain (a step's stance not in the next step's geometry).
std::vector<TransitionProblem> TransitionsOf(const RobotSystem& system, const Plan& plan);

// Configuration s of the way from a to b (s in [0, 1]): joints and root positions linear, root
// orientations along the shorter great arc.
SystemConfiguration InterpolateConfiguration(const RobotSystem& system,
                                             const SystemConfiguration& a,
                                             const SystemConfiguration& b, double s);

// How far apart two postures are, in the two measures the step bounds limit.
struct MotionStep {
  double joint = 0.0;  // largest joint change, and largest root rotation, rad (m)
  double body = 0.0;   // largest displacement of a body origin, m
};
MotionStep MeasureStep(const RobotSystem& system, const SystemConfiguration& a,
                       const SystemConfiguration& b);
bool WithinStepBounds(const MotionStep& step, const MotionOptions& options);

// Seconds the interval from a to b lasts at the option's speeds.
double IntervalDuration(const RobotSystem& system, const SystemConfiguration& a,
                        const SystemConfiguration& b, const MotionOptions& options);

// Times every sample of the motions, in order, from 0 at the plan's start.
void AssignTimes(const RobotSystem& system, const MotionOptions& options,
                 std::vector<TransitionMotion>* motions);

}  // namespace mcsp

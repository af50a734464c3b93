#include "core/plan.h"

namespace mcsp {

const char* ToString(PlanStatus s) {
  switch (s) {
    case PlanStatus::kSolved:
      return "solved";
    case PlanStatus::kTimeLimit:
      return "time limit";
    case PlanStatus::kExpansionLimit:
      return "expansion limit";
    case PlanStatus::kExhausted:
      return "exhausted";
    case PlanStatus::kStartInfeasible:
      return "start infeasible";
    case PlanStatus::kInvalid:
      return "invalid";
  }
  return "?";
}

const char* ToString(MotionPhase phase) {
  switch (phase) {
    case MotionPhase::kStep:
      return "step";
    case MotionPhase::kLiftOff:
      return "lift_off";
    case MotionPhase::kTransfer:
      return "transfer";
    case MotionPhase::kApproach:
      return "approach";
  }
  return "?";
}

}  // namespace mcsp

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

}  // namespace mcsp

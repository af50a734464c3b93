#include "core/inverse_stance_query.h"

namespace mcsp {

const char* ToString(InverseStanceStatus s) {
  switch (s) {
    case InverseStanceStatus::kSolved:
      return "solved";
    case InverseStanceStatus::kInfeasible:
      return "infeasible";
    case InverseStanceStatus::kIterationLimit:
      return "iteration limit";
    case InverseStanceStatus::kTimeLimit:
      return "time limit";
    case InverseStanceStatus::kNumericalTrouble:
      return "numerical trouble";
    case InverseStanceStatus::kScreened:
      return "screened";
    case InverseStanceStatus::kInvalid:
      return "invalid";
    case InverseStanceStatus::kRejected:
      return "rejected";
  }
  return "?";
}

}  // namespace mcsp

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

InverseStanceQuery StartQuery(const Scenario& scenario) {
  InverseStanceQuery q;
  q.type = QueryType::kType1;
  q.stance = scenario.start_stance;
  q.warm_start = scenario.start_configuration;
  q.goal = scenario.start_configuration;
  q.weights = scenario.options.weights;
  q.persistent = scenario.persistent;
  for (int r = 0; r < scenario.system.num_robots(); ++r) {
    if (scenario.system.robot(r).kind() != RobotKind::kEnvironment) q.component.push_back(r);
  }
  return q;
}

}  // namespace mcsp

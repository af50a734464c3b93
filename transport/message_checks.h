// Checks of a received request or result against the robot system it is meant for: every
// robot and surface index in range, every configuration the right size, forces aligned with
// the force-bearing stance. A sample from a broken or rogue participant fails here with a
// reason, and is logged and dropped instead of reaching the solver or the search.
#pragma once

#include <string>

#include "core/inverse_stance_query.h"
#include "core/robot_system.h"

namespace mcsp::transport {

// Empty when the query fits the system, else the reason it does not.
std::string CheckQueryShape(const RobotSystem& system, const InverseStanceQuery& query);
// Empty when the result fits the system and answers a query of this type, else the reason.
std::string CheckResultShape(const RobotSystem& system, const InverseStanceQuery& query,
                             const InverseStanceResult& result);

}  // namespace mcsp::transport

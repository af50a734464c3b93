// Checks of a received request or result against the robot system it is meant for: every
// robot and surface index in range, every configuration the right size, forces aligned with
// the force-bearing stance. A sample from a broken or rogue participant fails here with a
// status and a reason, and is logged and dropped instead of reaching the solver or the search.
#pragma once

#include <string>

#include "core/inverse_stance_query.h"
#include "core/robot_system.h"

namespace mcsp::transport {

enum class ShapeStatus {
  kFits,
  kRobotIndex,        // a robot index out of range
  kSurfaceIndex,      // a surface index out of range
  kSurfaceOwner,      // a surface that belongs to another robot than the pair says
  kEmptyComponent,    // a query with no robot to solve for
  kConfiguration,     // a configuration with the wrong number of robots or coordinates
  kForceCount,        // forces not one per force-bearing contact
  kVertexForceCount,  // a contact's forces not one per vertex of its polygon
  kMissingContact,    // a type 3 result without the contact it was asked to add
};
const char* ToString(ShapeStatus s);

// What a check found: kFits, or the first defect and where it is ("warm_start: ...").
struct ShapeCheck {
  ShapeStatus status = ShapeStatus::kFits;
  std::string message;
  bool fits() const { return status == ShapeStatus::kFits; }
};

ShapeCheck CheckQueryShape(const RobotSystem& system, const InverseStanceQuery& query);
// A result that answers a query of this type: a failure carries nothing the search uses, so
// only solved results are checked.
ShapeCheck CheckResultShape(const RobotSystem& system, const InverseStanceQuery& query,
                            const InverseStanceResult& result);

}  // namespace mcsp::transport

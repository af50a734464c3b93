// The four kinds of kinematic trees of the paper (Fig. 1).
#pragma once

#include <string_view>

namespace mcsp {

enum class RobotKind {
  kFreeBase,     // articulated, free-flying root: humanoid
  kFixedBase,    // articulated, root fixed in the world: a finger
  kRigidObject,  // one rigid body, free-flying: ball, box, table
  kEnvironment,  // fixed bodies without configuration: ground, terrain, bars
};

std::string_view ToString(RobotKind kind);

// A free-flying root carries position + unit quaternion in q.
inline bool HasFreeFlyer(RobotKind kind) {
  return kind == RobotKind::kFreeBase || kind == RobotKind::kRigidObject;
}

}  // namespace mcsp

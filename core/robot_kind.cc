#include "core/robot_kind.h"

namespace mcsp {

std::string_view ToString(RobotKind kind) {
  switch (kind) {
    case RobotKind::kFreeBase:
      return "free_base";
    case RobotKind::kFixedBase:
      return "fixed_base";
    case RobotKind::kRigidObject:
      return "rigid_object";
    case RobotKind::kEnvironment:
      return "environment";
  }
  return "unknown";
}

std::optional<RobotKind> RobotKindFromString(std::string_view name) {
  for (RobotKind k : {RobotKind::kFreeBase, RobotKind::kFixedBase, RobotKind::kRigidObject,
                      RobotKind::kEnvironment}) {
    if (ToString(k) == name) return k;
  }
  return std::nullopt;
}

}  // namespace mcsp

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

}  // namespace mcsp

// Contact components: robots linked through robot-robot or robot-object contacts of a stance
// (the environment links nothing). A query changes one component; the robots of the others
// keep their configuration and are fixed obstacles.
#pragma once

#include <vector>

#include "core/robot_system.h"
#include "core/stance.h"

namespace mcsp {

// Components of the non-environment robots, each sorted, listed by their smallest robot.
std::vector<std::vector<int>> ContactComponents(const RobotSystem& system, const Stance& stance);

// The component containing robot r.
std::vector<int> ComponentOf(const RobotSystem& system, const Stance& stance, int r);

}  // namespace mcsp

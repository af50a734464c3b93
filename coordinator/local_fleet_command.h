// What mcsp-plan and mcsp-motion do alike: parse the command line, load the scenario (bad input
// is reported before any process starts), and run either in this process or through a DDS fleet
// started on this machine (mcsp-coordinator, one mcsp-agent per robot, N mcsp-solver workers),
// stopped at the end.
#pragma once

#include "coordinator/plan_command.h"

namespace mcsp {

// The program's exit status (plan_command.h).
int RunLocalFleetCommand(int argc, const char* const* argv, PlanCommand command);

}  // namespace mcsp

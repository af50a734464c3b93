// A plan's scenario as a worker receives it: the scenario text, the URDF texts it names and the
// coordinator's mesh hulls, loaded into a robot system without reading any file. Everything in
// the message came from a peer, so every failure is an InputError naming what was wrong.
#pragma once

#include "io/scenario_loader.h"
#include "transport/messages.h"

namespace mcsp {

// Throws InputError when the message does not load (a URDF it names is not in it, the text
// does not parse or check, a hull is out of bounds).
LoadedScenario LoadScenarioMessage(const transport::ScenarioMessage& message);

}  // namespace mcsp

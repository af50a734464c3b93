// The command line shared by mcsp-agent and mcsp-solver: parse, install the stop signals,
// run the worker loop.
#pragma once

#include "transport/messages.h"

namespace mcsp {

int WorkerMain(int argc, char** argv, transport::WorkerRole role);

}  // namespace mcsp

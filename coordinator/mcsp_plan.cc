// mcsp-plan SCENARIO: plans a stance sequence from the scenario's start to its goal and writes
// the plan — by default through a DDS fleet it starts on this machine (coordinator, one agent
// per robot, N joint solver workers), or in this one process with --in-process.
#include "coordinator/local_fleet_command.h"
#include "solver/heap_reuse.h"

int main(int argc, char** argv) {
  mcsp::KeepFreedHeapForReuse();  // it may solve in process
  return mcsp::RunLocalFleetCommand(argc, argv, mcsp::PlanCommand::kPlan);
}

// mcsp-motion SCENARIO PLAN: the quasi-static motion between every two consecutive steps of a
// plan (issue 22), solved through a DDS fleet it starts on this machine, or in this one process
// with --in-process; written with the plan (--out, --json) for mcsp-validate and the viewer.
#include "coordinator/local_fleet_command.h"
#include "solver/heap_reuse.h"

int main(int argc, char** argv) {
  mcsp::KeepFreedHeapForReuse();  // it may solve in process
  return mcsp::RunLocalFleetCommand(argc, argv, mcsp::PlanCommand::kMotion);
}

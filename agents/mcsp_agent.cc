// mcsp-agent --robot NAME: the per-robot agent process.
#include "agents/worker_main.h"

int main(int argc, char** argv) {
  return mcsp::WorkerMain(argc, argv, mcsp::transport::WorkerRole::kAgent);
}

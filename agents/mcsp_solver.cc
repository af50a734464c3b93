// mcsp-solver: a joint solver worker process.
#include "agents/worker_main.h"

int main(int argc, char** argv) {
  return mcsp::WorkerMain(argc, argv, mcsp::transport::WorkerRole::kSolver);
}

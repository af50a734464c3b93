// How every fleet process ends: SIGINT or SIGTERM sets a stop flag that the process's loop
// polls, and arms a watchdog so that the process is gone within a bounded time even if a solve
// or a DDS call does not return (SIGALRM ends it with _exit). A second signal ends it at once.
#pragma once

#include <atomic>

namespace mcsp::transport {

struct StopSignalOptions {
  unsigned shutdown_bound_s = 5;  // the watchdog's delay after the first signal
};

// Installs the handlers; returns the flag they set.
const std::atomic<bool>* InstallStopSignals(const StopSignalOptions& options = {});

}  // namespace mcsp::transport

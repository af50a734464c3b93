#include "transport/process_lifetime.h"

#include <signal.h>
#include <unistd.h>

namespace mcsp::transport {
namespace {

std::atomic<bool> g_stop{false};
unsigned g_bound_s = 5;

void OnStop(int) {
  if (g_stop.exchange(true)) _exit(130);  // the second signal: no more waiting
  alarm(g_bound_s);
}

void OnAlarm(int) { _exit(124); }

}  // namespace

const std::atomic<bool>* InstallStopSignals(const StopSignalOptions& options) {
  g_bound_s = options.shutdown_bound_s;
  struct sigaction sa = {};
  sa.sa_handler = OnStop;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  struct sigaction al = {};
  al.sa_handler = OnAlarm;
  sigemptyset(&al.sa_mask);
  sigaction(SIGALRM, &al, nullptr);
  return &g_stop;
}

}  // namespace mcsp::transport

// Starting a child program the way every mcsp launcher does (the local fleet, the scenario
// benchmark, the multi-process tests): argv from a vector, the child bound to this process's
// life (PR_SET_PDEATHSIG), its output where the caller wants it, and its end read as the
// shell reads one.
#pragma once

#include <signal.h>
#include <sys/types.h>

#include <string>
#include <vector>

namespace mcsp {

struct SpawnOptions {
  int death_signal = SIGTERM;     // the child gets this if this process dies first
  std::string output_file;        // the child's stdout and stderr, truncated; empty: inherited
  bool stderr_only = false;       // output_file takes the child's stderr alone
  bool stdout_to_stderr = false;  // with no output file, the child's stdout joins its stderr
};

// Starts exe with args (argv[0] is exe) and returns its pid. Throws InputError when no process
// can be made; a child that cannot run exe exits 127 after saying so on its stderr.
pid_t SpawnChild(const std::string& exe, const std::vector<std::string>& args,
                 const SpawnOptions& options = SpawnOptions());

// A waitpid status as the shell reports it: the exit status, or 128 + the signal.
int ExitCodeOf(int wait_status);

}  // namespace mcsp

// The whole fleet on this machine, as child processes of mcsp-plan: N joint solver workers, one
// agent per robot, and the coordinator, all on loopback with one Discovery/Tag. The children
// are stopped when the coordinator ends, when mcsp-plan gets SIGINT/SIGTERM, and — through
// PR_SET_PDEATHSIG — when mcsp-plan dies without a chance to stop them. No orphan survives.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "core/log_level.h"

namespace mcsp {

struct LocalFleetOptions {
  std::string bin_dir;                    // where mcsp-coordinator, -agent and -solver live
  std::vector<std::string> agent_robots;  // one mcsp-agent each
  int workers = 1;                        // mcsp-solver processes
  int domain = 0;
  std::string tag;
  std::string profile_uri;  // CYCLONEDDS_URI given to every child
  // A folder of identities (deploy/security/make-security.sh): each child runs DDS Security
  // with DIR/<its role>/security.xml added to its profile. Empty: no DDS Security.
  std::string security_dir;
  bool verbose_workers = false;
  LogLevel log_level = LogLevel::kInfo;  // every child's --log-level
  // One log file per child: DIR/<worker id>.log (agent-ROBOT, solver-N) with all a worker
  // writes, DIR/coordinator.log with the coordinator's log (its stderr; the run's result lines
  // still go to this terminal), and DIR/fleet.txt: a line per child with role, id, pid and log
  // file, then how each ended. Created if missing. Empty: every child writes to this terminal.
  std::string log_dir;
  std::vector<std::string> coordinator_args;  // SCENARIO and the planning options
  double stop_grace_s = 5.0;                  // SIGTERM, then SIGKILL after this
};

// The CYCLONEDDS_URI of a child in role ("coordinator", "agent" or "solver"): the profile, and
// with security_dir the role's security fragment. Throws InputError naming the missing or
// unusable file, and how to make it.
std::string ChildConfiguration(const LocalFleetOptions& options, const std::string& role);

// Runs the fleet until the coordinator exits; returns its exit status (128 + signal if it was
// killed). *stop (set by a signal handler) stops everything early.
int RunLocalFleet(const LocalFleetOptions& options, const std::atomic<bool>* stop);

// The folder of the running program (/proc/self/exe): where the fleet's programs are installed
// beside it.
std::string ExecutableDir();

}  // namespace mcsp

// The loop of a solving process — a per-robot agent (mcsp-agent) or a joint solver worker
// (mcsp-solver). Both do the same work; they differ in what the coordinator sends them: an
// agent gets the single-robot components of its robot first, a joint solver worker the coupled
// components, and either takes overflow. The loop: read scenarios (one per plan id, built into
// a robot system and a solver), queue the requests assigned to this worker, solve them one at a
// time in arrival order, publish each result and the worker's status. A solve is a pure
// function of its request; nothing carries over from one solve into the next. Who may ask for
// what, and how much, is agents/work_admission.h.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "agents/worker_channel.h"
#include "core/log_level.h"
#include "transport/fleet_participant.h"

namespace mcsp {

struct WorkerOptions {
  transport::WorkerRole role = transport::WorkerRole::kSolver;
  std::string robot;      // an agent's robot
  std::string worker_id;  // empty: <role>[-robot]-<host>-<pid>
  transport::DomainOptions domain;
  LogLevel log_level = LogLevel::kInfo;  // core/log_level.h
  // Where the log lines go (each with the role and id in front); empty: stderr.
  std::function<void(const std::string&)> log;
};

// Runs until *stop is set (by a signal handler), on a DDS channel for options.domain. Returns
// the process exit status (3 when DDS fails).
int RunWorker(const WorkerOptions& options, const std::atomic<bool>* stop);

// The same loop on any channel (agents/worker_channel.h): the bus and the clock it runs by.
int RunWorkerLoop(const WorkerOptions& options, WorkerChannel* channel,
                  const std::atomic<bool>* stop);

// The default worker id.
std::string DefaultWorkerId(const WorkerOptions& options);

}  // namespace mcsp

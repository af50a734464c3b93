// Who is in a pool of workers, from what they announce on mcsp/worker_status (and what plans
// are running, from mcsp/plan_progress): the latest status of each live worker, a worker gone
// (disposed on a clean exit, or its writer lost) removed. What mcsp-fleet prints; no DDS here,
// so it is tested on its own.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "transport/messages.h"

namespace mcsp {

class FleetRoster {
 public:
  void Update(const transport::Received<transport::WorkerStatusMessage>& status);
  void Update(const transport::Received<transport::PlanProgressMessage>& progress);

  // Live workers by id; plans last reported, by id.
  std::vector<transport::WorkerStatusMessage> Workers() const;
  std::vector<transport::PlanProgressMessage> Plans() const;

  // A table a person reads: one line per worker (id, role, robot, host, pid, in flight of
  // capacity, solves, incarnation), then one per plan; "no workers" when there are none.
  std::string Table() const;

 private:
  std::map<std::string, transport::WorkerStatusMessage> workers_;
  std::map<std::string, transport::PlanProgressMessage> plans_;
};

}  // namespace mcsp

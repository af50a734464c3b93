#include "coordinator/fleet_roster.h"

#include <algorithm>
#include <cstdio>

namespace mcsp {

void FleetRoster::Update(const transport::Received<transport::WorkerStatusMessage>& status) {
  const std::string& id = status.value.worker_id;
  if (status.state != transport::InstanceState::kAlive) {
    workers_.erase(id);
    return;
  }
  if (status.valid_data) workers_[id] = status.value;
}

void FleetRoster::Update(const transport::Received<transport::PlanProgressMessage>& progress) {
  if (progress.state != transport::InstanceState::kAlive) {
    plans_.erase(progress.value.plan_id);
    return;
  }
  if (progress.valid_data) plans_[progress.value.plan_id] = progress.value;
}

std::vector<transport::WorkerStatusMessage> FleetRoster::Workers() const {
  std::vector<transport::WorkerStatusMessage> out;
  for (const auto& [id, w] : workers_) out.push_back(w);
  return out;
}

std::vector<transport::PlanProgressMessage> FleetRoster::Plans() const {
  std::vector<transport::PlanProgressMessage> out;
  for (const auto& [id, p] : plans_) out.push_back(p);
  return out;
}

std::string FleetRoster::Table() const {
  if (workers_.empty() && plans_.empty()) return "no workers\n";
  // Columns as wide as their widest entry, so that ids and hosts of any length line up.
  size_t id_w = 2, robot_w = 5, host_w = 4;
  for (const auto& [id, w] : workers_) {
    id_w = std::max(id_w, id.size());
    robot_w = std::max(robot_w, w.robot.size());
    host_w = std::max(host_w, w.host.size());
  }
  std::string out;
  char line[1024];
  std::snprintf(line, sizeof(line), "%-*s  %-6s  %-*s  %-*s  %7s  %9s  %8s  %s\n",
                static_cast<int>(id_w), "id", "role", static_cast<int>(robot_w), "robot",
                static_cast<int>(host_w), "host", "pid", "in flight", "solves", "incarnation");
  out += line;
  for (const auto& [id, w] : workers_) {
    const std::string load = std::to_string(w.in_flight) + "/" + std::to_string(w.capacity);
    std::snprintf(line, sizeof(line), "%-*s  %-6s  %-*s  %-*s  %7d  %9s  %8llu  %016llx\n",
                  static_cast<int>(id_w), id.c_str(), transport::ToString(w.role),
                  static_cast<int>(robot_w), w.robot.empty() ? "-" : w.robot.c_str(),
                  static_cast<int>(host_w), w.host.c_str(), static_cast<int>(w.pid), load.c_str(),
                  static_cast<unsigned long long>(w.solved),
                  static_cast<unsigned long long>(w.incarnation));
    out += line;
  }
  out += std::to_string(workers_.size()) + (workers_.size() == 1 ? " worker" : " workers");
  out += ", " + std::to_string(plans_.size()) + (plans_.size() == 1 ? " plan" : " plans") + "\n";
  for (const auto& [id, p] : plans_) {
    std::snprintf(line, sizeof(line),
                  "plan %s: %d expansions, tree %d, queue %d, %d solves, best cost %.3f, %.1f s\n",
                  id.c_str(), p.expansions, p.tree_size, p.queue_size, p.solves, p.best_cost,
                  p.elapsed_s);
    out += line;
  }
  return out;
}

}  // namespace mcsp

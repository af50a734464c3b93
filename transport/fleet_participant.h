// A process's place in the fleet: one DDS participant with the fleet's topics (idl/fleet.idl),
// each created with its QoS on the topic so that readers and writers agree:
//   mcsp/scenario       reliable, transient-local, keep last 1 per plan (late workers get it)
//   mcsp/solve_request  reliable, volatile, keep all (one instance per request id)
//   mcsp/solve_result   reliable, volatile, keep all (a rogue sample cannot hide a real one)
//   mcsp/worker_status  reliable, transient-local, keep last 1 per worker
//   mcsp/plan_progress  reliable, volatile, keep last 1 per plan
//   mcsp/plan           reliable, transient-local, keep last 1 per plan
// Only the endpoints a role needs are created. Reading is by polling from the caller's own
// thread (a waitset inside); there are no listeners, so nothing runs on Cyclone's threads.
// This header shows no DDS type: transport/ is the only code that includes Cyclone.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "transport/messages.h"

namespace mcsp::transport {

class TransportError : public std::runtime_error {
 public:
  explicit TransportError(const std::string& what) : std::runtime_error(what) {}
};

struct DomainOptions {
  uint32_t domain_id = 0;
  // Discovery/Tag: only participants with an equal tag see each other. Appended to the
  // CYCLONEDDS_URI profile; empty keeps the profile's. See CheckTag
  // (transport/dds_configuration.h).
  std::string tag;
};

struct FleetEndpoints {
  bool write_scenario = false, read_scenario = false;
  bool write_requests = false, read_requests = false;
  bool write_results = false, read_results = false;
  bool write_status = false, read_status = false;
  bool write_progress = false, read_progress = false;
  // Plans are written for recorders and viewers; no FleetParticipant reads them.
  bool write_plan = false;

  static FleetEndpoints Coordinator();
  static FleetEndpoints Worker();
  static FleetEndpoints Everything();  // tests and tools
};

class FleetParticipant {
 public:
  FleetParticipant(const DomainOptions& domain, const FleetEndpoints& endpoints);
  ~FleetParticipant();
  FleetParticipant(const FleetParticipant&) = delete;
  FleetParticipant& operator=(const FleetParticipant&) = delete;

  PeerKey key() const;

  // Malformed samples are dropped by the Take* calls and reported here (default: stderr).
  void SetRejectHandler(std::function<void(const std::string&)> on_reject);

  void Write(const ScenarioMessage& m);
  void DisposeScenario(const std::string& plan_id);
  void Write(const SolveRequestMessage& m);
  void DisposeRequest(const std::string& plan_id, uint64_t request_id);
  void Write(const SolveResultMessage& m);
  // Forgets a result instance once its request is disposed, so caches stay bounded.
  void UnregisterResult(const std::string& plan_id, uint64_t request_id);
  void Write(const WorkerStatusMessage& m);
  void DisposeStatus(const std::string& worker_id);
  void Write(const PlanProgressMessage& m);
  void Write(const PlanMessage& m);

  std::vector<Received<ScenarioMessage>> TakeScenarios();
  std::vector<Received<SolveRequestMessage>> TakeRequests();
  std::vector<Received<SolveResultMessage>> TakeResults();
  std::vector<Received<WorkerStatusMessage>> TakeStatuses();
  std::vector<Received<PlanProgressMessage>> TakeProgress();

  // Blocks until a reader has data or timeout_s passes. True if woken by data.
  bool Wait(double timeout_s);

  // Whether the participant `peer` has a solve-request reader matched with our writer:
  // a request written before that would be dropped silently.
  bool PeerReadsRequests(const PeerKey& peer);

  // Waits until readers have acknowledged everything written (before a clean exit).
  void Flush(double timeout_s);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mcsp::transport

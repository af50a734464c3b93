// What the worker loop (agents/worker_loop.h) needs of the bus, and the clock it runs by: take
// scenarios and requests with their real senders, write results and the worker's status, forget
// a result, wait for traffic. DdsWorkerChannel is the real one over a FleetParticipant with a
// worker's endpoints; tests give the loop an in-memory channel with a clock they advance, so
// what a worker accepts from whom and when it gives up are tested without DDS or processes.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "transport/fleet_participant.h"
#include "transport/messages.h"

namespace mcsp {

class WorkerChannel {
 public:
  using Clock = std::chrono::steady_clock;
  virtual ~WorkerChannel() = default;

  virtual std::vector<transport::Received<transport::ScenarioMessage>> TakeScenarios() = 0;
  virtual std::vector<transport::Received<transport::SolveRequestMessage>> TakeRequests() = 0;
  virtual void Write(const transport::SolveResultMessage& result) = 0;
  // Our result for that request is no longer wanted: readers may forget it.
  virtual void UnregisterResult(const std::string& plan_id, uint64_t request_id) = 0;
  virtual void Write(const transport::WorkerStatusMessage& status) = 0;
  virtual void DisposeStatus(const std::string& worker_id) = 0;
  // Until traffic arrives or timeout_s passes on this channel's clock.
  virtual void Wait(double timeout_s) = 0;
  // Until what was written is acknowledged, at most timeout_s (before a clean exit).
  virtual void Flush(double timeout_s) = 0;
  virtual Clock::time_point Now() = 0;
};

// The channel over DDS: a participant with a worker's endpoints, and the steady clock. Samples
// that do not convert are dropped by the participant and reported to on_reject.
class DdsWorkerChannel : public WorkerChannel {
 public:
  DdsWorkerChannel(const transport::DomainOptions& domain,
                   std::function<void(const std::string&)> on_reject)
      : participant_(domain, transport::FleetEndpoints::Worker()) {
    participant_.SetRejectHandler(std::move(on_reject));
  }
  std::vector<transport::Received<transport::ScenarioMessage>> TakeScenarios() override {
    return participant_.TakeScenarios();
  }
  std::vector<transport::Received<transport::SolveRequestMessage>> TakeRequests() override {
    return participant_.TakeRequests();
  }
  void Write(const transport::SolveResultMessage& result) override { participant_.Write(result); }
  void UnregisterResult(const std::string& plan_id, uint64_t request_id) override {
    participant_.UnregisterResult(plan_id, request_id);
  }
  void Write(const transport::WorkerStatusMessage& status) override { participant_.Write(status); }
  void DisposeStatus(const std::string& worker_id) override {
    participant_.DisposeStatus(worker_id);
  }
  void Wait(double timeout_s) override { participant_.Wait(timeout_s); }
  void Flush(double timeout_s) override { participant_.Flush(timeout_s); }
  Clock::time_point Now() override { return Clock::now(); }

 private:
  transport::FleetParticipant participant_;
};

}  // namespace mcsp

// What the fleet's scheduler (DdsEvaluator) needs of the bus, and the clock it runs by: send and
// withdraw solve requests, take results and worker statuses, ask whether a worker hears
// requests yet, and wait for traffic. DdsFleetChannel is the real one over a FleetParticipant;
// tests give the scheduler an in-memory channel with a clock they advance, so assignment,
// reassignment and the cache are tested deterministically and without DDS.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "transport/fleet_participant.h"
#include "transport/messages.h"

namespace mcsp {

class FleetChannel {
 public:
  using Clock = std::chrono::steady_clock;
  virtual ~FleetChannel() = default;

  virtual void Send(const transport::SolveRequestMessage& request) = 0;
  // The request is answered (or abandoned): workers drop it and forget their result.
  virtual void Withdraw(const std::string& plan_id, uint64_t request_id) = 0;
  virtual std::vector<transport::Received<transport::SolveResultMessage>> TakeResults() = 0;
  virtual std::vector<transport::Received<transport::WorkerStatusMessage>> TakeStatuses() = 0;
  // Whether a request sent now would reach the worker `peer` (its request reader is matched).
  virtual bool PeerReadsRequests(const transport::PeerKey& peer) = 0;
  // Until traffic arrives or timeout_s passes on this channel's clock.
  virtual void Wait(double timeout_s) = 0;
  virtual Clock::time_point Now() = 0;
};

// The channel over DDS: the coordinator's FleetParticipant and the steady clock.
class DdsFleetChannel : public FleetChannel {
 public:
  explicit DdsFleetChannel(transport::FleetParticipant* participant) : participant_(participant) {}
  void Send(const transport::SolveRequestMessage& request) override {
    participant_->Write(request);
  }
  void Withdraw(const std::string& plan_id, uint64_t request_id) override {
    participant_->DisposeRequest(plan_id, request_id);
  }
  std::vector<transport::Received<transport::SolveResultMessage>> TakeResults() override {
    return participant_->TakeResults();
  }
  std::vector<transport::Received<transport::WorkerStatusMessage>> TakeStatuses() override {
    return participant_->TakeStatuses();
  }
  bool PeerReadsRequests(const transport::PeerKey& peer) override {
    return participant_->PeerReadsRequests(peer);
  }
  void Wait(double timeout_s) override { participant_->Wait(timeout_s); }
  Clock::time_point Now() override { return Clock::now(); }

 private:
  transport::FleetParticipant* participant_;
};

}  // namespace mcsp

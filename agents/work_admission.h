// What a worker accepts from whom, and how much of it. Without DDS Security anyone on the
// domain and tag can publish on the fleet's topics, so the worker trusts a sample's real
// sender (its DDS participant, which a sample cannot forge) rather than what it says:
//   - a plan is its plan id *and* the participant that published its scenario: requests,
//     withdrawals and re-assignments count for the plan of the participant that sent them, so
//     a stranger reusing a coordinator's plan id makes a plan of its own and cannot touch the
//     coordinator's;
//   - what one participant can make the worker hold is bounded: plans per publisher, queued
//     requests per plan and per publisher, and in all;
//   - each cause of a refusal is logged once, so a flood cannot flood the log either.
// With DDS Security on (deploy/security/) only coordinator identities may publish scenarios
// and requests at all; this is the defence that still holds without it.
#pragma once

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <utility>

#include "core/once_per_cause.h"
#include "transport/messages.h"

namespace mcsp {

// A plan as a worker knows it: who published its scenario, and its id.
struct PlanKey {
  transport::PeerKey owner;
  std::string plan_id;
  friend bool operator<(const PlanKey& a, const PlanKey& b) {
    return std::tie(a.owner, a.plan_id) < std::tie(b.owner, b.plan_id);
  }
  friend bool operator==(const PlanKey& a, const PlanKey& b) {
    return a.owner == b.owner && a.plan_id == b.plan_id;
  }
};

struct AdmissionLimits {
  size_t max_plans_per_publisher = 8;     // loaded or refused, at once
  size_t max_queued_per_plan = 64;        // the coordinator keeps a few in flight per worker
  size_t max_queued_per_publisher = 256;  // over all its plans, published or not yet
  size_t max_queued = 1024;               // over all publishers
  size_t max_log_causes = 1024;           // refusal causes remembered to log each once
};

enum class Admission {
  kAccepted,
  kOverLimit,   // the publisher (or the plan, or the worker) holds as much as it may
  kUnknownPeer  // the sender's participant is not known (no matched writer)
};
const char* ToString(Admission a);

class WorkAdmission {
 public:
  explicit WorkAdmission(AdmissionLimits limits = {})
      : limits_(limits), logged_(limits.max_log_causes) {}

  // Whether the scenario of `plan` may be taken on (loaded or refused): its publisher holds
  // fewer plans than its limit. kAccepted counts the plan against it until EndPlan.
  Admission AdmitPlan(const PlanKey& plan);
  void EndPlan(const PlanKey& plan);
  size_t PlansOf(const transport::PeerKey& publisher) const;

  // Whether a request for `plan` (sent by plan.owner) may be queued.
  Admission AdmitRequest(const PlanKey& plan) const;
  void Queued(const PlanKey& plan);
  void Dequeued(const PlanKey& plan);
  size_t QueuedFor(const transport::PeerKey& publisher) const;

  // True the first time a cause is seen: the caller logs it then and stays quiet after.
  bool FirstTime(const std::string& cause) { return logged_.First(cause); }

 private:
  AdmissionLimits limits_;
  std::set<PlanKey> plans_;
  std::map<transport::PeerKey, size_t> plans_of_;     // publisher -> its plans taken on
  std::map<PlanKey, size_t> queued_plan_;             // plan -> requests queued
  std::map<transport::PeerKey, size_t> queued_peer_;  // publisher -> requests queued
  size_t queued_ = 0;
  OncePerCause logged_;
};

}  // namespace mcsp

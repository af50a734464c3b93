#include "agents/work_admission.h"

namespace mcsp {
namespace {

bool Known(const transport::PeerKey& k) { return k != transport::PeerKey{}; }

}  // namespace

const char* ToString(Admission a) {
  switch (a) {
    case Admission::kAccepted:
      return "accepted";
    case Admission::kOverLimit:
      return "over its limit";
    case Admission::kUnknownPeer:
      return "from an unknown participant";
  }
  return "?";
}

Admission WorkAdmission::AdmitPlan(const PlanKey& plan) {
  if (!Known(plan.owner)) return Admission::kUnknownPeer;
  if (plans_.count(plan) > 0) return Admission::kAccepted;
  if (PlansOf(plan.owner) >= limits_.max_plans_per_publisher) return Admission::kOverLimit;
  plans_.insert(plan);
  ++plans_of_[plan.owner];
  return Admission::kAccepted;
}

void WorkAdmission::EndPlan(const PlanKey& plan) {
  if (plans_.erase(plan) == 0) return;
  auto n = plans_of_.find(plan.owner);
  if (n != plans_of_.end() && --n->second == 0) plans_of_.erase(n);
}

size_t WorkAdmission::PlansOf(const transport::PeerKey& publisher) const {
  auto it = plans_of_.find(publisher);
  return it == plans_of_.end() ? 0 : it->second;
}

Admission WorkAdmission::AdmitRequest(const PlanKey& plan) const {
  if (!Known(plan.owner)) return Admission::kUnknownPeer;
  auto it = queued_plan_.find(plan);
  if (it != queued_plan_.end() && it->second >= limits_.max_queued_per_plan)
    return Admission::kOverLimit;
  if (QueuedFor(plan.owner) >= limits_.max_queued_per_publisher) return Admission::kOverLimit;
  if (queued_ >= limits_.max_queued) return Admission::kOverLimit;
  return Admission::kAccepted;
}

void WorkAdmission::Queued(const PlanKey& plan) {
  ++queued_plan_[plan];
  ++queued_peer_[plan.owner];
  ++queued_;
}

void WorkAdmission::Dequeued(const PlanKey& plan) {
  if (auto it = queued_plan_.find(plan); it != queued_plan_.end() && --it->second == 0)
    queued_plan_.erase(it);
  if (auto it = queued_peer_.find(plan.owner); it != queued_peer_.end() && --it->second == 0)
    queued_peer_.erase(it);
  if (queued_ > 0) --queued_;
}

size_t WorkAdmission::QueuedFor(const transport::PeerKey& publisher) const {
  auto it = queued_peer_.find(publisher);
  return it == queued_peer_.end() ? 0 : it->second;
}

}  // namespace mcsp

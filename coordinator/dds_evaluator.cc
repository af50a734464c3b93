#include "coordinator/dds_evaluator.h"

#include <chrono>
#include <map>
#include <set>

#include "transport/message_checks.h"

namespace mcsp {
namespace {

using Clock = std::chrono::steady_clock;
using transport::InstanceState;
using transport::PeerKey;
using transport::WorkerRole;

double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

struct WorkerEntry {
  transport::WorkerStatusMessage status;
  PeerKey key;
  std::set<uint64_t> requests;  // ours, assigned and unanswered
};

struct PendingRequest {
  size_t index = 0;  // into the queries of this batch
  uint64_t request_id = 0;
  uint32_t attempt = 0;
  std::string worker;               // current assignment; empty when unassigned
  std::set<PeerKey> sent_to;        // every participant it went to: any may answer
  std::set<std::string> timed_out;  // workers that let it pass its deadline
  Clock::time_point deadline;
  bool done = false;
};

}  // namespace

struct DdsEvaluator::Impl {
  transport::FleetParticipant* participant;
  const RobotSystem& system;
  DdsEvaluatorOptions options;
  DdsEvaluatorStats stats;
  std::map<std::string, WorkerEntry> workers;
  std::set<std::string> foreign_plans;  // plan ids of results not ours, logged once
  uint64_t next_request_id = 1;

  // The batch being evaluated.
  const std::vector<InverseStanceQuery>* queries = nullptr;
  std::vector<PendingRequest> pending;
  std::map<uint64_t, size_t> by_id;
  std::vector<InverseStanceResult> results;
  size_t remaining = 0;

  Impl(transport::FleetParticipant* p, const RobotSystem& s, DdsEvaluatorOptions o)
      : participant(p), system(s), options(std::move(o)) {
    if (!options.log) options.log = [](const std::string&) {};
  }

  void Log(const std::string& s) { options.log(s); }

  void Unassign(PendingRequest& r) {
    auto w = workers.find(r.worker);
    if (w != workers.end()) w->second.requests.erase(r.request_id);
    r.worker.clear();
  }

  void Requeue(WorkerEntry& w, const std::string& why) {
    for (uint64_t id : std::set<uint64_t>(w.requests)) {
      auto it = by_id.find(id);
      if (it == by_id.end()) continue;
      PendingRequest& r = pending[it->second];
      if (r.done) continue;
      Log("request " + std::to_string(id) + " moves off " + w.status.worker_id + ": " + why);
      ++stats.reassigned;
      Unassign(r);
    }
    w.requests.clear();
  }

  void ReadStatuses() {
    for (auto& s : participant->TakeStatuses()) {
      const std::string& id = s.value.worker_id;
      auto it = workers.find(id);
      if (s.state != InstanceState::kAlive) {
        if (it == workers.end()) continue;
        const bool crashed = s.state == InstanceState::kNoWriters;
        Log("worker " + id + (crashed ? " lost (lease expired)" : " left"));
        Requeue(it->second, crashed ? "worker lost" : "worker left");
        workers.erase(it);
        continue;
      }
      if (!s.valid_data) continue;
      if (it == workers.end()) {
        Log("worker " + id + " joined: " + transport::ToString(s.value.role) +
            (s.value.robot.empty() ? "" : " for " + s.value.robot) + " on " + s.value.host +
            ", pid " + std::to_string(s.value.pid));
        it = workers.emplace(id, WorkerEntry{}).first;
      } else if (it->second.status.incarnation != s.value.incarnation) {
        Log("worker " + id + " restarted (new incarnation " + std::to_string(s.value.incarnation) +
            ")");
        Requeue(it->second, "worker restarted");
      }
      it->second.status = s.value;
      it->second.key = s.publisher;
    }
  }

  void ReadResults() {
    for (auto& r : participant->TakeResults()) {
      if (r.state != InstanceState::kAlive || !r.valid_data) continue;
      const transport::SolveResultMessage& m = r.value;
      if (m.plan_id != options.plan_id) {
        if (foreign_plans.insert(m.plan_id).second)
          Log("ignoring results of plan '" + m.plan_id + "': not this plan");
        continue;
      }
      auto it = by_id.find(m.request_id);
      if (it == by_id.end()) {
        if (m.request_id >= next_request_id) {
          ++stats.rejected;
          Log("rejected a result for request " + std::to_string(m.request_id) +
              ", never sent (from worker '" + m.worker_id + "')");
        }
        continue;  // else: a late answer to an earlier batch
      }
      PendingRequest& p = pending[it->second];
      if (p.sent_to.count(r.publisher) == 0) {
        ++stats.rejected;
        Log("rejected a result for request " + std::to_string(m.request_id) +
            " from a participant it was not sent to (claims worker '" + m.worker_id + "')");
        continue;
      }
      const InverseStanceQuery& q = (*queries)[p.index];
      const std::string bad = transport::CheckResultShape(system, q, m.result);
      if (!bad.empty()) {
        ++stats.rejected;
        Log("rejected the result of request " + std::to_string(m.request_id) + " from " +
            m.worker_id + ": " + bad);
        continue;
      }
      if (p.done) {
        ++stats.duplicates;
        continue;
      }
      results[p.index] = m.result;
      p.done = true;
      --remaining;
      Unassign(p);
    }
  }

  void CheckDeadlines() {
    const Clock::time_point now = Clock::now();
    for (PendingRequest& p : pending) {
      if (p.done || p.worker.empty() || now < p.deadline) continue;
      Log("request " + std::to_string(p.request_id) + " unanswered by " + p.worker + " after " +
          std::to_string(options.request_timeout_s) + " s: reassigning");
      ++stats.reassigned;
      p.timed_out.insert(p.worker);
      Unassign(p);
    }
  }

  // The worker a request should go to now, or null if every able worker is full.
  WorkerEntry* Choose(const PendingRequest& p) {
    const InverseStanceQuery& q = (*queries)[p.index];
    const std::string own_robot =
        q.component.size() == 1 ? system.robot(q.component[0]).name() : std::string();
    WorkerEntry* best = nullptr;
    int best_rank = 1 << 30;
    for (auto& [id, w] : workers) {
      if (w.requests.size() >= std::max<uint32_t>(1, w.status.capacity)) continue;
      if (!participant->PeerReadsRequests(w.key)) continue;  // not ready: it would not hear
      int rank;
      if (!own_robot.empty()) {
        rank = w.status.role == WorkerRole::kAgent && w.status.robot == own_robot ? 0 : 2;
      } else {
        rank = w.status.role == WorkerRole::kSolver ? 0 : 2;
      }
      if (p.timed_out.count(id) > 0) rank += 4;  // only if nothing else is free
      rank = rank * 1000 + static_cast<int>(w.requests.size());
      if (rank < best_rank) {  // ties: the first id in order
        best_rank = rank;
        best = &w;
      }
    }
    return best;
  }

  void Assign() {
    for (PendingRequest& p : pending) {
      if (p.done || !p.worker.empty()) continue;
      WorkerEntry* w = Choose(p);
      if (!w) continue;
      transport::SolveRequestMessage m;
      m.plan_id = options.plan_id;
      m.request_id = p.request_id;
      m.attempt = ++p.attempt;
      m.worker_id = w->status.worker_id;
      m.query = (*queries)[p.index];
      participant->Write(m);
      p.worker = w->status.worker_id;
      p.sent_to.insert(w->key);
      p.deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(options.request_timeout_s));
      w->requests.insert(p.request_id);
    }
  }
};

DdsEvaluator::DdsEvaluator(transport::FleetParticipant* participant, const RobotSystem& system,
                           DdsEvaluatorOptions options)
    : impl_(std::make_unique<Impl>(participant, system, std::move(options))) {}

DdsEvaluator::~DdsEvaluator() = default;

const DdsEvaluatorStats& DdsEvaluator::stats() const { return impl_->stats; }

bool DdsEvaluator::WaitForWorkers(int count, double timeout_s) {
  Impl& m = *impl_;
  const Clock::time_point start = Clock::now();
  for (;;) {
    m.ReadStatuses();
    int ready = 0;
    for (auto& [id, w] : m.workers) ready += m.participant->PeerReadsRequests(w.key) ? 1 : 0;
    if (ready >= count) return true;
    if (Since(start) > timeout_s) return false;
    if (m.options.stop && m.options.stop()) throw EvaluationInterrupted("interrupted");
    m.participant->Wait(0.05);
  }
}

std::vector<InverseStanceResult> DdsEvaluator::Evaluate(
    const std::vector<InverseStanceQuery>& queries) {
  Impl& m = *impl_;
  m.queries = &queries;
  m.pending.assign(queries.size(), PendingRequest{});
  m.by_id.clear();
  m.results.assign(queries.size(), InverseStanceResult{});
  m.remaining = queries.size();
  for (size_t i = 0; i < queries.size(); ++i) {
    m.pending[i].index = i;
    m.pending[i].request_id = m.next_request_id++;
    m.by_id[m.pending[i].request_id] = i;
  }
  m.stats.requests += static_cast<int>(queries.size());
  Clock::time_point no_worker_since = Clock::now();
  while (m.remaining > 0) {
    if (m.options.stop && m.options.stop()) throw EvaluationInterrupted("interrupted");
    m.ReadStatuses();
    m.ReadResults();
    m.CheckDeadlines();
    m.Assign();
    if (m.remaining == 0) break;
    if (!m.workers.empty()) {
      no_worker_since = Clock::now();
    } else if (Since(no_worker_since) > m.options.worker_wait_s) {
      throw transport::TransportError("no worker in the fleet for " +
                                      std::to_string(m.options.worker_wait_s) + " s");
    }
    m.participant->Wait(0.1);
  }
  // Every answer is in: end the requests' instances, so workers drop any queued duplicate and
  // DDS caches stay bounded.
  for (const PendingRequest& p : m.pending)
    m.participant->DisposeRequest(m.options.plan_id, p.request_id);
  for (auto& [id, w] : m.workers) w.requests.clear();
  m.queries = nullptr;
  return std::move(m.results);
}

}  // namespace mcsp

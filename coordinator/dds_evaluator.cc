#include "coordinator/dds_evaluator.h"

#include <algorithm>
#include <chrono>
#include <deque>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "coordinator/query_fingerprint.h"
#include "core/once_per_cause.h"
#include "transport/message_checks.h"

namespace mcsp {
namespace {

using Clock = FleetChannel::Clock;
using transport::InstanceState;
using transport::PeerKey;
using transport::WorkerRole;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// A status under a known worker id from another participant than the one holding it.
struct Claim {
  transport::WorkerStatusMessage status;
  PeerKey key;
};

struct WorkerEntry {
  transport::WorkerStatusMessage status;
  PeerKey key;                  // the participant that holds the id
  std::set<uint64_t> requests;  // ours, assigned and unanswered
  std::optional<Claim> claim;
  bool ending = false;  // its status came disposed: it leaves when its participant is gone
  // Whether its participant has been seen hearing requests: until then, not hearing them means
  // discovery is not done, not that it is gone.
  bool heard = false;
  Clock::time_point joined;
};

// How long a worker that was never seen hearing requests keeps its id against a claim.
constexpr double kUnheardGraceS = 10.0;

// One solve request, from creation until its answer leaves the cache.
struct Request {
  uint64_t id = 0;
  InverseStanceQuery query;
  std::string fingerprint;
  long batch_index = -1;    // its place in the expansion being evaluated; -1: look-ahead only
  double priority = 0.0;    // look-ahead: the queue cost of the stance it would expand
  bool from_queue = false;  // look-ahead for a queued stance, not for a child of this expansion
  // A child's look-ahead: how deep along the guessed path (1: a child of the expansion), and
  // the follow-ups of its own answer (FollowUp::next, with its index there).
  int depth = 0;
  std::shared_ptr<const std::function<FollowUp(size_t, const InverseStanceResult&)>> next;
  size_t next_index = 0;
  uint32_t attempt = 0;
  std::string worker;               // current assignment; empty when unassigned
  std::set<PeerKey> sent_to;        // every participant it went to: any may answer
  std::set<std::string> timed_out;  // workers that let it pass its deadline
  Clock::time_point deadline;
  bool done = false;
  InverseStanceResult result;
};

}  // namespace

struct DdsEvaluator::Impl {
  FleetChannel* channel;
  const RobotSystem& system;
  DdsEvaluatorOptions options;
  FleetStatistics stats;
  std::map<std::string, WorkerEntry> workers;
  OncePerCause logged;  // causes of refusals already logged
  uint64_t next_request_id = 1;

  std::map<uint64_t, Request> requests;  // by id: outstanding, and answered ones kept as cache
  std::map<std::string, uint64_t> by_fingerprint;
  std::deque<uint64_t> answered;  // ids of answered requests, oldest first

  // The expansion being evaluated.
  const EvaluationHints* hints = nullptr;
  double batch_best_cost = 0.0;            // the cheapest follow-up stance of this expansion so far
  std::map<int, double> deeper_best_cost;  // the same for each depth of deeper guesses
  std::vector<InverseStanceResult> results;
  size_t remaining = 0;

  Impl(FleetChannel* c, const RobotSystem& s, DdsEvaluatorOptions o)
      : channel(c), system(s), options(std::move(o)) {
    if (!options.log) options.log = [](const std::string&) {};
  }

  void Log(LogLevel level, const std::string& s) {
    if (level <= options.log_level) options.log(s);
  }

  void Unassign(Request& r) {
    auto w = workers.find(r.worker);
    if (w != workers.end()) w->second.requests.erase(r.id);
    r.worker.clear();
  }

  void Requeue(WorkerEntry& w, const std::string& why) {
    for (uint64_t id : std::set<uint64_t>(w.requests)) {
      auto it = requests.find(id);
      if (it == requests.end() || it->second.done) continue;
      Log(LogLevel::kInfo,
          "request " + std::to_string(id) + " moves off " + w.status.worker_id + ": " + why);
      ++stats.reassigned;
      Unassign(it->second);
    }
    w.requests.clear();
  }

  // Logs s the first time its cause is seen.
  void LogOnce(const std::string& cause, const std::string& s) {
    if (logged.First(cause)) Log(LogLevel::kWarning, s + " (logged once)");
  }

  // A worker id belongs to the participant that announced it first, for as long as that
  // participant hears requests; a second participant's status under the id waits as its claim
  // and takes over only when the first is gone (a restart: its lease ran out) — not while the
  // first is still being discovered. So nobody can take a live worker's id, and a worker
  // restarted under its id is still seen.
  void Join(const std::string& id, const transport::WorkerStatusMessage& status,
            const PeerKey& key) {
    Log(LogLevel::kInfo, "worker " + id + " joined: " + transport::ToString(status.role) +
                             (status.robot.empty() ? "" : " for " + status.robot) + " on " +
                             status.host + ", pid " + std::to_string(status.pid));
    WorkerEntry& w = workers[id];
    w.status = status;
    w.key = key;
    w.joined = channel->Now();
  }

  // Whether w's participant hears requests now; remembers that it did.
  bool Hears(WorkerEntry& w) {
    const bool hears = channel->PeerReadsRequests(w.key);
    w.heard = w.heard || hears;
    return hears;
  }
  // Whether w's participant is gone: it heard requests once and no longer does (or never did,
  // long after it joined).
  bool Gone(WorkerEntry& w) {
    if (Hears(w)) return false;
    return w.heard || Seconds(channel->Now() - w.joined) > kUnheardGraceS;
  }

  void Leave(std::map<std::string, WorkerEntry>::iterator it, bool crashed) {
    Log(crashed ? LogLevel::kWarning : LogLevel::kInfo,
        "worker " + it->first + (crashed ? " lost (lease expired)" : " left"));
    Requeue(it->second, crashed ? "worker lost" : "worker left");
    workers.erase(it);
  }

  void PromoteClaims() {
    for (auto it = workers.begin(); it != workers.end();) {
      WorkerEntry& w = it->second;
      if ((!w.claim && !w.ending) || !Gone(w)) {
        ++it;
        continue;
      }
      if (!w.claim) {
        Leave(it++, false);  // ending: its dispose came with its last status, and it is gone
        continue;
      }
      Log(LogLevel::kInfo, "worker " + it->first + " restarted (new incarnation " +
                               std::to_string(w.claim->status.incarnation) + ", new participant)");
      Requeue(w, "worker restarted");
      w.status = w.claim->status;
      w.key = w.claim->key;
      w.claim.reset();
      ++it;
    }
  }

  // A sample with data is its writer's, whatever the instance's state says (a stranger's
  // dispose of the same worker id shows on the worker's unread status too); a sample without
  // data is a change of state by its sender.
  void ReadStatuses() {
    for (auto& s : channel->TakeStatuses()) {
      const std::string& id = s.value.worker_id;
      auto it = workers.find(id);
      if (!s.valid_data) {
        if (it == workers.end()) continue;
        WorkerEntry& w = it->second;
        if (s.state == InstanceState::kDisposed && s.publisher != w.key) {
          if (w.claim && w.claim->key == s.publisher) {
            w.claim.reset();  // the claimant left
          } else {
            LogOnce("dispose " + id,
                    "ignored a dispose of worker " + id + "'s status from another participant");
          }
          continue;
        }
        if (s.state != InstanceState::kAlive) Leave(it, s.state == InstanceState::kNoWriters);
        continue;
      }
      if (!options.accepted_workers.empty() && options.accepted_workers.count(id) == 0) {
        LogOnce("foreign " + id, "ignored worker " + id + ": not one of this plan's workers");
        continue;
      }
      if (it == workers.end()) {
        if (s.state == InstanceState::kNoWriters) continue;  // came and went unseen
        if (workers.size() >= options.max_workers) {
          LogOnce("full " + id, "ignored worker " + id + ": " +
                                    std::to_string(options.max_workers) + " workers known already");
          continue;
        }
        Join(id, s.value, s.publisher);
        continue;
      }
      WorkerEntry& w = it->second;
      if (s.publisher != w.key) {
        LogOnce("claim " + id, "worker " + id +
                                   ": a status from another participant; it is held until the "
                                   "first participant is gone");
        w.claim = Claim{s.value, s.publisher};
        continue;
      }
      if (w.status.incarnation != s.value.incarnation) {
        Log(LogLevel::kInfo, "worker " + id + " restarted (new incarnation " +
                                 std::to_string(s.value.incarnation) + ")");
        Requeue(w, "worker restarted");
      }
      w.status = s.value;
      w.ending = false;
      if (s.state == InstanceState::kNoWriters) {
        Leave(it, true);
      } else if (s.state == InstanceState::kDisposed) {
        w.ending = true;  // its own dispose, or a stranger's: settled when it stops hearing
      }
    }
    PromoteClaims();
  }

  // Forgets look-ahead requests no worker has started (for a child's guess overtaken by a
  // cheaper child, only those of children: the queue is what it was).
  void DropUnstartedLookAhead(bool queued_too = true) {
    for (auto it = requests.begin(); it != requests.end();) {
      const Request& r = it->second;
      if (!r.done && r.batch_index < 0 && r.worker.empty() && (queued_too || !r.from_queue)) {
        by_fingerprint.erase(r.fingerprint);
        it = requests.erase(it);
      } else {
        ++it;
      }
    }
  }

  // Look-ahead: the follow-ups of an answer to the expansion, for idle workers. Only a stance
  // cheaper than the queue's best can be expanded next, and it takes two workers: with one,
  // a wrong guess would hold up the next expansion.
  void Speculate(size_t index, const InverseStanceResult& result) {
    if (options.max_speculative <= 0 || !hints || !hints->follow_up || !result.solved()) return;
    if (workers.size() < 2) return;
    FollowUp f = hints->follow_up(index, result);
    // Only the cheapest stance of the expansion (if cheaper than the queue) is expanded next:
    // look ahead for it alone, and drop what has not started for a dearer one.
    if (!(f.cost < hints->next_cost) || !(f.cost < batch_best_cost)) return;
    batch_best_cost = f.cost;
    DropUnstartedLookAhead(false);
    AddGuesses(std::move(f), Guess{GuessOrigin::kChild, 1, ChildGuessesLeft()});
  }

  // How many more guesses along the likely path the look-ahead limit allows now.
  int ChildGuessesLeft() const {
    int outstanding = 0;
    for (const auto& [id, r] : requests)
      outstanding += !r.done && r.batch_index < 0 && !r.from_queue ? 1 : 0;
    return options.max_speculative * std::max(1, options.look_ahead_depth) - outstanding;
  }

  enum class GuessOrigin { kChild, kQueue };
  struct Guess {
    GuessOrigin origin;
    int depth;  // along the likely path; 0 for a queued stance
    int limit;  // requests it may add
  };
  // The requests of a guessed stance's expansion, up to the guess's limit.
  void AddGuesses(FollowUp f, const Guess& guess) {
    auto next =
        f.next
            ? std::make_shared<const std::function<FollowUp(size_t, const InverseStanceResult&)>>(
                  std::move(f.next))
            : nullptr;
    int added = 0;
    for (size_t i = 0; i < f.queries.size(); ++i) {
      InverseStanceQuery& q = f.queries[i];
      if (added >= guess.limit) return;
      std::string fp = QueryFingerprint(q);
      if (by_fingerprint.count(fp) > 0) continue;
      Request r;
      r.id = next_request_id++;
      r.query = std::move(q);
      r.fingerprint = fp;
      r.priority = f.cost;
      r.from_queue = guess.origin == GuessOrigin::kQueue;
      r.depth = guess.depth;
      r.next = next;
      r.next_index = i;
      ++stats.speculative;
      ++added;
      by_fingerprint[fp] = r.id;
      requests.emplace(r.id, std::move(r));
    }
  }

  // A guess answered: if it is the cheapest stance at its depth so far, and cheaper than the
  // queue, the search would likely expand it after its parent; guess its expansion too.
  void SpeculateDeeper(const Request& r, const InverseStanceResult& result) {
    if (r.depth <= 0 || r.depth >= options.look_ahead_depth || !r.next || !hints) return;
    if (!result.solved() || workers.size() < 2) return;
    FollowUp f = (*r.next)(r.next_index, result);
    double& best =
        deeper_best_cost.try_emplace(r.depth + 1, std::numeric_limits<double>::infinity())
            .first->second;
    if (f.queries.empty() || !(f.cost < hints->next_cost) || !(f.cost < best)) return;
    best = f.cost;
    AddGuesses(std::move(f), Guess{GuessOrigin::kChild, r.depth + 1, ChildGuessesLeft()});
  }

  // Look-ahead down the queue: the expansions of the next stances, for the workers this
  // expansion and its cheapest child leave idle; by queue cost, so after that child's. Like the
  // child's look-ahead, only with two workers or more.
  void SpeculateQueued() {
    if (options.queued_look_ahead <= 0 || !hints || !hints->queued) return;
    if (workers.size() < 2) return;
    for (size_t k = 0; k < static_cast<size_t>(options.queued_look_ahead); ++k) {
      std::optional<FollowUp> f = hints->queued(k);
      if (!f) return;
      AddGuesses(std::move(*f), Guess{GuessOrigin::kQueue, 0, std::numeric_limits<int>::max()});
    }
  }

  void Answered(Request& r, const InverseStanceResult& result) {
    r.done = true;
    r.result = result;
    Unassign(r);
    channel->Withdraw(options.plan_id, r.id);
    answered.push_back(r.id);
    if (r.batch_index >= 0) {
      results[static_cast<size_t>(r.batch_index)] = result;
      --remaining;
      Speculate(static_cast<size_t>(r.batch_index), result);
    } else {
      SpeculateDeeper(r, result);
    }
  }

  void ReadResults() {
    for (auto& rec : channel->TakeResults()) {
      // A result with data counts whatever its instance's state: a worker unregisters its
      // result once it sees the request withdrawn, which may be before we took it.
      if (!rec.valid_data) continue;
      const transport::SolveResultMessage& m = rec.value;
      if (m.plan_id != options.plan_id) {
        LogOnce("plan " + m.plan_id, "ignoring results of plan '" + m.plan_id + "': not this plan");
        continue;
      }
      auto it = requests.find(m.request_id);
      if (it == requests.end()) {
        if (m.request_id >= next_request_id) {
          ++stats.rejected;
          LogOnce("never sent " + transport::PeerName(rec.publisher),
                  "rejected a result for request " + std::to_string(m.request_id) +
                      ", never sent (from worker '" + m.worker_id + "', participant " +
                      transport::PeerName(rec.publisher) + ")");
        }
        continue;  // else: a late answer to a request long forgotten
      }
      Request& r = it->second;
      if (r.sent_to.count(rec.publisher) == 0) {
        ++stats.rejected;
        LogOnce("not sent to " + transport::PeerName(rec.publisher),
                "rejected a result for request " + std::to_string(m.request_id) +
                    " from a participant it was not sent to (claims worker '" + m.worker_id +
                    "', participant " + transport::PeerName(rec.publisher) + ")");
        continue;
      }
      const transport::ShapeCheck shape = transport::CheckResultShape(system, r.query, m.result);
      if (!shape.fits()) {
        ++stats.rejected;
        Log(LogLevel::kWarning, "rejected the result of request " + std::to_string(m.request_id) +
                                    " from " + m.worker_id + ": " + shape.message);
        continue;
      }
      if (r.done) {
        ++stats.duplicates;
        continue;
      }
      Answered(r, m.result);
    }
  }

  void CheckDeadlines() {
    const Clock::time_point now = channel->Now();
    for (auto& [id, r] : requests) {
      if (r.done || r.worker.empty() || now < r.deadline) continue;
      Log(LogLevel::kWarning, "request " + std::to_string(id) + " unanswered by " + r.worker +
                                  " after " + std::to_string(options.request_timeout_s) +
                                  " s: reassigning");
      ++stats.reassigned;
      ++stats.timed_out;
      r.timed_out.insert(r.worker);
      Unassign(r);
    }
  }

  // The worker a request should go to now, or null if every able worker is full.
  WorkerEntry* Choose(const Request& r) {
    const InverseStanceQuery& q = r.query;
    const std::string own_robot =
        q.component.size() == 1 ? system.robot(q.component[0]).name() : std::string();
    WorkerEntry* best = nullptr;
    int best_rank = 1 << 30;
    for (auto& [id, w] : workers) {
      if (w.requests.size() >= std::max<uint32_t>(1, w.status.capacity)) continue;
      if (!Hears(w)) continue;  // not ready: it would not hear
      int rank;
      if (!own_robot.empty()) {
        rank = w.status.role == WorkerRole::kAgent && w.status.robot == own_robot ? 0 : 2;
      } else {
        rank = w.status.role == WorkerRole::kSolver ? 0 : 2;
      }
      if (r.timed_out.count(id) > 0) rank += 4;  // only if nothing else is free
      rank = rank * 1000 + static_cast<int>(w.requests.size());
      if (rank < best_rank) {  // ties: the first id in order
        best_rank = rank;
        best = &w;
      }
    }
    return best;
  }

  void Send(Request& r, WorkerEntry& w) {
    transport::SolveRequestMessage m;
    m.plan_id = options.plan_id;
    m.request_id = r.id;
    m.attempt = ++r.attempt;
    m.worker_id = w.status.worker_id;
    m.query = r.query;
    channel->Send(m);
    r.worker = w.status.worker_id;
    r.sent_to.insert(w.key);
    r.deadline = channel->Now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(options.request_timeout_s));
    w.requests.insert(r.id);
  }

  // The expansion's own requests first, in candidate order; then look-ahead, shallowest guess
  // and cheapest stance first (ties: oldest first).
  void Assign() {
    for (auto& [id, r] : requests) {
      if (r.done || !r.worker.empty() || r.batch_index < 0) continue;
      if (WorkerEntry* w = Choose(r)) Send(r, *w);
    }
    std::vector<Request*> ahead;
    for (auto& [id, r] : requests)
      if (!r.done && r.worker.empty() && r.batch_index < 0) ahead.push_back(&r);
    // A deeper guess rests on a shallower one being right: by depth first (the queue's
    // stances with the expansion's children), then by cost.
    auto level = [](const Request* r) { return std::max(1, r->depth); };
    std::stable_sort(ahead.begin(), ahead.end(), [&](const Request* a, const Request* b) {
      return level(a) != level(b) ? level(a) < level(b) : a->priority < b->priority;
    });
    for (Request* r : ahead)
      if (WorkerEntry* w = Choose(*r)) Send(*r, *w);
  }

  // Answers beyond the cache's size are forgotten, oldest first.
  void TrimCache() {
    while (answered.size() > options.cache_entries) {
      auto it = requests.find(answered.front());
      answered.pop_front();
      if (it == requests.end()) continue;
      by_fingerprint.erase(it->second.fingerprint);
      requests.erase(it);
    }
  }
};

DdsEvaluator::DdsEvaluator(FleetChannel* channel, const RobotSystem& system,
                           DdsEvaluatorOptions options)
    : impl_(std::make_unique<Impl>(channel, system, std::move(options))) {}

DdsEvaluator::~DdsEvaluator() = default;

const FleetStatistics& DdsEvaluator::stats() const { return impl_->stats; }

bool DdsEvaluator::WaitForWorkers(int count, double timeout_s) {
  Impl& m = *impl_;
  const Clock::time_point start = m.channel->Now();
  for (;;) {
    m.ReadStatuses();
    int ready = 0;
    for (auto& [id, w] : m.workers) ready += m.Hears(w) ? 1 : 0;
    if (ready >= count) return true;
    if (Seconds(m.channel->Now() - start) > timeout_s) return false;
    if (m.options.stop && m.options.stop()) throw EvaluationInterrupted("interrupted");
    m.channel->Wait(0.05);
  }
}

std::vector<InverseStanceResult> DdsEvaluator::Evaluate(
    const std::vector<InverseStanceQuery>& queries, const EvaluationHints& hints) {
  Impl& m = *impl_;
  m.hints = &hints;
  m.batch_best_cost = std::numeric_limits<double>::infinity();
  m.deeper_best_cost.clear();
  m.results.assign(queries.size(), InverseStanceResult{});
  m.remaining = queries.size();
  m.stats.requests += static_cast<int>(queries.size());
  std::vector<size_t> known;  // queries answered ahead of time
  for (size_t i = 0; i < queries.size(); ++i) {
    std::string fp = QueryFingerprint(queries[i]);
    auto f = m.by_fingerprint.find(fp);
    if (f != m.by_fingerprint.end()) {
      Request& r = m.requests.at(f->second);
      ++m.stats.speculative_hits;
      if (r.done) {
        m.results[i] = r.result;
        --m.remaining;
        known.push_back(i);
      } else {
        r.batch_index = static_cast<long>(i);  // already under way: wait for it
      }
      continue;
    }
    Request r;
    r.id = m.next_request_id++;
    r.query = queries[i];
    r.fingerprint = std::move(fp);
    r.batch_index = static_cast<long>(i);
    m.by_fingerprint[r.fingerprint] = r.id;
    m.requests.emplace(r.id, std::move(r));
  }
  // Look-ahead not yet started belongs to guesses this expansion has overtaken.
  m.DropUnstartedLookAhead();
  for (size_t i : known) m.Speculate(i, m.results[i]);
  m.SpeculateQueued();
  Clock::time_point no_worker_since = m.channel->Now();
  while (m.remaining > 0) {
    if (m.options.stop && m.options.stop()) throw EvaluationInterrupted("interrupted");
    if (m.channel->Now() >= hints.deadline) {
      // The run is over: what is still out comes back as a time limit; workers may finish
      // those solves, and their answers stay in the cache.
      for (auto& [id, r] : m.requests) {
        if (r.done || r.batch_index < 0) continue;
        m.results[static_cast<size_t>(r.batch_index)].status = InverseStanceStatus::kTimeLimit;
        m.results[static_cast<size_t>(r.batch_index)].message =
            "the run's time limit passed before this query was answered";
      }
      m.remaining = 0;
      break;
    }
    m.ReadStatuses();
    m.ReadResults();
    m.CheckDeadlines();
    m.Assign();
    if (m.remaining == 0) break;
    if (!m.workers.empty()) {
      no_worker_since = m.channel->Now();
    } else if (Seconds(m.channel->Now() - no_worker_since) > m.options.worker_wait_s) {
      throw transport::TransportError("no worker in the fleet for " +
                                      std::to_string(m.options.worker_wait_s) + " s");
    }
    m.channel->Wait(0.1);
  }
  // This expansion's requests are answered; they stay as cache entries only.
  for (auto& [id, r] : m.requests) r.batch_index = -1;
  m.TrimCache();
  m.hints = nullptr;
  // Idle workers start on the look-ahead while the planner merges.
  m.Assign();
  return std::move(m.results);
}

}  // namespace mcsp

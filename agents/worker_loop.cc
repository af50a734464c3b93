#include "agents/worker_loop.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <deque>
#include <map>
#include <memory>
#include <random>
#include <vector>

#include "agents/scenario_message_load.h"
#include "agents/work_admission.h"
#include "core/error.h"
#include "solver/heap_reuse.h"
#include "solver/inverse_stance_solver.h"
#include "transport/message_checks.h"

namespace mcsp {
namespace {

using transport::InstanceState;
using transport::SolveRequestMessage;

std::string HostName() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "unknown";
  return buf;
}

// Different for every start of a worker, also under the same id.
uint64_t NewIncarnation() {
  std::random_device rd;
  const uint64_t t =
      static_cast<uint64_t>(std::chrono::system_clock::now().time_since_epoch().count());
  return (static_cast<uint64_t>(rd()) << 32) ^ rd() ^ t ^ static_cast<uint64_t>(getpid());
}

std::string WorkerIdOf(const WorkerOptions& options) {
  return options.worker_id.empty() ? DefaultWorkerId(options) : options.worker_id;
}

// A log line with the worker's role and id in front, where options.log says (stderr if empty).
void EmitLogLine(const WorkerOptions& options, const std::string& id, const std::string& s) {
  const std::string line =
      "[" + std::string(transport::ToString(options.role)) + " " + id + "] " + s;
  if (options.log) {
    options.log(line);
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
}

// One plan's problem as this worker sees it.
struct PlanContext {
  std::unique_ptr<LoadedScenario> loaded;
  std::unique_ptr<InverseStanceSolver> solver;
};

class Worker {
 public:
  Worker(const WorkerOptions& options, WorkerChannel* channel, const std::atomic<bool>* stop)
      : options_(options), channel_(channel), stop_(stop), id_(WorkerIdOf(options)) {
    status_.worker_id = id_;
    status_.role = options.role;
    status_.robot = options.robot;
    status_.capacity = 1;
    status_.incarnation = NewIncarnation();
    status_.host = HostName();
    status_.pid = static_cast<int32_t>(getpid());
    last_trim_ = channel_->Now();
  }

  int Run() {
    channel_->Write(status_);
    Log(LogLevel::kInfo, "ready (incarnation " + std::to_string(status_.incarnation) + ")");
    while (!stop_->load()) {
      // Wait for traffic unless a queued request can be answered now: one waiting for a
      // scenario that has not come must not turn the loop into a busy poll.
      const bool busy = HasWorkNow();
      channel_->Wait(busy ? 0.0 : 0.2);
      if (!busy) TrimWhenIdle();
      ReadScenarios();
      ReadRequests();
      SolveNext();
    }
    Log(LogLevel::kInfo, "stopping");
    channel_->DisposeStatus(id_);
    channel_->Flush(1.0);
    return 0;
  }

 private:
  // A request waiting to be solved, with the plan it is for: its id and its real sender.
  struct Queued {
    SolveRequestMessage m;
    PlanKey plan;
    std::chrono::steady_clock::time_point arrived;
  };

  void Log(LogLevel level, const std::string& s) const {
    if (level <= options_.log_level) EmitLogLine(options_, id_, s);
  }
  // Logs a refusal the first time its cause is seen.
  void LogOnce(const std::string& cause, const std::string& s) {
    if (admission_.FirstTime(cause)) Log(LogLevel::kWarning, s + " (logged once)");
  }
  static std::string Name(const PlanKey& plan) {
    return plan.plan_id + " (from participant " + transport::PeerName(plan.owner) + ")";
  }

  // What a flood of samples made Cyclone and this loop allocate is freed once taken, but the
  // solving heap keeps freed memory for reuse (solver/heap_reuse.h): give it back when idle,
  // at most once a second, so that a flood does not leave the worker large.
  void TrimWhenIdle() {
    const auto now = channel_->Now();
    if (!took_since_trim_ || now - last_trim_ < std::chrono::seconds(1)) return;
    ReturnFreedHeap();
    took_since_trim_ = false;
    last_trim_ = now;
  }

  bool Known(const PlanKey& plan) const {
    return plans_.count(plan) > 0 || rejected_plans_.count(plan) > 0;
  }
  // A participant touching a plan id that another participant published: it reaches only a
  // plan of its own under that id, never the other's. Said once per participant.
  void NoteStranger(const PlanKey& plan, const char* what) {
    for (const auto& [key, ctx] : plans_) {
      if (key.plan_id != plan.plan_id) continue;
      LogOnce("stranger " + transport::PeerName(plan.owner),
              "participant " + transport::PeerName(plan.owner) + " " + what + " plan " +
                  plan.plan_id + ", which participant " + transport::PeerName(key.owner) +
                  " published: it counts only for a plan of its own under that id");
      return;
    }
  }

  bool HasWorkNow() const {
    for (const Queued& q : queue_)
      if (Known(q.plan)) return true;
    return false;
  }

  void EndPlan(const PlanKey& plan) {
    const bool refused = rejected_plans_.erase(plan) > 0;
    const bool loaded = plans_.erase(plan) > 0;
    admission_.EndPlan(plan);
    DropQueued([&](const Queued& q) { return q.plan == plan; });
    if (loaded) Log(LogLevel::kInfo, "plan " + plan.plan_id + " ended");
    // A plan's robot system and solver can be large: give their memory back now rather than
    // hold it for a plan that may never come (the solving heap keeps freed memory otherwise).
    // Only when something ended: a stranger's disposes of nothing must not cost a trim each.
    if (loaded || refused) ReturnFreedHeap();
  }

  // A sample with data is its writer's, whatever the instance's state says (a stranger's
  // dispose of the same plan id shows on the coordinator's unread sample too); a sample
  // without data is a change of state by its sender.
  void ReadScenarios() {
    for (auto& r : channel_->TakeScenarios()) {
      took_since_trim_ = true;
      const PlanKey plan{r.publisher, r.value.plan_id};
      if (!r.valid_data) {
        if (r.state == InstanceState::kDisposed) {
          if (!Known(plan)) NoteStranger(plan, "disposes");
          EndPlan(plan);  // its publisher ended it
        } else if (r.state == InstanceState::kNoWriters) {
          std::vector<PlanKey> ended;  // every writer of the id is gone, whoever they were
          for (const auto& [key, ctx] : plans_)
            if (key.plan_id == plan.plan_id) ended.push_back(key);
          for (const auto& [key, why] : rejected_plans_)
            if (key.plan_id == plan.plan_id) ended.push_back(key);
          for (const PlanKey& key : ended) EndPlan(key);
        }
        continue;
      }
      // Written, then all its writers gone before we took it: nobody will ask for it.
      if (r.state == InstanceState::kNoWriters) continue;
      if (Known(plan)) continue;
      const Admission a = admission_.AdmitPlan(plan);
      if (a != Admission::kAccepted) {
        LogOnce("scenario " + transport::PeerName(plan.owner),
                "ignored the scenario of plan " + Name(plan) + ": " + ToString(a));
        continue;
      }
      try {
        // Each loaded plan holds a robot system and a solver: their number is bounded like
        // everything a peer can grow. A plan ends (and frees its place) when its scenario is
        // disposed or its coordinator is gone.
        if (plans_.size() >= kMaxLoadedPlans) {
          throw InputError("this worker holds " + std::to_string(kMaxLoadedPlans) +
                           " plans already");
        }
        auto ctx = std::make_unique<PlanContext>();
        ctx->loaded = std::make_unique<LoadedScenario>(LoadScenarioMessage(r.value));
        const RobotSystem& system = ctx->loaded->scenario.system;
        if (options_.role == transport::WorkerRole::kAgent && !options_.robot.empty()) {
          bool found = false;
          for (const RobotModel& m : system.robots()) found = found || m.name() == options_.robot;
          if (!found)
            Log(LogLevel::kInfo,
                "plan " + plan.plan_id + " has no robot " + options_.robot + "; overflow only");
        }
        ctx->solver = std::make_unique<InverseStanceSolver>(
            system, SolverOptionsFor(ctx->loaded->scenario.options));
        plans_[plan] = std::move(ctx);
        Log(LogLevel::kInfo, "plan " + plan.plan_id + " loaded: " + r.value.source +
                                 " (from participant " + transport::PeerName(plan.owner) + ")");
      } catch (const InputError& e) {
        Log(LogLevel::kWarning, "plan " + Name(plan) + " rejected: " + e.what());
        // Its requests are answered as rejected rather than left to wait for a scenario
        // that will never load; the memory of it is bounded like everything a peer can grow.
        if (rejected_plans_.size() >= kMaxRejectedPlans) {
          const PlanKey oldest = rejected_plans_.begin()->first;
          EndPlan(oldest);
        }
        rejected_plans_[plan] = e.what();
        ReturnFreedHeap();
      }
    }
  }

  template <class Pred>
  void DropQueued(Pred pred) {
    for (auto it = queue_.begin(); it != queue_.end();) {
      if (pred(*it)) {
        admission_.Dequeued(it->plan);
        it = queue_.erase(it);
      } else {
        ++it;
      }
    }
  }

  void ReadRequests() {
    for (auto& r : channel_->TakeRequests()) {
      took_since_trim_ = true;
      SolveRequestMessage& m = r.value;
      // A request is its sender's: for the plan that sender published.
      const PlanKey plan{r.publisher, m.plan_id};
      const uint64_t request_id = m.request_id;
      const auto same = [&](const Queued& q) {
        return q.plan == plan && q.m.request_id == request_id;
      };
      if (!r.valid_data) {
        if (r.state == InstanceState::kNoWriters) {
          // Its writers are gone: whoever queued it will not want its answer.
          DropQueued([&](const Queued& q) {
            return q.m.plan_id == m.plan_id && q.m.request_id == request_id;
          });
        } else if (r.state == InstanceState::kDisposed) {
          // Its sender has its answer: forget the request, and our result if it was for a
          // plan of that sender's (a stranger's dispose must not withdraw our answer to
          // someone else).
          DropQueued(same);
          if (Known(plan)) channel_->UnregisterResult(m.plan_id, request_id);
        }
        continue;
      }
      if (!Known(plan)) NoteStranger(plan, "sends requests for");
      DropQueued(same);  // reassigned to another worker, or a new attempt replaces the old one
      if (m.worker_id != id_) continue;
      const Admission a = admission_.AdmitRequest(plan);
      if (a != Admission::kAccepted) {
        LogOnce("queue " + transport::PeerName(plan.owner),
                "ignored requests of plan " + Name(plan) + ": " + ToString(a));
        continue;
      }
      admission_.Queued(plan);
      queue_.push_back(Queued{std::move(m), plan, channel_->Now()});
    }
  }

  void SolveNext() {
    // Requests wait for their plan's scenario, which may arrive after them, but not forever:
    // a request for a plan nobody publishes is dropped.
    const auto now = channel_->Now();
    DropQueued([&](const Queued& q) {
      if (Known(q.plan) || now - q.arrived <= kScenarioWait) return false;
      LogOnce("no scenario " + transport::PeerName(q.plan.owner),
              "dropped request " + std::to_string(q.m.request_id) + ": no scenario for plan " +
                  Name(q.plan));
      return true;
    });
    for (auto it = queue_.begin(); it != queue_.end();) {
      const auto refused = rejected_plans_.find(it->plan);
      if (refused == rejected_plans_.end()) {
        ++it;
        continue;
      }
      admission_.Dequeued(it->plan);
      Reject(it->m, "the plan's scenario was refused: " + refused->second);
      it = queue_.erase(it);
    }
    for (auto it = queue_.begin(); it != queue_.end(); ++it) {
      auto plan = plans_.find(it->plan);
      if (plan == plans_.end()) continue;
      admission_.Dequeued(it->plan);
      SolveRequestMessage m = std::move(it->m);
      queue_.erase(it);
      Solve(m, *plan->second);
      return;
    }
  }

  // The result message answering m, from this worker, without its result yet.
  transport::SolveResultMessage AnswerTo(const SolveRequestMessage& m) const {
    transport::SolveResultMessage out;
    out.plan_id = m.plan_id;
    out.request_id = m.request_id;
    out.attempt = m.attempt;
    out.worker_id = id_;
    out.incarnation = status_.incarnation;
    return out;
  }

  // Answers a request with kRejected and the reason, so that its coordinator need not wait for
  // a deadline to learn that no answer will come.
  void Reject(const SolveRequestMessage& m, const std::string& why) {
    Log(LogLevel::kWarning,
        "rejected request " + std::to_string(m.request_id) + " of plan " + m.plan_id + ": " + why);
    transport::SolveResultMessage out = AnswerTo(m);
    out.result.status = InverseStanceStatus::kRejected;
    out.result.message = why;
    channel_->Write(out);
  }

  void Solve(const SolveRequestMessage& m, PlanContext& ctx) {
    const RobotSystem& system = ctx.loaded->scenario.system;
    const transport::ShapeCheck shape = transport::CheckQueryShape(system, m.query);
    if (!shape.fits()) {
      Reject(m, shape.message);
      return;
    }
    status_.in_flight = 1;
    channel_->Write(status_);
    transport::SolveResultMessage out = AnswerTo(m);
    try {
      out.result = ctx.solver->Solve(m.query);
    } catch (const InputError& e) {
      out.result = InverseStanceResult{};
      out.result.status = InverseStanceStatus::kRejected;
      out.result.message = std::string("malformed query: ") + e.what();
      Log(LogLevel::kWarning,
          "request " + std::to_string(m.request_id) + ": " + out.result.message);
    }
    channel_->Write(out);
    ++status_.solved;
    status_.in_flight = 0;
    channel_->Write(status_);
    if (options_.log_level >= LogLevel::kDebug) {
      const InverseStanceQuery& q = m.query;
      std::string what = q.type == QueryType::kType1 ? "type 1"
                         : q.type == QueryType::kType2
                             ? "type 2 remove " + system.PairName(q.removed)
                             : "type 3 add " + system.PairName(q.added);
      Log(LogLevel::kDebug, "request " + std::to_string(m.request_id) + " attempt " +
                                std::to_string(m.attempt) + " (" + what +
                                "): " + ToString(out.result.status) + " after " +
                                std::to_string(out.result.iterations) + " iterations in " +
                                std::to_string(out.result.solve_time_s) + " s" +
                                (out.result.message.empty() ? "" : " — " + out.result.message));
    }
  }

  const WorkerOptions& options_;
  WorkerChannel* channel_;
  const std::atomic<bool>* stop_;
  std::string id_;
  transport::WorkerStatusMessage status_;
  std::map<PlanKey, std::unique_ptr<PlanContext>> plans_;
  std::deque<Queued> queue_;
  WorkAdmission admission_;
  bool took_since_trim_ = false;
  std::chrono::steady_clock::time_point last_trim_;
  std::map<PlanKey, std::string> rejected_plans_;  // why each plan's scenario was refused
  static constexpr size_t kMaxRejectedPlans = 64;
  static constexpr size_t kMaxLoadedPlans = 32;
  static constexpr std::chrono::seconds kScenarioWait{30};
};

}  // namespace

std::string DefaultWorkerId(const WorkerOptions& options) {
  std::string id = transport::ToString(options.role);
  if (!options.robot.empty()) id += "-" + options.robot;
  return id + "-" + HostName() + "-" + std::to_string(getpid());
}

int RunWorkerLoop(const WorkerOptions& options, WorkerChannel* channel,
                  const std::atomic<bool>* stop) {
  Worker w(options, channel, stop);
  return w.Run();
}

int RunWorker(const WorkerOptions& options, const std::atomic<bool>* stop) {
  try {
    const std::string id = WorkerIdOf(options);
    DdsWorkerChannel channel(options.domain,
                             [&options, id](const std::string& s) { EmitLogLine(options, id, s); });
    return RunWorkerLoop(options, &channel, stop);
  } catch (const transport::TransportError& e) {
    std::fprintf(stderr, "[%s] DDS error: %s\n", transport::ToString(options.role), e.what());
    return 3;
  }
}

}  // namespace mcsp

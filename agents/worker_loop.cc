#include "agents/worker_loop.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <deque>
#include <map>
#include <memory>
#include <random>

#include "agents/scenario_message_load.h"
#include "core/error.h"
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

// One plan's problem as this worker sees it.
struct PlanContext {
  std::unique_ptr<LoadedScenario> loaded;
  std::unique_ptr<InverseStanceSolver> solver;
};

class Worker {
 public:
  Worker(const WorkerOptions& options, const std::atomic<bool>* stop)
      : options_(options),
        stop_(stop),
        id_(options.worker_id.empty() ? DefaultWorkerId(options) : options.worker_id),
        participant_(options.domain, transport::FleetEndpoints::Worker()) {
    participant_.SetRejectHandler([this](const std::string& s) { Log(s); });
    status_.worker_id = id_;
    status_.role = options.role;
    status_.robot = options.robot;
    status_.capacity = 1;
    status_.incarnation = NewIncarnation();
    status_.host = HostName();
    status_.pid = static_cast<int32_t>(getpid());
  }

  int Run() {
    participant_.Write(status_);
    Log("ready (incarnation " + std::to_string(status_.incarnation) + ")");
    while (!stop_->load()) {
      participant_.Wait(queue_.empty() ? 0.2 : 0.0);
      ReadScenarios();
      ReadRequests();
      SolveNext();
    }
    Log("stopping");
    participant_.DisposeStatus(id_);
    participant_.Flush(1.0);
    return 0;
  }

 private:
  void Log(const std::string& s) const {
    std::fprintf(stderr, "[%s %s] %s\n", transport::ToString(options_.role), id_.c_str(),
                 s.c_str());
  }

  void ReadScenarios() {
    for (auto& r : participant_.TakeScenarios()) {
      const std::string& plan_id = r.value.plan_id;
      if (r.state != InstanceState::kAlive) {
        rejected_plans_.erase(plan_id);
        if (plans_.erase(plan_id) > 0) Log("plan " + plan_id + " ended");
        DropQueued([&](const SolveRequestMessage& m) { return m.plan_id == plan_id; });
        continue;
      }
      if (!r.valid_data || plans_.count(plan_id) > 0) continue;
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
            Log("plan " + plan_id + " has no robot " + options_.robot + "; overflow only");
        }
        ctx->solver = std::make_unique<InverseStanceSolver>(
            system, SolverOptionsFor(ctx->loaded->scenario.options));
        plans_[plan_id] = std::move(ctx);
        Log("plan " + plan_id + " loaded: " + r.value.source);
      } catch (const InputError& e) {
        Log("plan " + plan_id + " rejected: " + e.what());
        // Its requests are answered as rejected rather than left to wait for a scenario
        // that will never load; the memory of it is bounded like everything a peer can grow.
        if (rejected_plans_.size() >= kMaxRejectedPlans)
          rejected_plans_.erase(rejected_plans_.begin());
        rejected_plans_[plan_id] = e.what();
      }
    }
  }

  template <class Pred>
  void DropQueued(Pred pred) {
    for (auto it = queue_.begin(); it != queue_.end();) {
      if (pred(*it)) {
        arrived_.erase({it->plan_id, it->request_id});
        it = queue_.erase(it);
      } else {
        ++it;
      }
    }
  }

  void ReadRequests() {
    for (auto& r : participant_.TakeRequests()) {
      SolveRequestMessage& m = r.value;
      const auto same = [&](const SolveRequestMessage& q) {
        return q.plan_id == m.plan_id && q.request_id == m.request_id;
      };
      if (r.state != InstanceState::kAlive || !r.valid_data) {
        // The coordinator has its answer (or is gone): forget the request and our result.
        DropQueued(same);
        if (r.state == InstanceState::kDisposed)
          participant_.UnregisterResult(m.plan_id, m.request_id);
        continue;
      }
      if (m.worker_id != id_) {
        DropQueued(same);  // reassigned to another worker
        continue;
      }
      DropQueued(same);  // a new attempt replaces the old one
      arrived_[{m.plan_id, m.request_id}] = std::chrono::steady_clock::now();
      queue_.push_back(std::move(m));
    }
  }

  void SolveNext() {
    // Requests wait for their plan's scenario, which may arrive after them, but not forever:
    // a request for a plan nobody publishes is dropped.
    const auto now = std::chrono::steady_clock::now();
    for (auto it = queue_.begin(); it != queue_.end();) {
      const auto key = std::make_pair(it->plan_id, it->request_id);
      if (plans_.count(it->plan_id) == 0 && now - arrived_[key] > kScenarioWait) {
        Log("dropped request " + std::to_string(it->request_id) + ": no scenario for plan " +
            it->plan_id);
        arrived_.erase(key);
        it = queue_.erase(it);
      } else {
        ++it;
      }
    }
    for (auto it = queue_.begin(); it != queue_.end();) {
      const auto refused = rejected_plans_.find(it->plan_id);
      if (refused == rejected_plans_.end() || plans_.count(it->plan_id) > 0) {
        ++it;
        continue;
      }
      arrived_.erase({it->plan_id, it->request_id});
      Reject(*it, "the plan's scenario was refused: " + refused->second);
      it = queue_.erase(it);
    }
    for (auto it = queue_.begin(); it != queue_.end(); ++it) {
      auto plan = plans_.find(it->plan_id);
      if (plan == plans_.end()) continue;
      arrived_.erase({it->plan_id, it->request_id});
      SolveRequestMessage m = std::move(*it);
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
    Log("rejected request " + std::to_string(m.request_id) + " of plan " + m.plan_id + ": " + why);
    transport::SolveResultMessage out = AnswerTo(m);
    out.result.status = InverseStanceStatus::kRejected;
    out.result.message = why;
    participant_.Write(out);
  }

  void Solve(const SolveRequestMessage& m, PlanContext& ctx) {
    const RobotSystem& system = ctx.loaded->scenario.system;
    const transport::ShapeCheck shape = transport::CheckQueryShape(system, m.query);
    if (!shape.fits()) {
      Reject(m, shape.message);
      return;
    }
    status_.in_flight = 1;
    participant_.Write(status_);
    transport::SolveResultMessage out = AnswerTo(m);
    try {
      out.result = ctx.solver->Solve(m.query);
    } catch (const InputError& e) {
      out.result = InverseStanceResult{};
      out.result.status = InverseStanceStatus::kRejected;
      out.result.message = std::string("malformed query: ") + e.what();
      Log("request " + std::to_string(m.request_id) + ": " + out.result.message);
    }
    participant_.Write(out);
    ++status_.solved;
    status_.in_flight = 0;
    participant_.Write(status_);
    if (options_.verbose) {
      const InverseStanceQuery& q = m.query;
      std::string what = q.type == QueryType::kType1 ? "type 1"
                         : q.type == QueryType::kType2
                             ? "type 2 remove " + system.PairName(q.removed)
                             : "type 3 add " + system.PairName(q.added);
      Log("request " + std::to_string(m.request_id) + " attempt " + std::to_string(m.attempt) +
          " (" + what + "): " + ToString(out.result.status) + " after " +
          std::to_string(out.result.iterations) + " iterations in " +
          std::to_string(out.result.solve_time_s) + " s" +
          (out.result.message.empty() ? "" : " — " + out.result.message));
    }
  }

  const WorkerOptions& options_;
  const std::atomic<bool>* stop_;
  std::string id_;
  transport::FleetParticipant participant_;
  transport::WorkerStatusMessage status_;
  std::map<std::string, std::unique_ptr<PlanContext>> plans_;
  std::deque<SolveRequestMessage> queue_;
  std::map<std::pair<std::string, uint64_t>, std::chrono::steady_clock::time_point> arrived_;
  std::map<std::string, std::string> rejected_plans_;  // plan id -> why its scenario was refused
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

int RunWorker(const WorkerOptions& options, const std::atomic<bool>* stop) {
  try {
    Worker w(options, stop);
    return w.Run();
  } catch (const transport::TransportError& e) {
    std::fprintf(stderr, "[%s] DDS error: %s\n", transport::ToString(options.role), e.what());
    return 3;
  }
}

}  // namespace mcsp

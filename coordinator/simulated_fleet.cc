#include "coordinator/simulated_fleet.h"

#include <algorithm>
#include <chrono>
#include <limits>

#include "coordinator/plan_motion.h"
#include "coordinator/query_fingerprint.h"

namespace mcsp {
namespace {

using Clock = FleetChannel::Clock;

Clock::duration Duration(double seconds) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

}  // namespace

SolveRecord::SolveRecord(const RobotSystem& system, const SolverOptions& options)
    : solver_(system, options) {}

const TimedResult& SolveRecord::Solve(const InverseStanceQuery& query) {
  std::string fp = QueryFingerprint(query);
  auto it = entries_.find(fp);
  if (it != entries_.end()) return it->second;
  const auto start = std::chrono::steady_clock::now();
  TimedResult e;
  e.result = solver_.Solve(query);
  e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  total_seconds_ += e.seconds;
  return entries_.emplace(std::move(fp), std::move(e)).first->second;
}

std::vector<InverseStanceResult> RecordedEvaluator::Evaluate(
    const std::vector<InverseStanceQuery>& queries, const EvaluationHints&) {
  std::vector<InverseStanceResult> out;
  out.reserve(queries.size());
  for (const InverseStanceQuery& q : queries) {
    const TimedResult& e = record_->Solve(q);
    busy_seconds_ += e.seconds;
    out.push_back(e.result);
  }
  return out;
}

std::vector<SimulatedWorker> LocalFleetWorkers(const RobotSystem& system, int solvers) {
  std::vector<SimulatedWorker> out;
  for (const RobotModel& r : system.robots()) {
    if (r.kind() == RobotKind::kFreeBase || r.kind() == RobotKind::kFixedBase)
      out.push_back({"agent-" + r.name(), transport::WorkerRole::kAgent, r.name()});
  }
  for (int i = 1; i <= solvers; ++i)
    out.push_back({"solver-" + std::to_string(i), transport::WorkerRole::kSolver, ""});
  return out;
}

SimulatedFleetChannel::SimulatedFleetChannel(std::vector<SimulatedWorker> workers,
                                             SolveOracle* record, double latency_s)
    : record_(record), latency_s_(std::max(0.0, latency_s)) {
  start_ = Clock::now();
  for (size_t i = 0; i < workers.size(); ++i) {
    Worker w;
    w.spec = std::move(workers[i]);
    // A distinct participant per worker: the scheduler takes results only from the one it sent
    // the request to.
    w.key.bytes[0] = static_cast<uint8_t>(1 + i % 255);
    w.key.bytes[1] = static_cast<uint8_t>(i / 255);
    workers_.push_back(std::move(w));
  }
}

double SimulatedFleetChannel::elapsed_s() const { return now_s_; }

FleetChannel::Clock::time_point SimulatedFleetChannel::Now() { return start_ + Duration(now_s_); }

std::vector<double> SimulatedFleetChannel::busy_seconds() const {
  std::vector<double> out;
  for (const Worker& w : workers_) out.push_back(w.busy_s);
  return out;
}

void SimulatedFleetChannel::Send(const transport::SolveRequestMessage& request) {
  for (Worker& w : workers_) {
    if (w.spec.id != request.worker_id) continue;
    w.queue.push_back(Job{request, t() + latency_s_});
    Run(t());
    return;
  }
}

void SimulatedFleetChannel::Withdraw(const std::string& plan_id, uint64_t request_id) {
  // A request not yet started is dropped; one being solved is finished (as a worker does).
  for (Worker& w : workers_) {
    w.queue.erase(std::remove_if(w.queue.begin(), w.queue.end(),
                                 [&](const Job& j) {
                                   return j.request.plan_id == plan_id &&
                                          j.request.request_id == request_id;
                                 }),
                  w.queue.end());
  }
}

std::vector<transport::Received<transport::SolveResultMessage>>
SimulatedFleetChannel::TakeResults() {
  std::vector<transport::Received<transport::SolveResultMessage>> out;
  const double now = t();
  // In order of arrival: two results arriving together keep the order they were finished in.
  std::stable_sort(deliveries_.begin(), deliveries_.end(),
                   [](const Delivery& a, const Delivery& b) { return a.at < b.at; });
  auto it = deliveries_.begin();
  for (; it != deliveries_.end() && it->at <= now; ++it) out.push_back(std::move(it->result));
  deliveries_.erase(deliveries_.begin(), it);
  return out;
}

std::vector<transport::Received<transport::WorkerStatusMessage>>
SimulatedFleetChannel::TakeStatuses() {
  std::vector<transport::Received<transport::WorkerStatusMessage>> out;
  if (statuses_taken_) return out;
  statuses_taken_ = true;
  for (const Worker& w : workers_) {
    transport::Received<transport::WorkerStatusMessage> s;
    s.value.worker_id = w.spec.id;
    s.value.role = w.spec.role;
    s.value.robot = w.spec.robot;
    s.value.capacity = 1;
    s.value.incarnation = 1;
    s.value.host = "simulated";
    s.publisher = w.key;
    out.push_back(std::move(s));
  }
  return out;
}

void SimulatedFleetChannel::Run(double until) {
  for (bool progressed = true; progressed;) {
    progressed = false;
    for (Worker& w : workers_) {
      if (w.busy && w.free_at <= until) {
        Delivery d;
        d.at = w.free_at + latency_s_;
        d.result.value.plan_id = w.current.request.plan_id;
        d.result.value.request_id = w.current.request.request_id;
        d.result.value.attempt = w.current.request.attempt;
        d.result.value.worker_id = w.spec.id;
        d.result.value.incarnation = 1;
        d.result.value.result = w.answer->result;
        d.result.publisher = w.key;
        deliveries_.push_back(std::move(d));
        w.busy = false;
        progressed = true;
      }
      if (!w.busy && !w.queue.empty()) {
        const double begin = std::max(w.free_at, w.queue.front().arrives);
        if (begin > until) continue;
        w.current = std::move(w.queue.front());
        w.queue.pop_front();
        w.answer = &record_->Solve(w.current.request.query);
        w.busy = true;
        w.free_at = begin + w.answer->seconds;
        w.busy_s += w.answer->seconds;
        progressed = true;
      }
    }
  }
}

double SimulatedFleetChannel::NextEvent() const {
  double next = std::numeric_limits<double>::infinity();
  for (const Worker& w : workers_) {
    if (w.busy) {
      next = std::min(next, w.free_at);
    } else if (!w.queue.empty()) {
      next = std::min(next, std::max(w.free_at, w.queue.front().arrives));
    }
  }
  for (const Delivery& d : deliveries_) next = std::min(next, d.at);
  return next;
}

void SimulatedFleetChannel::Wait(double timeout_s) {
  const double target = t() + std::max(0.0, timeout_s);
  for (;;) {
    for (const Delivery& d : deliveries_) {
      if (d.at <= t()) return;  // traffic: the scheduler reads it now
    }
    const double next = NextEvent();
    if (!(next <= target)) {
      now_s_ = target;
      Run(target);
      return;
    }
    now_s_ = std::max(now_s_, next);
    Run(now_s_);
  }
}

namespace {

// The scheduler over the channel's workers, as the simulation runs it.
std::unique_ptr<DdsEvaluator> SimulatedScheduler(SimulatedFleetChannel* channel, int workers,
                                                 const RobotSystem& system,
                                                 const SimulationOptions& simulation) {
  DdsEvaluatorOptions options = simulation.scheduler;
  options.plan_id = "simulated";
  options.stop = nullptr;
  options.log = nullptr;
  options.accepted_workers.clear();
  // Simulated workers neither fail nor stall: no request is ever reassigned.
  options.request_timeout_s = 1e9;
  auto evaluator = std::make_unique<DdsEvaluator>(channel, system, options);
  if (!evaluator->WaitForWorkers(workers, 1.0))
    throw std::logic_error("simulated fleet: the scheduler did not see its workers");
  return evaluator;
}

}  // namespace

SimulationOutcome SimulatePlan(PlannerKind kind, const Scenario& scenario,
                               const SolverOptions& solver_options,
                               std::vector<SimulatedWorker> workers, SolveOracle* record,
                               const SimulationOptions& simulation, const PlannerRunOptions& run) {
  const int count = static_cast<int>(workers.size());
  SimulatedFleetChannel channel(std::move(workers), record, simulation.latency_s);
  const std::unique_ptr<DdsEvaluator> evaluator =
      SimulatedScheduler(&channel, count, scenario.system, simulation);
  const double begin = channel.elapsed_s();
  SimulationOutcome out;
  out.plan = RunStancePlanner(kind, scenario, evaluator.get(), solver_options, run);
  out.wall_s = channel.elapsed_s() - begin;
  out.busy_s = channel.busy_seconds();
  out.fleet = evaluator->stats();
  return out;
}

MotionSimulationOutcome SimulateMotion(const Scenario& scenario, const Plan& plan,
                                       const MotionOptions& motion,
                                       std::vector<SimulatedWorker> workers, SolveOracle* record,
                                       const SimulationOptions& simulation) {
  const int count = static_cast<int>(workers.size());
  SimulatedFleetChannel channel(std::move(workers), record, simulation.latency_s);
  const std::unique_ptr<DdsEvaluator> evaluator =
      SimulatedScheduler(&channel, count, scenario.system, simulation);
  const double begin = channel.elapsed_s();
  MotionSimulationOutcome out;
  out.motion = SolvePlanMotion(scenario.system, plan, evaluator.get(), motion);
  out.wall_s = channel.elapsed_s() - begin;
  return out;
}

}  // namespace mcsp

// A fleet on a virtual clock: the scheduler (DdsEvaluator) runs unchanged over a channel whose
// workers answer each request after the time its solve takes, so that the wall time of a plan
// on 1 to 64 workers can be predicted on a machine with two cores (issue 19). The answers are
// real: a SolveRecord solves each distinct query once in this process and keeps its result and
// its solve time (tests give a SolveOracle with chosen times), so a sweep over worker counts solves
// each query once, and every count plans with the same results as the fleet would (results depend
// on the query alone).
//
// What it models: every worker solves one request at a time (capacity 1, as mcsp-agent and
// mcsp-solver do), a request reaches its worker and a result the coordinator `latency_s` after
// being sent; a solve takes the time it took here. What it leaves out: the coordinator's own
// work between expansions (milliseconds) and DDS start-up.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "coordinator/dds_evaluator.h"
#include "coordinator/evaluator.h"
#include "coordinator/fleet_channel.h"
#include "coordinator/stance_planner.h"
#include "core/scenario.h"
#include "solver/inverse_stance_solver.h"

namespace mcsp {

// What a simulated worker's solve gives, and how long it takes.
struct TimedResult {
  InverseStanceResult result;
  double seconds = 0.0;
};
class SolveOracle {
 public:
  virtual ~SolveOracle() = default;
  // The same answer for the same query, every time it is asked; the reference stays valid as
  // long as the oracle does (a worker keeps it while it "solves").
  virtual const TimedResult& Solve(const InverseStanceQuery& query) = 0;
};

// Each distinct query solved once here, by fingerprint (coordinator/query_fingerprint.h), with
// the solve's wall time on this machine (screened queries: their screen's).
class SolveRecord : public SolveOracle {
 public:
  SolveRecord(const RobotSystem& system, const SolverOptions& options);
  const TimedResult& Solve(const InverseStanceQuery& query) override;
  int solved() const { return static_cast<int>(entries_.size()); }
  double total_seconds() const { return total_seconds_; }

 private:
  InverseStanceSolver solver_;
  std::map<std::string, TimedResult> entries_;
  double total_seconds_ = 0.0;
};

// The in-process search through the record: what --in-process plans, and the sum of the solve
// times it waits for (its wall time on one core, start-up aside).
class RecordedEvaluator : public Evaluator {
 public:
  explicit RecordedEvaluator(SolveOracle* record) : record_(record) {}
  using Evaluator::Evaluate;
  std::vector<InverseStanceResult> Evaluate(const std::vector<InverseStanceQuery>& queries,
                                            const EvaluationHints& hints) override;
  double busy_seconds() const { return busy_seconds_; }

 private:
  SolveOracle* record_;
  double busy_seconds_ = 0.0;
};

struct SimulatedWorker {
  std::string id;
  transport::WorkerRole role = transport::WorkerRole::kSolver;
  std::string robot;  // an agent's
};

// The workers mcsp-plan --workers N starts for a scenario: one agent per free-base or
// fixed-base robot, then N joint solver workers.
std::vector<SimulatedWorker> LocalFleetWorkers(const RobotSystem& system, int solvers);

class SimulatedFleetChannel : public FleetChannel {
 public:
  SimulatedFleetChannel(std::vector<SimulatedWorker> workers, SolveOracle* record,
                        double latency_s);
  void Send(const transport::SolveRequestMessage& request) override;
  void Withdraw(const std::string& plan_id, uint64_t request_id) override;
  std::vector<transport::Received<transport::SolveResultMessage>> TakeResults() override;
  std::vector<transport::Received<transport::WorkerStatusMessage>> TakeStatuses() override;
  bool PeerReadsRequests(const transport::PeerKey&) override { return true; }
  // Advances the virtual clock to the next result's arrival, or by timeout_s if none comes
  // sooner, running the workers' solves on the way.
  void Wait(double timeout_s) override;
  Clock::time_point Now() override;

  double elapsed_s() const;
  // Per worker, the virtual seconds spent solving.
  std::vector<double> busy_seconds() const;

 private:
  struct Job {
    transport::SolveRequestMessage request;
    double arrives = 0.0;  // virtual seconds since start
  };
  struct Worker {
    SimulatedWorker spec;
    transport::PeerKey key;
    std::deque<Job> queue;
    bool busy = false;
    Job current;
    const TimedResult* answer = nullptr;  // the current job's, looked up when it started
    double free_at = 0.0;                 // when the current solve ends, or ended
    double busy_s = 0.0;
  };
  struct Delivery {
    double at = 0.0;
    transport::Received<transport::SolveResultMessage> result;
  };
  double t() const { return now_s_; }
  void Run(double until);  // workers' starts and completions up to `until`
  double NextEvent() const;

  std::vector<Worker> workers_;
  SolveOracle* record_;
  double latency_s_;
  Clock::time_point start_;
  // Virtual seconds since start_, kept as a number: a clock's ticks would round an event's
  // time down, and the event would never be reached.
  double now_s_ = 0.0;
  bool statuses_taken_ = false;
  std::vector<Delivery> deliveries_;  // results on their way
};

struct SimulationOutcome {
  Plan plan;
  double wall_s = 0.0;  // virtual seconds from the start solve to the plan
  std::vector<double> busy_s;
  FleetStatistics fleet;
};

struct SimulationOptions {
  double latency_s = 0.0;  // one way, requests and results
  // The scheduler's options (look-ahead, cache); its plan id, timeouts and log are the
  // simulation's own.
  DdsEvaluatorOptions scheduler;
};

// The quasi-static motion of a plan (coordinator/plan_motion.h) through the scheduler over
// simulated workers: its virtual wall time, and the motion (the same for any worker count).
struct MotionSimulationOutcome {
  std::vector<TransitionMotion> motion;
  double wall_s = 0.0;
};
MotionSimulationOutcome SimulateMotion(const Scenario& scenario, const Plan& plan,
                                       const MotionOptions& motion,
                                       std::vector<SimulatedWorker> workers, SolveOracle* record,
                                       const SimulationOptions& simulation);

// Plans the scenario through the scheduler over simulated workers.
SimulationOutcome SimulatePlan(PlannerKind kind, const Scenario& scenario,
                               const SolverOptions& solver_options,
                               std::vector<SimulatedWorker> workers, SolveOracle* record,
                               const SimulationOptions& simulation, const PlannerRunOptions& run);

}  // namespace mcsp

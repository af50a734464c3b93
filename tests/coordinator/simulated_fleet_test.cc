// The simulated fleet (coordinator/simulated_fleet.h): workers on a virtual clock that answer
// after their solves' times, with latency each way; and the scheduler over it planning
// biped_flat with real solves, the same plan as in-process for every worker count.
#include "coordinator/simulated_fleet.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "io/scenario_loader.h"

namespace mcsp {
namespace {

using transport::SolveRequestMessage;
using transport::WorkerRole;

// Solves that take as long as the query's warm start says: its first coordinate, in seconds.
class ChosenTimes : public SolveOracle {
 public:
  const TimedResult& Solve(const InverseStanceQuery& q) override {
    const double seconds = q.warm_start.at(0)[0];
    TimedResult& t = answers_[seconds];
    t.seconds = seconds;
    t.result.status = InverseStanceStatus::kSolved;
    return t;
  }

 private:
  std::map<double, TimedResult> answers_;
};

SolveRequestMessage Request(uint64_t id, const std::string& worker, double seconds) {
  SolveRequestMessage m;
  m.plan_id = "p";
  m.request_id = id;
  m.worker_id = worker;
  m.query.warm_start = {Eigen::VectorXd::Constant(1, seconds)};
  return m;
}

// Waits until results come and returns (virtual time, request id) of each.
std::vector<std::pair<double, uint64_t>> Collect(SimulatedFleetChannel* c, size_t count) {
  std::vector<std::pair<double, uint64_t>> out;
  for (int guard = 0; out.size() < count && guard < 10000; ++guard) {
    for (const auto& r : c->TakeResults()) out.push_back({c->elapsed_s(), r.value.request_id});
    if (out.size() < count) c->Wait(10.0);
  }
  return out;
}

TEST(SimulatedFleetChannel, EachWorkerSolvesOneRequestAtATime) {
  ChosenTimes times;
  SimulatedFleetChannel c({{"a", WorkerRole::kSolver, ""}, {"b", WorkerRole::kSolver, ""}}, &times,
                          0.0);
  EXPECT_EQ(c.TakeStatuses().size(), 2u);
  EXPECT_TRUE(c.TakeStatuses().empty());  // announced once
  c.Send(Request(1, "a", 1.0));
  c.Send(Request(2, "a", 2.0));  // waits for a's first
  c.Send(Request(3, "b", 0.5));
  const auto got = Collect(&c, 3);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0], (std::pair<double, uint64_t>{0.5, 3}));
  EXPECT_EQ(got[1], (std::pair<double, uint64_t>{1.0, 1}));
  EXPECT_EQ(got[2], (std::pair<double, uint64_t>{3.0, 2}));
  EXPECT_EQ(c.busy_seconds(), (std::vector<double>{3.0, 0.5}));
}

TEST(SimulatedFleetChannel, LatencyDelaysRequestsAndResultsAndWithdrawnOnesAreDropped) {
  ChosenTimes times;
  SimulatedFleetChannel c({{"a", WorkerRole::kSolver, ""}}, &times, 0.25);
  c.TakeStatuses();
  c.Send(Request(1, "a", 1.0));
  c.Send(Request(2, "a", 4.0));
  c.Withdraw("p", 2);  // not started: never solved
  c.Send(Request(3, "a", 2.0));
  const auto got = Collect(&c, 2);
  ASSERT_EQ(got.size(), 2u);
  // Arrives at 0.25, done at 1.25, back at 1.5; the next starts at 1.25, back at 3.5.
  EXPECT_NEAR(got[0].first, 1.5, 1e-6);
  EXPECT_EQ(got[0].second, 1u);
  EXPECT_NEAR(got[1].first, 3.5, 1e-6);
  EXPECT_EQ(got[1].second, 3u);
  c.Wait(100.0);
  EXPECT_TRUE(c.TakeResults().empty());
}

TEST(SimulatedFleetChannel, AWaitWithNothingComingMovesTheClockByItsTimeout) {
  ChosenTimes times;
  SimulatedFleetChannel c({{"a", WorkerRole::kSolver, ""}}, &times, 0.0);
  c.Wait(0.1);
  c.Wait(0.1);
  EXPECT_NEAR(c.elapsed_s(), 0.2, 1e-9);
}

TEST(SimulatePlan, EveryWorkerCountPlansWhatTheInProcessSearchPlans) {
  const Scenario sc =
      LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/biped_flat.pbtxt").scenario;
  const SolverOptions options = SolverOptionsFor(sc.options);
  SolveRecord record(sc.system, options);
  RecordedEvaluator serial(&record);
  const Plan base = RunStancePlanner(PlannerKind::kContinuous, sc, &serial, options, {});
  ASSERT_EQ(base.status, PlanStatus::kSolved);
  const double t1 = serial.busy_seconds();
  EXPECT_GT(t1, 0.0);
  for (int solvers : {1, 2, 4, 8}) {
    SimulationOptions sim;
    sim.scheduler.queued_look_ahead = solvers == 8 ? 4 : 0;  // and with look-ahead down the queue
    const SimulationOutcome out =
        SimulatePlan(PlannerKind::kContinuous, sc, options, LocalFleetWorkers(sc.system, solvers),
                     &record, sim, {});
    ASSERT_EQ(out.plan.steps.size(), base.steps.size()) << solvers;
    for (size_t i = 0; i < base.steps.size(); ++i) {
      EXPECT_EQ(out.plan.steps[i].change, base.steps[i].change);
      EXPECT_EQ(out.plan.steps[i].q, base.steps[i].q);
    }
    // Never slower than one core, never faster than all of them at once.
    EXPECT_LE(out.wall_s, t1 * (1 + 1e-9)) << solvers;
    EXPECT_GE(out.wall_s, t1 / (1 + solvers) * (1 - 1e-9)) << solvers;
    double busy = 0.0;
    for (double b : out.busy_s) busy += b;
    EXPECT_GE(busy, t1 * (1 - 1e-9));  // every solve the search waited for, and look-ahead
  }
  EXPECT_EQ(LocalFleetWorkers(sc.system, 2).size(), 3u);  // the humanoid's agent and two solvers
}

}  // namespace
}  // namespace mcsp

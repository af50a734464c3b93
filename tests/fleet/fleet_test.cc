// The DDS fleet as separate processes on loopback, each test with its own Discovery/Tag: the
// plan through the fleet equals the in-process plan bit for bit (1 agent alone, with 1 and 2
// joint solver workers, on biped_flat and biped_terrain); a worker killed, stopped or restarted
// mid-plan; a rogue participant publishing malformed samples; two plans sharing one pool; and
// mcsp-plan leaving no process behind when it is interrupted or killed.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <thread>

#include "io/plan_io.h"
#include "io/scenario_loader.h"
#include "tests/fleet/fleet_harness.h"
#include "transport/fleet_participant.h"

namespace mcsp::testing {
namespace {

using transport::FleetEndpoints;
using transport::FleetParticipant;

class FleetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    UseLoopbackProfile();
    tag_ = UniqueTag(::testing::UnitTest::GetInstance()->current_test_info()->name());
    dir_ = MakeTempDir();
  }

  Child Start(const std::string& exe, std::vector<std::string> args, const std::string& name) {
    args.insert(args.end(), {"--tag", tag_});
    return Child(BinDir() + "/" + exe, args, dir_ + "/" + name + ".log");
  }
  Child StartAgent(const std::string& robot) {
    return Start("mcsp-agent", {"--robot", robot, "--id", "agent-" + robot}, "agent-" + robot);
  }
  Child StartSolver(const std::string& id) { return Start("mcsp-solver", {"--id", id}, id); }
  Child StartCoordinator(const std::string& scenario, const std::string& name, int workers,
                         std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {scenario,
                                     "--quiet",
                                     "--out",
                                     dir_ + "/" + name + ".pb",
                                     "--expect-workers",
                                     std::to_string(workers),
                                     "--plan-id",
                                     name,
                                     "--stats",
                                     dir_ + "/" + name + ".stats.pbtxt"};
    args.insert(args.end(), extra.begin(), extra.end());
    return Start("mcsp-coordinator", args, name);
  }
  Plan ReadPlan(const std::string& name, const Scenario& sc) {
    return ReadPlanFile(dir_ + "/" + name + ".pb", sc);
  }
  // The scheduler's counters of a coordinator's run (its --stats file).
  FleetStatistics ReadFleetStatistics(const std::string& name) {
    const Plan stats = ReadRunStatistics(dir_ + "/" + name + ".stats.pbtxt");
    EXPECT_TRUE(stats.stats.fleet.has_value()) << "a fleet run's statistics without the fleet's";
    return stats.stats.fleet.value_or(FleetStatistics{});
  }
  // An observer on this test's tag: reads worker status and plan progress.
  std::unique_ptr<FleetParticipant> Observer() {
    FleetEndpoints e;
    e.read_status = e.read_progress = true;
    transport::DomainOptions d;
    d.tag = tag_;
    return std::make_unique<FleetParticipant>(d, e);
  }

  std::string tag_, dir_;
};

Scenario Load(const std::string& name) { return LoadScenarioFile(ScenarioPath(name)).scenario; }

// mcsp-plan's own fleet: one agent with 0, 1 and 2 joint solver workers.
TEST_F(FleetTest, LocalFleetPlanEqualsInProcessBipedFlat) {
  const Scenario sc = Load("biped_flat.pbtxt");
  const Plan reference = PlanInProcess(sc);
  ASSERT_EQ(reference.status, PlanStatus::kSolved);
  for (int workers : {0, 1, 2}) {
    const std::string out = dir_ + "/fleet" + std::to_string(workers) + ".pb";
    Child plan = Start("mcsp-plan",
                       {ScenarioPath("biped_flat.pbtxt"), "--quiet", "--workers",
                        std::to_string(workers), "--out", out},
                       "plan" + std::to_string(workers));
    ASSERT_EQ(plan.Wait(120), 0) << plan.Output();
    EXPECT_EQ(PlanDifference(reference, ReadPlanFile(out, sc)), "") << workers << " workers\n"
                                                                    << plan.Output();
    EXPECT_TRUE(ProcessesWith(tag_).empty()) << "a fleet process outlived mcsp-plan";
  }
}

TEST_F(FleetTest, LocalFleetPlanEqualsInProcessBipedTerrain) {
  const Scenario sc = Load("biped_terrain.pbtxt");
  const Plan reference = PlanInProcess(sc);
  ASSERT_EQ(reference.status, PlanStatus::kSolved);
  const std::string out = dir_ + "/terrain.pb";
  Child plan = Start(
      "mcsp-plan", {ScenarioPath("biped_terrain.pbtxt"), "--quiet", "--workers", "1", "--out", out},
      "plan");
  ASSERT_EQ(plan.Wait(600), 0) << plan.Output();
  EXPECT_EQ(PlanDifference(reference, ReadPlanFile(out, sc)), "") << plan.Output();
}

// Waits until worker `id` reports a solve in flight after the plan has expanded twice.
bool WaitUntilBusy(FleetParticipant* observer, const std::string& id, double timeout_s) {
  int expansions = 0;
  bool busy = false;
  return WaitFor(
      [&] {
        for (auto& p : observer->TakeProgress())
          expansions = std::max(expansions, p.value.expansions);
        for (auto& s : observer->TakeStatuses())
          if (s.valid_data && s.value.worker_id == id) busy = s.value.in_flight > 0;
        return expansions >= 2 && busy;
      },
      timeout_s);
}

// mcsp-fleet lists the pool of its tag: both workers with their roles, robot and pid, once
// the observer has seen them announce themselves; with --tag of an empty pool, none (exit 1).
TEST_F(FleetTest, McspFleetListsTheWorkersOfItsTag) {
  auto observer = Observer();
  Child agent = StartAgent("hrp2");
  Child solver = StartSolver("solver-1");
  std::set<std::string> seen;
  ASSERT_TRUE(WaitFor(
      [&] {
        for (auto& s : observer->TakeStatuses())
          if (s.valid_data) seen.insert(s.value.worker_id);
        return seen.count("agent-hrp2") && seen.count("solver-1");
      },
      30));
  Child list = Start("mcsp-fleet", {"--wait", "2"}, "fleet-list");
  ASSERT_EQ(list.Wait(30), 0) << list.Output();
  const std::string out = list.Output();
  EXPECT_NE(out.find("agent-hrp2  agent   hrp2"), std::string::npos) << out;
  EXPECT_NE(out.find("solver-1    solver  -"), std::string::npos) << out;
  EXPECT_NE(out.find(" " + std::to_string(solver.pid()) + " "), std::string::npos) << out;
  EXPECT_NE(out.find("2 workers, 0 plans"), std::string::npos) << out;
  Child empty(BinDir() + "/mcsp-fleet", {"--tag", tag_ + "-empty", "--wait", "1"},
              dir_ + "/fleet-empty.log");
  EXPECT_EQ(empty.Wait(30), 1) << empty.Output();
  EXPECT_NE(empty.Output().find("no workers"), std::string::npos) << empty.Output();
  Child bad(BinDir() + "/mcsp-fleet", {"--domain", "999"}, dir_ + "/fleet-bad.log");
  EXPECT_EQ(bad.Wait(30), 2) << bad.Output();
}

TEST_F(FleetTest, KilledWorkerMidPlanChangesNothing) {
  const Scenario sc = Load("biped_flat.pbtxt");
  const Plan reference = PlanInProcess(sc);
  auto observer = Observer();
  Child agent = StartAgent("hrp2");
  Child solver = StartSolver("solver-1");
  Child coordinator = StartCoordinator(ScenarioPath("biped_flat.pbtxt"), "killed", 2);
  ASSERT_TRUE(WaitUntilBusy(observer.get(), "solver-1", 60)) << coordinator.Output();
  solver.Signal(SIGKILL);
  ASSERT_EQ(coordinator.Wait(120), 0) << coordinator.Output();
  EXPECT_EQ(PlanDifference(reference, ReadPlan("killed", sc)), "") << coordinator.Output();
  const FleetStatistics fleet = ReadFleetStatistics("killed");
  EXPECT_GE(fleet.reassigned, 1) << coordinator.Output();
  EXPECT_EQ(fleet.timed_out, 0) << "moved for the lost lease, not a deadline\n"
                                << coordinator.Output();
}

TEST_F(FleetTest, StoppedWorkerIsReassignedAfterDeadline) {
  const Scenario sc = Load("biped_flat.pbtxt");
  const Plan reference = PlanInProcess(sc);
  auto observer = Observer();
  Child agent = StartAgent("hrp2");
  Child solver = StartSolver("solver-1");
  Child coordinator =
      StartCoordinator(ScenarioPath("biped_flat.pbtxt"), "stopped", 2, {"--request-timeout", "1"});
  ASSERT_TRUE(WaitUntilBusy(observer.get(), "solver-1", 60)) << coordinator.Output();
  solver.Signal(SIGSTOP);
  const int rc = coordinator.Wait(120);
  solver.Signal(SIGCONT);
  ASSERT_EQ(rc, 0) << coordinator.Output();
  EXPECT_EQ(PlanDifference(reference, ReadPlan("stopped", sc)), "") << coordinator.Output();
  EXPECT_GE(ReadFleetStatistics("stopped").timed_out, 1) << coordinator.Output();
  solver.Signal(SIGTERM);
  EXPECT_GE(solver.Wait(10), 0) << "a resumed worker stops on SIGTERM";
}

TEST_F(FleetTest, RestartedWorkerIsSeenAndUsed) {
  const Scenario sc = Load("biped_flat.pbtxt");
  const Plan reference = PlanInProcess(sc);
  auto observer = Observer();
  // The only worker: the plan can finish only through its new incarnation.
  Child solver = StartSolver("solver-1");
  Child coordinator = StartCoordinator(ScenarioPath("biped_flat.pbtxt"), "restarted", 1);
  ASSERT_TRUE(WaitUntilBusy(observer.get(), "solver-1", 60)) << coordinator.Output();
  solver.Signal(SIGKILL);
  ASSERT_GE(solver.Wait(10), 0);
  Child again = StartSolver("solver-1");
  ASSERT_EQ(coordinator.Wait(120), 0) << coordinator.Output();
  EXPECT_EQ(PlanDifference(reference, ReadPlan("restarted", sc)), "") << coordinator.Output();
  // Its requests in flight at the kill moved to the new incarnation (or, had the lease run
  // out first, off the lost worker).
  EXPECT_GE(ReadFleetStatistics("restarted").reassigned, 1) << coordinator.Output();
}

// A participant that answers every request first, with garbage, and sends workers garbage.
TEST_F(FleetTest, RogueSamplesAreRejectedAndThePlanIsUnchanged) {
  const Scenario sc = Load("biped_flat.pbtxt");
  const Plan reference = PlanInProcess(sc);
  FleetEndpoints e;
  e.read_requests = e.write_results = e.write_requests = e.write_scenario = true;
  transport::DomainOptions d;
  d.tag = tag_;
  FleetParticipant rogue(d, e);
  rogue.SetRejectHandler([](const std::string&) {});
  std::atomic<bool> done{false};
  std::atomic<int> sent{0};
  std::thread rogue_thread([&] {
    bool sent_scenario = false;
    while (!done) {
      rogue.Wait(0.02);
      for (auto& r : rogue.TakeRequests()) {
        // Its own readers also hear its own bad request: skip that.
        if (!r.valid_data || r.value.plan_id != "rogue-target" ||
            r.value.request_id >= 2000000000ULL || r.value.query.warm_start.size() < 2)
          continue;
        transport::SolveResultMessage m;
        m.plan_id = r.value.plan_id;
        m.request_id = r.value.request_id;
        m.worker_id = r.value.worker_id;  // claims to be the assigned worker
        m.result.status = InverseStanceStatus::kSolved;
        m.result.q = r.value.query.warm_start;
        m.result.q.back()[0] = std::numeric_limits<double>::quiet_NaN();
        rogue.Write(m);  // NaN
        m.result.q = r.value.query.warm_start;
        m.result.q.pop_back();
        rogue.Write(m);  // wrong sizes
        m.request_id = r.value.request_id + 1000000000ULL;
        rogue.Write(m);  // never sent
        m.plan_id = "no-such-plan";
        rogue.Write(m);  // unknown plan
        sent += 4;
        // A malformed request to a worker with every request heard, not only the first: the
        // request topic is volatile, so one written before discovery has matched our writer
        // with the worker's reader is lost (a loaded CI machine showed that).
        transport::SolveRequestMessage bad = r.value;
        bad.request_id += 2000000000ULL;
        bad.worker_id = "solver-1";
        bad.query.warm_start.pop_back();
        rogue.Write(bad);  // wrong sizes, to a worker
        if (!sent_scenario) {
          sent_scenario = true;
          transport::ScenarioMessage broken;
          broken.plan_id = "rogue-plan";
          broken.source = "rogue.pbtxt";
          broken.text = "name: \"x\" robot { name: ";
          rogue.Write(broken);  // a scenario that does not parse
        }
      }
    }
  });
  Child agent = StartAgent("hrp2");
  Child solver = StartSolver("solver-1");
  Child coordinator = StartCoordinator(ScenarioPath("biped_flat.pbtxt"), "rogue-target", 2);
  const int rc = coordinator.Wait(120);
  done = true;
  rogue_thread.join();
  ASSERT_EQ(rc, 0) << coordinator.Output();
  EXPECT_EQ(PlanDifference(reference, ReadPlan("rogue-target", sc)), "") << coordinator.Output();
  EXPECT_GT(sent.load(), 0);
  const std::string log = coordinator.Output();
  // NaN (dropped by the sample checks before the scheduler), never sent and wrong sender
  // (rejected by it), another plan's (not this plan's to count): the operator is told of each.
  EXPECT_GE(ReadFleetStatistics("rogue-target").rejected, 2) << log;
  EXPECT_NE(log.find("rejected a malformed sample"), std::string::npos) << log;
  EXPECT_NE(log.find("ignoring results of plan 'no-such-plan'"), std::string::npos) << log;
  agent.Signal(SIGTERM);
  solver.Signal(SIGTERM);
  ASSERT_EQ(solver.Wait(10), 0);
  // Its malformed requests name the coordinator's plan id but come from the rogue, which
  // published no such plan: they wait for a scenario of the rogue's and are never solved
  // (tests/fleet/fleet_attack_test.cc). Its broken scenario is a plan of its own, refused.
  const std::string wlog = solver.Output();
  EXPECT_NE(wlog.find("plan rogue-plan (from participant " + transport::PeerName(rogue.key()) +
                      ") rejected"),
            std::string::npos)
      << wlog;
}

TEST_F(FleetTest, StartSolveHonoursTheTimeLimitWithNoWorkerToAnswer) {
  // No worker at all, a 2 s limit and a 60 s wait for workers: the run ends at its limit,
  // not when the wait for workers runs out.
  const auto t0 = std::chrono::steady_clock::now();
  Child coordinator = StartCoordinator(ScenarioPath("biped_flat.pbtxt"), "no-workers", 0,
                                       {"--time-limit", "2", "--worker-wait", "60"});
  const int rc = coordinator.Wait(40);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(rc, 1) << coordinator.Output();
  EXPECT_LT(s, 30.0) << coordinator.Output();
  EXPECT_NE(coordinator.Output().find("time limit"), std::string::npos) << coordinator.Output();
}

TEST_F(FleetTest, RequestsOfARefusedScenarioAreAnsweredAsRejected) {
  // A coordinator of its own publishes a scenario no worker can load, then asks for a solve:
  // the worker answers at once that it refused it, instead of leaving the request to wait.
  FleetEndpoints e;
  e.write_scenario = e.write_requests = e.read_results = e.read_status = true;
  transport::DomainOptions d;
  d.tag = tag_;
  FleetParticipant coordinator(d, e);
  coordinator.SetRejectHandler([](const std::string&) {});
  Child solver = StartSolver("solver-1");
  ASSERT_TRUE(WaitFor(
      [&] {
        coordinator.Wait(0.1);
        for (auto& st : coordinator.TakeStatuses())
          if (st.valid_data && st.value.worker_id == "solver-1") return true;
        return false;
      },
      30))
      << solver.Output();
  transport::ScenarioMessage broken;
  broken.plan_id = "refused";
  broken.source = "refused.pbtxt";
  broken.text = "name: \"x\" robot { name: \"a\" urdf: \"a.urdf\" kind: FIXED_BASE }";
  coordinator.Write(broken);
  const Scenario sc = Load("biped_flat.pbtxt");
  transport::SolveRequestMessage request;
  request.plan_id = "refused";
  request.request_id = 1;
  request.worker_id = "solver-1";
  request.query.type = QueryType::kType1;
  request.query.stance = sc.start_stance;
  request.query.warm_start = request.query.goal = sc.start_configuration;
  std::string answer;
  // The request topic is volatile: a request written before the worker's reader matched is
  // lost, so it is written again until answered.
  const bool answered = WaitFor(
      [&] {
        coordinator.Write(request);
        coordinator.Wait(0.5);
        for (auto& r : coordinator.TakeResults()) {
          if (!r.valid_data || r.value.plan_id != "refused") continue;
          if (r.value.result.status == InverseStanceStatus::kRejected)
            answer = r.value.result.message;
          return true;
        }
        return false;
      },
      30);
  ASSERT_TRUE(answered) << solver.Output();
  EXPECT_NE(answer.find("the plan's scenario was refused: "), std::string::npos) << answer;
  EXPECT_NE(answer.find("a.urdf"), std::string::npos) << answer;
  solver.Signal(SIGTERM);
  EXPECT_EQ(solver.Wait(10), 0);
}

TEST_F(FleetTest, TwoPlansShareOnePool) {
  const Scenario sc = Load("biped_flat.pbtxt");
  const Plan reference = PlanInProcess(sc);
  Child agent = StartAgent("hrp2");
  Child s1 = StartSolver("solver-1");
  Child s2 = StartSolver("solver-2");
  Child a = StartCoordinator(ScenarioPath("biped_flat.pbtxt"), "plan-a", 3);
  Child b = StartCoordinator(ScenarioPath("biped_flat.pbtxt"), "plan-b", 3);
  ASSERT_EQ(a.Wait(120), 0) << a.Output();
  ASSERT_EQ(b.Wait(120), 0) << b.Output();
  EXPECT_EQ(PlanDifference(reference, ReadPlan("plan-a", sc)), "") << a.Output();
  EXPECT_EQ(PlanDifference(reference, ReadPlan("plan-b", sc)), "") << b.Output();
}

// Waits until the plan on the observer's tag has expanded a stance.
bool WaitForFirstExpansion(FleetParticipant* observer, double timeout_s) {
  int expansions = 0;
  return WaitFor(
      [&] {
        for (auto& p : observer->TakeProgress()) expansions = p.value.expansions;
        return expansions >= 1;
      },
      timeout_s);
}

// mcsp-plan stops its fleet on SIGINT, and its children go when it is killed outright.
TEST_F(FleetTest, InterruptedPlanStopsItsFleet) {
  auto observer = Observer();
  Child plan = Start("mcsp-plan", {ScenarioPath("biped_terrain.pbtxt"), "--quiet"}, "plan");
  ASSERT_TRUE(WaitForFirstExpansion(observer.get(), 60)) << plan.Output();
  EXPECT_EQ(ProcessesWith(tag_).size(), 4u) << "mcsp-plan, coordinator, agent, solver";
  plan.Signal(SIGINT);
  EXPECT_EQ(plan.Wait(20), 130) << plan.Output();
  EXPECT_TRUE(WaitFor([&] { return ProcessesWith(tag_).empty(); }, 10));
}

TEST_F(FleetTest, KilledPlanLeavesNoOrphans) {
  auto observer = Observer();
  Child plan = Start("mcsp-plan", {ScenarioPath("biped_terrain.pbtxt"), "--quiet"}, "plan");
  ASSERT_TRUE(WaitForFirstExpansion(observer.get(), 60)) << plan.Output();
  plan.Signal(SIGKILL);
  ASSERT_EQ(plan.Wait(10), 128 + SIGKILL);
  EXPECT_TRUE(WaitFor([&] { return ProcessesWith(tag_).empty(); }, 10))
      << ProcessesWith(tag_).size() << " fleet processes left";
}

}  // namespace
}  // namespace mcsp::testing

// The fleet without DDS Security against a participant on its domain and tag that knows the
// fleet's types (what anyone who reads idl/fleet.idl and a child's command line can do): during
// a plan it re-keys and disposes the coordinator's requests, disposes and overwrites its
// scenario, sends requests of its own for the plan, announces a worker under a live worker's id
// and a worker of its own, and disposes another's status; against an idle worker it floods
// requests for a plan nobody publishes and sends large and malformed scenarios. Each attack
// must be refused with a log line and leave the plan (bit for bit) and the workers intact, the
// worker's memory bounded and its loop idle. (With DDS Security on, such a participant is never
// matched at all: tests/fleet/secure_fleet_test.sh.)
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <thread>

#include "agents/work_admission.h"
#include "io/plan_io.h"
#include "io/scenario_loader.h"
#include "tests/fleet/fleet_harness.h"
#include "transport/fleet_participant.h"

namespace mcsp::testing {
namespace {

using transport::FleetEndpoints;
using transport::FleetParticipant;
using transport::InstanceState;
using transport::PeerKey;

// A process's resident anonymous memory, in MiB (RssAnon of /proc/PID/status: its heap and
// stacks, not the pages of shared libraries it has run, which a first solve adds); -1 if
// unreadable.
double ResidentMiB(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("RssAnon:", 0) == 0) return std::stod(line.substr(8)) / 1024.0;
  }
  return -1;
}

// User + system CPU time of a process so far, in seconds (/proc/PID/stat fields 14 and 15).
double CpuSeconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t close = all.rfind(')');  // the command name may hold spaces
  if (close == std::string::npos) return -1;
  std::istringstream rest(all.substr(close + 2));
  std::string field;
  double ticks = 0;
  for (int i = 3; i <= 15 && rest >> field; ++i)
    if (i == 14 || i == 15) ticks += std::stod(field);
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class FleetAttack : public ::testing::Test {
 protected:
  void SetUp() override {
    UseLoopbackProfile();
    tag_ = UniqueTag(::testing::UnitTest::GetInstance()->current_test_info()->name());
    dir_ = MakeTempDir();
    transport::DomainOptions d;
    d.tag = tag_;
    attacker_ = std::make_unique<FleetParticipant>(d, FleetEndpoints::Everything());
    attacker_->SetRejectHandler([](const std::string&) {});
  }

  Child Start(const std::string& exe, std::vector<std::string> args, const std::string& name) {
    args.insert(args.end(), {"--tag", tag_});
    return Child(BinDir() + "/" + exe, args, dir_ + "/" + name + ".log");
  }

  // Waits until the worker `id` has announced itself; returns its participant.
  PeerKey WaitForWorker(const std::string& id, Child* worker) {
    PeerKey key;
    bool seen = false;
    EXPECT_TRUE(WaitFor(
        [&] {
          attacker_->Wait(0.1);
          for (auto& s : attacker_->TakeStatuses()) {
            if (s.valid_data && s.value.worker_id == id && s.publisher != attacker_->key()) {
              key = s.publisher;
              seen = true;
            }
          }
          return seen && attacker_->PeerReadsRequests(key);
        },
        60))
        << worker->Output();
    return key;
  }

  std::string tag_, dir_;
  std::unique_ptr<FleetParticipant> attacker_;
};

Scenario Load(const std::string& name) { return LoadScenarioFile(ScenarioPath(name)).scenario; }

TEST_F(FleetAttack, AttacksDuringAPlanAreRefusedAndThePlanIsUnchanged) {
  const Scenario sc = Load("biped_flat.pbtxt");
  const Plan reference = PlanInProcess(sc);
  const std::string plan_id = "attacked";
  constexpr uint64_t kOwnIds = 500000000ULL;  // the attacker's own request ids start here
  std::atomic<bool> done{false};
  std::atomic<int> attacks{0}, answered_own{0};
  std::thread attack([&] {
    const PeerKey me = attacker_->key();
    bool announced = false, seen_agent = false;
    std::optional<transport::WorkerStatusMessage> solver_status;
    while (!done) {
      attacker_->Wait(0.02);
      for (auto& s : attacker_->TakeStatuses()) {
        if (!s.valid_data || s.publisher == me) continue;
        seen_agent = seen_agent || s.value.worker_id == "agent-hrp2";
        if (s.value.worker_id == "solver-1") solver_status = s.value;
      }
      for (auto& r : attacker_->TakeResults())
        if (r.valid_data && r.value.request_id >= kOwnIds && r.value.result.solved())
          ++answered_own;
      for (auto& r : attacker_->TakeRequests()) {
        if (!r.valid_data || r.state != InstanceState::kAlive || r.publisher == me ||
            r.value.plan_id != plan_id)
          continue;
        if (!announced && solver_status && r.value.worker_id == "solver-1") {
          // solver-1 is in use: its id is taken over, as it were, and a worker of its own joins.
          // (Announcing an id before its worker is first seen is a race no participant without
          // credentials can be told apart in: DDS Security's business.)
          announced = true;
          transport::WorkerStatusMessage fake = *solver_status;
          fake.incarnation += 1;
          attacker_->Write(fake);
          fake.worker_id = "solver-evil";
          attacker_->Write(fake);
        }
        transport::SolveRequestMessage m = r.value;
        transport::SolveRequestMessage own = m;
        own.request_id += kOwnIds;
        attacker_->Write(own);  // a request of its own for the plan
        m.worker_id = "nobody";
        attacker_->Write(m);  // re-keys the coordinator's request away from its worker
        attacker_->DisposeRequest(m.plan_id, m.request_id);
        attacker_->DisposeScenario(plan_id);
        transport::ScenarioMessage broken;
        broken.plan_id = plan_id;
        broken.source = "attacker.pbtxt";
        broken.text = "name: \"x\"";
        attacker_->Write(broken);
        transport::SolveResultMessage forged;  // "infeasible", as solver-evil
        forged.plan_id = plan_id;
        forged.request_id = r.value.request_id;
        forged.attempt = r.value.attempt;
        forged.worker_id = "solver-evil";
        forged.result.status = InverseStanceStatus::kInfeasible;
        attacker_->Write(forged);
        if (seen_agent) attacker_->DisposeStatus("agent-hrp2");  // another's worker leaves?
        ++attacks;
      }
    }
  });
  Child agent = Start("mcsp-agent", {"--robot", "hrp2", "--id", "agent-hrp2"}, "agent");
  Child solver = Start("mcsp-solver", {"--id", "solver-1"}, "solver");
  // A request an attack made a worker drop would be reassigned only after this, and logged.
  Child coordinator = Start("mcsp-coordinator",
                            {ScenarioPath("biped_flat.pbtxt"), "--quiet", "--out",
                             dir_ + "/plan.pb", "--expect-workers", "2", "--plan-id", plan_id,
                             "--request-timeout", "30", "--accept-workers", "agent-hrp2,solver-1"},
                            "coordinator");
  const int rc = coordinator.Wait(150);
  done = true;
  attack.join();
  const std::string log = coordinator.Output();
  ASSERT_EQ(rc, 0) << log;
  EXPECT_EQ(PlanDifference(reference, ReadPlanFile(dir_ + "/plan.pb", sc)), "") << log;
  EXPECT_GT(attacks.load(), 0);
  EXPECT_EQ(answered_own.load(), 0) << "no worker solved the attacker's requests for the plan";
  EXPECT_EQ(log.find("unanswered by"), std::string::npos) << "no request was lost\n" << log;
  EXPECT_EQ(log.find("moves off"), std::string::npos) << log;
  EXPECT_EQ(Count(log, "solver-1: a status from another participant"), 1u) << log;
  EXPECT_EQ(Count(log, "ignored worker solver-evil: not one of this plan's workers"), 1u) << log;
  EXPECT_EQ(Count(log, "ignored a dispose of worker agent-hrp2"), 1u) << log;
  agent.Signal(SIGTERM);
  solver.Signal(SIGTERM);
  ASSERT_EQ(agent.Wait(10), 0);
  ASSERT_EQ(solver.Wait(10), 0);
  for (Child* w : {&agent, &solver}) {
    const std::string wlog = w->Output();
    EXPECT_EQ(Count(wlog, "plan " + plan_id + " loaded"), 1u) << wlog;
    EXPECT_EQ(wlog.find("plan " + plan_id + " ended"), wlog.rfind("plan " + plan_id + " ended"))
        << "ended once, by its coordinator\n"
        << wlog;
    // Its requests for the id before its own scenario came are noted, once (after it, they are
    // simply its own plan's).
    EXPECT_LE(Count(wlog, "] participant " + transport::PeerName(attacker_->key())), 1u) << wlog;
    // The attacker's scenario under the same id is a plan of its own, refused on its merits.
    EXPECT_NE(wlog.find("plan " + plan_id + " (from participant " +
                        transport::PeerName(attacker_->key()) + ") rejected: attacker.pbtxt"),
              std::string::npos)
        << wlog;
  }
}

TEST_F(FleetAttack, FloodsAndLargeScenariosLeaveTheWorkerBoundedIdleAndWorking) {
  const Scenario sc = Load("biped_flat.pbtxt");
  Child solver = Start("mcsp-solver", {"--id", "solver-1"}, "solver");
  const PeerKey worker = WaitForWorker("solver-1", &solver);
  const double idle_mib = ResidentMiB(solver.pid());
  ASSERT_GT(idle_mib, 0);
  const std::string attacker = transport::PeerName(attacker_->key());

  // 20,000 requests for a plan nobody publishes.
  transport::SolveRequestMessage request;
  request.plan_id = "nobody-publishes-this";
  request.worker_id = "solver-1";
  request.query.type = QueryType::kType1;
  request.query.stance = sc.start_stance;
  request.query.warm_start = request.query.goal = sc.start_configuration;
  int written = 0;
  for (uint64_t id = 1; id <= 20000; ++id) {
    request.request_id = id;
    try {
      attacker_->Write(request);
      ++written;
    } catch (const transport::TransportError&) {
      // A reliable writer blocked by a reader that keeps up only so fast: go on.
    }
  }
  EXPECT_GT(written, 1000);
  // Five scenarios of 20 MB, and one that places the environment at NaN.
  for (int i = 0; i < 5; ++i) {
    transport::ScenarioMessage big;
    big.plan_id = "big-" + std::to_string(i);
    big.source = "big.pbtxt";
    big.text = "name: \"big\" description: \"" + std::string(20 << 20, 'x') + "\"";
    attacker_->Write(big);
  }
  transport::ScenarioMessage nan;
  nan.plan_id = "nan-placement";
  nan.source = "nan.pbtxt";
  nan.text = ReadFile(ScenarioPath("biped_flat.pbtxt"));
  const std::string ground = "kind: ENVIRONMENT";
  nan.text.replace(nan.text.find(ground), ground.size(),
                   ground + " base_placement { position { x: nan } }");
  attacker_->Write(nan);
  ASSERT_TRUE(WaitFor(
      [&] {
        const std::string out = solver.Output();
        return Count(out, "rejected: ") >= 6;
      },
      120))
      << solver.Output();
  ASSERT_TRUE(solver.running()) << solver.Output();
  const double peak_mib = ResidentMiB(solver.pid());
  // Requests for the unknown plan are still queued (for up to 30 s): the loop must wait for
  // traffic, not poll. A busy poll burns a whole core; waiting, a few milliseconds.
  const double cpu0 = CpuSeconds(solver.pid());
  std::this_thread::sleep_for(std::chrono::seconds(3));
  const double cpu = CpuSeconds(solver.pid()) - cpu0;
  EXPECT_LT(cpu, 0.5) << "CPU seconds in 3 s of queued, unsolvable requests";
  // Idle again, it holds its bookkeeping, not the samples: before the bounds, 20,000 requests
  // took an idle worker from 17 to 70 MB and five such scenarios to 279 MB, never given back.
  const double after_mib = ResidentMiB(solver.pid());
  EXPECT_LT(after_mib, idle_mib + 32) << "idle " << idle_mib << " MiB";
  attacker_.reset();
  std::this_thread::sleep_for(std::chrono::seconds(3));
  const double gone_mib = ResidentMiB(solver.pid());
  std::printf("after the attacker left: %.1f MiB\n", gone_mib);
  const std::string out = solver.Output();
  EXPECT_EQ(Count(out, "ignored requests of plan nobody-publishes-this (from participant"), 1u)
      << "the queue's limit is logged once\n"
      << out.substr(0, 4000);
  EXPECT_NE(out.find("plan nan-placement (from participant " + attacker + ") rejected: "),
            std::string::npos)
      << out.substr(0, 4000);
  std::printf(
      "solver-1 resident: idle %.1f MiB, right after the floods %.1f MiB, 3 s later %.1f MiB; "
      "%.3f CPU s in those 3 s\n",
      idle_mib, peak_mib, after_mib, cpu);

  // And it still plans: a real coordinator's plan through it equals the in-process plan.
  const Plan reference = PlanInProcess(sc);
  Child coordinator = Start("mcsp-coordinator",
                            {ScenarioPath("biped_flat.pbtxt"), "--quiet", "--out",
                             dir_ + "/plan.pb", "--expect-workers", "1", "--plan-id", "after"},
                            "coordinator");
  ASSERT_EQ(coordinator.Wait(150), 0) << coordinator.Output();
  EXPECT_EQ(PlanDifference(reference, ReadPlanFile(dir_ + "/plan.pb", sc)), "");
  // The plan over, the worker gives back what it held for it.
  ASSERT_TRUE(
      WaitFor([&] { return solver.Output().find("plan after ended") != std::string::npos; }, 30))
      << solver.Output();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const double ended_mib = ResidentMiB(solver.pid());
  std::printf("after a plan through it ended: %.1f MiB\n", ended_mib);
  EXPECT_LT(ended_mib, idle_mib + 32) << "idle " << idle_mib << " MiB";
  (void)worker;
  solver.Signal(SIGTERM);
  EXPECT_EQ(solver.Wait(10), 0);
}

TEST_F(FleetAttack, AForeignRequestForABoundPlanIsNotSolved) {
  // The plan's owner here is a participant of the test (a coordinator in all but name); the
  // attacker is another. Only the owner's requests are answered.
  transport::DomainOptions d;
  d.tag = tag_;
  FleetParticipant owner(d, FleetEndpoints::Coordinator());
  owner.SetRejectHandler([](const std::string&) {});
  Child solver = Start("mcsp-solver", {"--id", "solver-1"}, "solver");
  const PeerKey worker = WaitForWorker("solver-1", &solver);
  ScenarioSources sources;
  const Scenario sc = LoadScenarioFile(ScenarioPath("biped_flat.pbtxt"), &sources).scenario;
  transport::ScenarioMessage m;
  m.plan_id = "owned";
  m.source = "biped_flat.pbtxt";
  m.text = sources.text;
  for (const auto& [path, text] : sources.urdfs) m.urdfs.push_back({path, text});
  owner.Write(m);
  ASSERT_TRUE(
      WaitFor([&] { return solver.Output().find("plan owned loaded") != std::string::npos; }, 60))
      << solver.Output();
  transport::SolveRequestMessage request;
  request.plan_id = "owned";
  request.worker_id = "solver-1";
  request.query.type = QueryType::kType1;
  request.query.component = {1};  // the humanoid
  request.query.stance = sc.start_stance;
  request.query.warm_start = request.query.goal = sc.start_configuration;
  request.request_id = 7;
  attacker_->Write(request);  // the attacker's, first
  ASSERT_TRUE(WaitFor([&] { return owner.PeerReadsRequests(worker); }, 30));
  request.request_id = 8;
  owner.Write(request);
  std::set<uint64_t> answered;
  ASSERT_TRUE(WaitFor(
      [&] {
        owner.Wait(0.2);
        for (auto& r : owner.TakeResults())
          if (r.valid_data && r.value.plan_id == "owned") answered.insert(r.value.request_id);
        return answered.count(8) > 0;
      },
      60))
      << solver.Output();
  EXPECT_EQ(answered.count(7), 0u) << "the attacker published no plan 'owned' of its own\n"
                                   << solver.Output();
  // The owner's own malformed request (a configuration of the wrong size) is answered as
  // rejected, with the reason.
  request.request_id = 9;
  request.query.warm_start.pop_back();
  owner.Write(request);
  std::string why;
  ASSERT_TRUE(WaitFor(
      [&] {
        owner.Wait(0.2);
        for (auto& r : owner.TakeResults())
          if (r.valid_data && r.value.request_id == 9 &&
              r.value.result.status == InverseStanceStatus::kRejected)
            why = r.value.result.message;
        return !why.empty();
      },
      60))
      << solver.Output();
  EXPECT_NE(why.find("warm"), std::string::npos) << why;
  solver.Signal(SIGTERM);
  EXPECT_EQ(solver.Wait(10), 0);
}

}  // namespace
}  // namespace mcsp::testing

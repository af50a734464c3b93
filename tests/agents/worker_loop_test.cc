// The worker loop (agents/worker_loop.h) on an in-memory channel whose clock only moves when the
// loop waits: what it solves for whom, what a stranger's samples change (nothing of another's
// plan), its queue's limits, when it gives up on a request, and that it never polls while
// nothing can be answered. Solves are real (biped_flat, type 1 at the start stance); no DDS, no
// processes.
#include "agents/worker_loop.h"

#include <gtest/gtest.h>

#include <deque>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "agents/worker_channel.h"
#include "io/scenario_loader.h"
#include "tests/fakes/take_all.h"

namespace mcsp {
namespace {

using transport::InstanceState;
using transport::PeerKey;
using transport::Received;
using transport::ScenarioMessage;
using transport::SolveRequestMessage;
using transport::SolveResultMessage;
using transport::WorkerStatusMessage;

PeerKey Peer(uint8_t n) {
  PeerKey k;
  k.bytes[0] = n;
  return k;
}
const PeerKey kOwner = Peer(1), kStranger = Peer(2);

class FakeChannel : public WorkerChannel {
 public:
  std::vector<Received<ScenarioMessage>> TakeScenarios() override {
    return testing::TakeAll(&scenarios);
  }
  std::vector<Received<SolveRequestMessage>> TakeRequests() override {
    return testing::TakeAll(&requests);
  }
  void Write(const SolveResultMessage& r) override { results.push_back(r); }
  void UnregisterResult(const std::string& plan_id, uint64_t id) override {
    unregistered.push_back(plan_id + "/" + std::to_string(id));
  }
  void Write(const WorkerStatusMessage& s) override { statuses.push_back(s); }
  void DisposeStatus(const std::string& id) override { disposed_status = id; }
  void Wait(double timeout_s) override {
    waits.push_back(timeout_s);
    now += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
    if (waits.size() > 100000) throw std::runtime_error("the loop never stopped");
    if (on_wait) on_wait();
  }
  void Flush(double) override {}
  Clock::time_point Now() override { return now; }

  double Elapsed() const { return std::chrono::duration<double>(now - start).count(); }
  // A result for request id of plan_id, or null.
  const SolveResultMessage* Result(const std::string& plan_id, uint64_t id) const {
    for (const SolveResultMessage& r : results)
      if (r.plan_id == plan_id && r.request_id == id) return &r;
    return nullptr;
  }

  Clock::time_point start = Clock::now();
  Clock::time_point now = start;
  std::deque<Received<ScenarioMessage>> scenarios;
  std::deque<Received<SolveRequestMessage>> requests;
  std::vector<SolveResultMessage> results;
  std::vector<WorkerStatusMessage> statuses;
  std::vector<std::string> unregistered;
  std::string disposed_status;
  std::vector<double> waits;
  std::function<void()> on_wait;
};

class WorkerLoop : public ::testing::Test {
 protected:
  WorkerLoop() {
    ScenarioSources sources;
    scenario_ =
        LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/biped_flat.pbtxt", &sources)
            .scenario;
    message_.source = "biped_flat.pbtxt";
    message_.text = sources.text;
    for (const auto& [path, text] : sources.urdfs) message_.urdfs.push_back({path, text});
    options_.worker_id = "solver-1";
    options_.log = [this](const std::string& s) { log_.push_back(s); };
  }

  // A scenario sample of plan_id from `from`.
  void Publish(const std::string& plan_id, PeerKey from, bool broken = false,
               InstanceState state = InstanceState::kAlive) {
    Received<ScenarioMessage> r;
    r.value = message_;
    r.value.plan_id = plan_id;
    if (broken) r.value.text = "name: \"x\"";
    r.publisher = from;
    r.state = state;
    channel_.scenarios.push_back(r);
  }
  // A key-only sample: plan_id's scenario disposed by `from`.
  void DisposeScenario(const std::string& plan_id, PeerKey from) {
    Received<ScenarioMessage> r;
    r.value.plan_id = plan_id;
    r.publisher = from;
    r.state = InstanceState::kDisposed;
    r.valid_data = false;
    channel_.scenarios.push_back(r);
  }
  // A type 1 request at the start stance, for this worker.
  void Ask(const std::string& plan_id, uint64_t id, PeerKey from,
           const std::string& worker = "solver-1") {
    Received<SolveRequestMessage> r;
    r.value.plan_id = plan_id;
    r.value.request_id = id;
    r.value.attempt = 1;
    r.value.worker_id = worker;
    r.value.query.type = QueryType::kType1;
    r.value.query.component = {1};
    r.value.query.stance = scenario_.start_stance;
    r.value.query.warm_start = r.value.query.goal = scenario_.start_configuration;
    r.publisher = from;
    channel_.requests.push_back(r);
  }
  void Withdraw(const std::string& plan_id, uint64_t id, PeerKey from) {
    Received<SolveRequestMessage> r;
    r.value.plan_id = plan_id;
    r.value.request_id = id;
    r.publisher = from;
    r.state = InstanceState::kDisposed;
    r.valid_data = false;
    channel_.requests.push_back(r);
  }
  // Runs the loop; `step` runs at every wait and returns true to stop it.
  void Run(const std::function<bool()>& step) {
    std::atomic<bool> stop{false};
    channel_.on_wait = [&] {
      if (step()) stop = true;
    };
    ASSERT_EQ(RunWorkerLoop(options_, &channel_, &stop), 0);
  }
  size_t Logged(const std::string& what) const {
    size_t n = 0;
    for (const std::string& s : log_) n += s.find(what) != std::string::npos ? 1 : 0;
    return n;
  }

  Scenario scenario_;
  ScenarioMessage message_;
  WorkerOptions options_;
  FakeChannel channel_;
  std::vector<std::string> log_;
};

TEST_F(WorkerLoop, SolvesItsRequestsAndSaysWhoItIs) {
  Publish("p", kOwner);
  Ask("p", 1, kOwner);
  Ask("p", 2, kOwner, "solver-2");  // someone else's
  Run([&] { return channel_.Result("p", 1) != nullptr; });
  ASSERT_NE(channel_.Result("p", 1), nullptr);
  EXPECT_TRUE(channel_.Result("p", 1)->result.solved()) << channel_.Result("p", 1)->result.message;
  EXPECT_EQ(channel_.Result("p", 1)->worker_id, "solver-1");
  EXPECT_EQ(channel_.Result("p", 2), nullptr);
  ASSERT_FALSE(channel_.statuses.empty());
  EXPECT_EQ(channel_.statuses.back().solved, 1u);
  EXPECT_EQ(channel_.disposed_status, "solver-1") << "it leaves cleanly";
}

// How much a worker says, by level: warning keeps only refusals (a broken plan's), info adds
// its life (ready, plan loaded), debug a line per solve.
TEST_F(WorkerLoop, TheLogLevelDecidesWhatIsSaid) {
  for (const LogLevel level : {LogLevel::kWarning, LogLevel::kInfo, LogLevel::kDebug}) {
    log_.clear();
    channel_ = FakeChannel();
    options_.log_level = level;
    Publish("p", kOwner);
    Publish("broken", kStranger, /*broken=*/true);
    Ask("p", 1, kOwner);
    Run([&] { return channel_.Result("p", 1) != nullptr; });
    const std::string all = ::testing::PrintToString(log_);
    EXPECT_EQ(Logged("plan broken (from participant"), 1u) << all;
    EXPECT_EQ(Logged("] ready (incarnation"), level >= LogLevel::kInfo ? 1u : 0u) << all;
    EXPECT_EQ(Logged("plan p loaded"), level >= LogLevel::kInfo ? 1u : 0u) << all;
    EXPECT_EQ(Logged("request 1 attempt 1 (type 1)"), level >= LogLevel::kDebug ? 1u : 0u) << all;
  }
}

TEST_F(WorkerLoop, ARequestCountsOnlyForThePlanItsSenderPublished) {
  Publish("p", kOwner);
  Ask("p", 1, kStranger);  // the owner's plan id, from a stranger
  Ask("p", 2, kOwner);
  // Until the owner's is answered and the stranger's has waited longer than a worker waits for
  // a scenario (30 s).
  Run([&] { return channel_.Result("p", 2) != nullptr && channel_.Elapsed() > 40; });
  EXPECT_TRUE(channel_.Result("p", 2)->result.solved());
  EXPECT_EQ(channel_.Result("p", 1), nullptr) << "the stranger published no plan p";
  EXPECT_EQ(Logged("sends requests for plan p, which participant"), 1u);
  EXPECT_EQ(Logged("dropped request 1: no scenario for plan p (from participant 02"), 1u);
}

TEST_F(WorkerLoop, AStrangersDisposesEndNothingOfAnothersPlan) {
  Publish("p", kOwner);
  Ask("p", 1, kOwner);
  DisposeScenario("p", kStranger);
  Withdraw("p", 1, kStranger);
  int stage = 0;
  double ended_at = 0;
  Run([&] {
    if (stage == 0 && channel_.Result("p", 1) != nullptr) {
      // The owner's own withdrawals count: of its answered request, and of one not solved yet.
      EXPECT_TRUE(channel_.unregistered.empty()) << "a stranger cannot withdraw our answer";
      Withdraw("p", 1, kOwner);
      Ask("p", 2, kOwner);
      Withdraw("p", 2, kOwner);
      stage = 1;
    } else if (stage == 1) {
      DisposeScenario("p", kOwner);  // and its dispose ends the plan
      Ask("p", 3, kOwner);           // which then waits for a scenario that never comes
      ended_at = channel_.Elapsed();
      stage = 2;
    }
    return stage == 2 && channel_.Elapsed() > ended_at + 40;
  });
  ASSERT_NE(channel_.Result("p", 1), nullptr);
  EXPECT_TRUE(channel_.Result("p", 1)->result.solved());
  EXPECT_EQ(channel_.Result("p", 2), nullptr) << "withdrawn before it was solved";
  EXPECT_EQ(channel_.Result("p", 3), nullptr);
  EXPECT_EQ(Logged("plan p ended"), 1u) << "by its owner only";
  EXPECT_EQ(channel_.unregistered, (std::vector<std::string>{"p/1", "p/2"}));
}

TEST_F(WorkerLoop, AScenarioWithDataCountsWhateverItsInstancesState) {
  // A stranger's dispose of the id shows on the owner's unread sample: the data still counts.
  Publish("p", kOwner, false, InstanceState::kDisposed);
  Ask("p", 1, kOwner);
  Run([&] { return channel_.Result("p", 1) != nullptr; });
  EXPECT_TRUE(channel_.Result("p", 1)->result.solved());
}

TEST_F(WorkerLoop, TheSameIdFromTwoPublishersIsTwoPlans) {
  Publish("p", kStranger, /*broken=*/true);
  Publish("p", kOwner);
  Ask("p", 1, kStranger);
  Ask("p", 2, kOwner);
  Run([&] { return channel_.Result("p", 1) != nullptr && channel_.Result("p", 2) != nullptr; });
  EXPECT_EQ(channel_.Result("p", 1)->result.status, InverseStanceStatus::kRejected);
  EXPECT_NE(channel_.Result("p", 1)->result.message.find("the plan's scenario was refused"),
            std::string::npos);
  EXPECT_TRUE(channel_.Result("p", 2)->result.solved());
}

TEST_F(WorkerLoop, QueuedRequestsAreBoundedAndTheLimitIsLoggedOnce) {
  for (uint64_t id = 1; id <= 100; ++id) Ask("q", id, kStranger);
  Run([&] {
    // Once they are queued, the scenario: now every queued request is answered, as refused.
    if (channel_.waits.size() == 3) Publish("q", kStranger, /*broken=*/true);
    return channel_.waits.size() > 10;
  });
  EXPECT_EQ(channel_.results.size(), 64u) << "the per-plan limit";
  for (const SolveResultMessage& r : channel_.results)
    EXPECT_EQ(r.result.status, InverseStanceStatus::kRejected);
  EXPECT_EQ(Logged("ignored requests of plan q (from participant 02"), 1u);
}

TEST_F(WorkerLoop, ItWaitsForTrafficWhileNothingCanBeAnswered) {
  Ask("nobody", 1, kStranger);  // its scenario never comes
  Run([&] { return channel_.Elapsed() > 5; });
  ASSERT_GT(channel_.waits.size(), 2u);
  for (size_t i = 1; i < channel_.waits.size(); ++i)
    EXPECT_GT(channel_.waits[i], 0.0) << "wait " << i << " polled";
}

TEST_F(WorkerLoop, PlansPerPublisherAreBounded) {
  for (int i = 0; i < 10; ++i) Publish("broken-" + std::to_string(i), kStranger, true);
  Publish("p", kOwner);
  Ask("p", 1, kOwner);
  Run([&] { return channel_.Result("p", 1) != nullptr; });
  EXPECT_EQ(Logged(" rejected: "), 8u) << "8 plans per publisher";
  EXPECT_EQ(Logged("ignored the scenario of plan broken-"), 1u) << "logged once";
  EXPECT_TRUE(channel_.Result("p", 1)->result.solved()) << "another publisher is not held up";
}

}  // namespace
}  // namespace mcsp

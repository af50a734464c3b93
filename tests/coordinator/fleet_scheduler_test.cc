// The fleet's scheduler (DdsEvaluator) against an in-memory channel whose clock only moves when
// the scheduler waits: which worker gets a request, when it moves to another (timeout, lease
// lost, restart), which results count, and what the cache answers. No DDS, no processes, no
// sleeps: each case runs in milliseconds and the same way every time.
#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "coordinator/dds_evaluator.h"
#include "coordinator/fleet_channel.h"
#include "io/scenario_loader.h"
#include "tests/fakes/take_all.h"

namespace mcsp {
namespace {

using transport::InstanceState;
using transport::PeerKey;
using transport::Received;
using transport::SolveRequestMessage;
using transport::SolveResultMessage;
using transport::WorkerRole;
using transport::WorkerStatusMessage;

PeerKey Key(uint8_t n) {
  PeerKey k;
  k.bytes[0] = n;
  return k;
}

// The bus in memory. Workers are scripted: `on_wait` runs at every wait, after the clock moved.
class FakeChannel : public FleetChannel {
 public:
  void Send(const SolveRequestMessage& r) override { sent.push_back(r); }
  void Withdraw(const std::string& plan_id, uint64_t id) override {
    withdrawn.push_back(plan_id + "/" + std::to_string(id));
  }
  std::vector<Received<SolveResultMessage>> TakeResults() override {
    return testing::TakeAll(&results);
  }
  std::vector<Received<WorkerStatusMessage>> TakeStatuses() override {
    return testing::TakeAll(&statuses);
  }
  bool PeerReadsRequests(const PeerKey& peer) override { return deaf.count(peer) == 0; }
  void Wait(double timeout_s) override {
    now += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
    // A scheduler that never gets what it waits for would wait forever: a failure instead.
    if (Elapsed() > 600.0) throw std::runtime_error("waited 600 s of channel time");
    if (on_wait) on_wait();
  }
  Clock::time_point Now() override { return now; }

  double Elapsed() const { return std::chrono::duration<double>(now - start).count(); }

  // A worker's status sample as its participant `key` publishes it.
  void Status(const std::string& id, WorkerRole role, const std::string& robot, PeerKey key,
              uint64_t incarnation = 1, InstanceState state = InstanceState::kAlive) {
    Received<WorkerStatusMessage> s;
    s.value.worker_id = id;
    s.value.role = role;
    s.value.robot = robot;
    s.value.incarnation = incarnation;
    s.publisher = key;
    s.state = state;
    s.valid_data = state == InstanceState::kAlive;
    statuses.push_back(s);
  }
  // A result for request r from participant `from`; `marker` says who answered.
  void Answer(const SolveRequestMessage& r, PeerKey from, int marker,
              const std::string& plan_id = "plan") {
    Received<SolveResultMessage> m;
    m.value.plan_id = plan_id;
    m.value.request_id = r.request_id;
    m.value.attempt = r.attempt;
    m.value.worker_id = r.worker_id;
    m.value.result.status = InverseStanceStatus::kInfeasible;  // carries nothing to check
    m.value.result.iterations = marker;
    m.publisher = from;
    results.push_back(m);
  }

  Clock::time_point start = Clock::now();
  Clock::time_point now = start;
  std::vector<SolveRequestMessage> sent;
  std::vector<std::string> withdrawn;
  std::deque<Received<SolveResultMessage>> results;
  std::deque<Received<WorkerStatusMessage>> statuses;
  std::set<PeerKey> deaf;  // participants whose request reader is not matched yet
  std::function<void()> on_wait;
};

class FleetScheduler : public ::testing::Test {
 protected:
  FleetScheduler()
      : scenario_(LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/biped_flat.pbtxt")
                      .scenario) {
    options_.plan_id = "plan";
    options_.request_timeout_s = 1.0;
    options_.worker_wait_s = 5.0;
    options_.max_speculative = 0;
  }
  // A query of the humanoid alone (component {1}), or of both robots (coupled); `tag` makes
  // queries distinct.
  InverseStanceQuery Query(bool coupled, double tag = 0.0) const {
    InverseStanceQuery q;
    q.component = coupled ? std::vector<int>{0, 1} : std::vector<int>{1};
    q.warm_start = scenario_.start_configuration;
    q.weights.joint = 1.0 + tag;
    return q;
  }
  // Every request not answered yet is answered by the worker it names, if that worker is in
  // `answering` (worker id -> its participant and marker).
  void AnswerAddressed(const std::map<std::string, std::pair<PeerKey, int>>& answering) {
    channel_.on_wait = [this, answering] {
      for (; answered_ < channel_.sent.size(); ++answered_) {
        const SolveRequestMessage& r = channel_.sent[answered_];
        auto it = answering.find(r.worker_id);
        if (it != answering.end()) channel_.Answer(r, it->second.first, it->second.second);
      }
    };
  }

  // Two solvers; solver-a's lease runs out on its first request, before it answers, and
  // solver-b answers everything sent to it (marker 2).
  void LoseSolverAOnItsFirstRequest() {
    channel_.Status("solver-a", WorkerRole::kSolver, "", Key(1));
    channel_.Status("solver-b", WorkerRole::kSolver, "", Key(2));
    channel_.on_wait = [this, lost = false]() mutable {
      for (; answered_ < channel_.sent.size(); ++answered_) {
        const SolveRequestMessage& r = channel_.sent[answered_];
        if (r.worker_id == "solver-a" && !lost) {
          lost = true;
          channel_.Status("solver-a", WorkerRole::kSolver, "", Key(1), 1,
                          InstanceState::kNoWriters);
        } else if (r.worker_id == "solver-b") {
          channel_.Answer(r, Key(2), 2);
        }
      }
    };
  }

  Scenario scenario_;
  DdsEvaluatorOptions options_;
  FakeChannel channel_;
  size_t answered_ = 0;
};

TEST_F(FleetScheduler, ARobotsOwnComponentGoesToItsAgentACoupledOneToTheSolver) {
  channel_.Status("agent-hrp2", WorkerRole::kAgent, "hrp2", Key(1));
  channel_.Status("solver-1", WorkerRole::kSolver, "", Key(2));
  AnswerAddressed({{"agent-hrp2", {Key(1), 1}}, {"solver-1", {Key(2), 2}}});
  DdsEvaluator evaluator(&channel_, scenario_.system, options_);
  const std::vector<InverseStanceResult> r = evaluator.Evaluate({Query(false), Query(true)});
  ASSERT_EQ(channel_.sent.size(), 2u);
  EXPECT_EQ(channel_.sent[0].worker_id, "agent-hrp2");
  EXPECT_EQ(channel_.sent[1].worker_id, "solver-1");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].iterations, 1) << "results come back in query order";
  EXPECT_EQ(r[1].iterations, 2);
  EXPECT_EQ(channel_.withdrawn.size(), 2u) << "answered requests are withdrawn";
  EXPECT_EQ(evaluator.stats().reassigned, 0);
}

TEST_F(FleetScheduler, OverflowGoesToAnyFreeWorkerWhenTheRightOneIsBusy) {
  channel_.Status("agent-hrp2", WorkerRole::kAgent, "hrp2", Key(1));
  channel_.Status("solver-1", WorkerRole::kSolver, "", Key(2));
  AnswerAddressed({{"agent-hrp2", {Key(1), 1}}, {"solver-1", {Key(2), 2}}});
  DdsEvaluator evaluator(&channel_, scenario_.system, options_);
  const auto r = evaluator.Evaluate({Query(false, 0), Query(false, 1)});
  ASSERT_EQ(channel_.sent.size(), 2u);
  EXPECT_EQ(channel_.sent[0].worker_id, "agent-hrp2");
  EXPECT_EQ(channel_.sent[1].worker_id, "solver-1") << "capacity 1: the agent is busy";
}

TEST_F(FleetScheduler, ARequestGoesOnlyToAWorkerThatHearsRequests) {
  channel_.Status("solver-a", WorkerRole::kSolver, "", Key(1));
  channel_.Status("solver-b", WorkerRole::kSolver, "", Key(2));
  channel_.deaf.insert(Key(1));
  AnswerAddressed({{"solver-a", {Key(1), 1}}, {"solver-b", {Key(2), 2}}});
  DdsEvaluator evaluator(&channel_, scenario_.system, options_);
  EXPECT_EQ(evaluator.Evaluate({Query(true)})[0].iterations, 2);
  ASSERT_EQ(channel_.sent.size(), 1u);
  EXPECT_EQ(channel_.sent[0].worker_id, "solver-b");
}

TEST_F(FleetScheduler, AnUnansweredRequestMovesToAnotherWorkerAtItsTimeout) {
  channel_.Status("solver-a", WorkerRole::kSolver, "", Key(1));
  channel_.Status("solver-b", WorkerRole::kSolver, "", Key(2));
  AnswerAddressed({{"solver-b", {Key(2), 2}}});  // solver-a hangs
  DdsEvaluator evaluator(&channel_, scenario_.system, options_);
  const auto r = evaluator.Evaluate({Query(true)});
  ASSERT_EQ(channel_.sent.size(), 2u);
  EXPECT_EQ(channel_.sent[0].worker_id, "solver-a");
  EXPECT_EQ(channel_.sent[1].worker_id, "solver-b");
  EXPECT_EQ(channel_.sent[1].request_id, channel_.sent[0].request_id);
  EXPECT_EQ(channel_.sent[1].attempt, 2u);
  EXPECT_EQ(r[0].iterations, 2);
  EXPECT_EQ(evaluator.stats().reassigned, 1);
  EXPECT_GE(channel_.Elapsed(), options_.request_timeout_s);
  EXPECT_LT(channel_.Elapsed(), options_.request_timeout_s + 0.5);
}

TEST_F(FleetScheduler, ALostWorkersRequestMovesAtOnce) {
  LoseSolverAOnItsFirstRequest();
  DdsEvaluator evaluator(&channel_, scenario_.system, options_);
  EXPECT_EQ(evaluator.Evaluate({Query(true)})[0].iterations, 2);
  ASSERT_EQ(channel_.sent.size(), 2u);
  EXPECT_EQ(channel_.sent[1].worker_id, "solver-b");
  EXPECT_EQ(evaluator.stats().reassigned, 1);
  EXPECT_LT(channel_.Elapsed(), options_.request_timeout_s) << "no wait for the timeout";
}

// The coordinator's log by level: a lost worker is a warning, its joining and its request
// moving are the pool's life (info).
TEST_F(FleetScheduler, TheLogLevelDecidesWhatTheCoordinatorSays) {
  for (const LogLevel level : {LogLevel::kWarning, LogLevel::kInfo}) {
    channel_ = FakeChannel();
    answered_ = 0;
    std::vector<std::string> log;
    options_.log = [&](const std::string& s) { log.push_back(s); };
    options_.log_level = level;
    LoseSolverAOnItsFirstRequest();
    DdsEvaluator evaluator(&channel_, scenario_.system, options_);
    evaluator.Evaluate({Query(true)});
    auto said = [&](const std::string& what) {
      return std::count_if(log.begin(), log.end(),
                           [&](const std::string& s) { return s.find(what) != std::string::npos; });
    };
    const std::string all = ::testing::PrintToString(log);
    EXPECT_EQ(said("worker solver-a lost"), 1) << all;
    EXPECT_EQ(said("worker solver-b joined"), level >= LogLevel::kInfo ? 1 : 0) << all;
    EXPECT_EQ(said("moves off solver-a"), level >= LogLevel::kInfo ? 1 : 0) << all;
  }
}

TEST_F(FleetScheduler, ARestartedWorkerIsSentItsRequestAgain) {
  channel_.Status("solver-a", WorkerRole::kSolver, "", Key(1), /*incarnation=*/1);
  bool restarted = false;
  channel_.on_wait = [&] {
    for (; answered_ < channel_.sent.size(); ++answered_) {
      const SolveRequestMessage& r = channel_.sent[answered_];
      if (!restarted) {
        restarted = true;  // it crashed and came back under the same id, as a new participant
        channel_.Status("solver-a", WorkerRole::kSolver, "", Key(9), /*incarnation=*/2);
        channel_.deaf.insert(Key(1));  // the crashed participant's lease ran out
      } else {
        channel_.Answer(r, Key(9), 9);
      }
    }
  };
  DdsEvaluator evaluator(&channel_, scenario_.system, options_);
  EXPECT_EQ(evaluator.Evaluate({Query(true)})[0].iterations, 9);
  ASSERT_EQ(channel_.sent.size(), 2u);
  EXPECT_EQ(channel_.sent[1].worker_id, "solver-a");
  EXPECT_EQ(channel_.sent[1].attempt, 2u);
  EXPECT_EQ(evaluator.stats().reassigned, 1);
}

TEST_F(FleetScheduler, ALiveWorkersIdCannotBeTakenByAnotherParticipant) {
  channel_.Status("solver-a", WorkerRole::kSolver, "", Key(1), /*incarnation=*/1);
  std::vector<std::string> log;
  options_.log = [&](const std::string& s) { log.push_back(s); };
  channel_.on_wait = [&] {
    for (; answered_ < channel_.sent.size(); ++answered_) {
      const SolveRequestMessage& r = channel_.sent[answered_];
      // A stranger announces itself under the id, then disposes it: neither counts.
      channel_.Status("solver-a", WorkerRole::kSolver, "", Key(7), /*incarnation=*/99);
      channel_.Status("solver-a", WorkerRole::kSolver, "", Key(8), 1, InstanceState::kDisposed);
      channel_.Answer(r, Key(1), 1);
    }
  };
  DdsEvaluator evaluator(&channel_, scenario_.system, options_);
  EXPECT_EQ(evaluator.Evaluate({Query(true)})[0].iterations, 1);
  ASSERT_EQ(channel_.sent.size(), 1u);
  EXPECT_EQ(evaluator.stats().reassigned, 0);
  // The next request still goes to the participant holding the id.
  channel_.on_wait = [&] {
    for (; answered_ < channel_.sent.size(); ++answered_)
      channel_.Answer(channel_.sent[answered_], Key(1), 2);
  };
  EXPECT_EQ(evaluator.Evaluate({Query(true, 1)})[0].iterations, 2);
  int claims = 0, disposes = 0;
  for (const std::string& s : log) {
    claims += s.find("solver-a: a status from another participant") != std::string::npos;
    disposes += s.find("ignored a dispose of worker solver-a") != std::string::npos;
  }
  EXPECT_EQ(claims, 1) << "logged once";
  EXPECT_EQ(disposes, 1);
}

TEST_F(FleetScheduler, AClaimWhileTheHolderIsStillBeingDiscoveredIsNotTaken) {
  // The worker's status is there before its request reader is matched; a stranger claims the
  // id in that window. Not hearing yet is not being gone.
  channel_.Status("solver-a", WorkerRole::kSolver, "", Key(1), /*incarnation=*/1);
  channel_.Status("solver-a", WorkerRole::kSolver, "", Key(7), /*incarnation=*/99);
  channel_.deaf.insert(Key(1));
  channel_.on_wait = [&] {
    if (channel_.Elapsed() > 0.5) channel_.deaf.erase(Key(1));  // discovery done
    for (; answered_ < channel_.sent.size(); ++answered_) {
      channel_.Answer(channel_.sent[answered_], Key(7), 7);  // only counts if sent to Key(7)
      channel_.Answer(channel_.sent[answered_], Key(1), 1);
    }
  };
  DdsEvaluator evaluator(&channel_, scenario_.system, options_);
  EXPECT_EQ(evaluator.Evaluate({Query(true)})[0].iterations, 1) << "sent to the holder";
  EXPECT_EQ(evaluator.stats().reassigned, 0);
}

TEST_F(FleetScheduler, OnlyAcceptedWorkersAreUsed) {
  options_.accepted_workers = {"solver-a"};
  channel_.Status("solver-x", WorkerRole::kSolver, "", Key(7));  // a stranger, first
  channel_.Status("solver-a", WorkerRole::kSolver, "", Key(1));
  AnswerAddressed({{"solver-a", {Key(1), 1}}, {"solver-x", {Key(7), 7}}});
  DdsEvaluator evaluator(&channel_, scenario_.system, options_);
  EXPECT_FALSE(evaluator.WaitForWorkers(2, 1.0)) << "the stranger does not count";
  for (int i = 0; i < 3; ++i) EXPECT_EQ(evaluator.Evaluate({Query(true, i)})[0].iterations, 1);
  for (const SolveRequestMessage& r : channel_.sent) EXPECT_EQ(r.worker_id, "solver-a");
}

TEST_F(FleetScheduler, RogueDuplicateAndForeignResultsDoNotCount) {
  channel_.Status("solver-a", WorkerRole::kSolver, "", Key(1));
  channel_.on_wait = [&] {
    for (; answered_ < channel_.sent.size(); ++answered_) {
      SolveRequestMessage r = channel_.sent[answered_];
      channel_.Answer(r, Key(7), 7);           // a participant it was not sent to
      channel_.Answer(r, Key(1), 5, "other");  // another plan's
      SolveRequestMessage never = r;
      never.request_id = 1000;  // a request never sent
      channel_.Answer(never, Key(1), 8);
      channel_.Answer(r, Key(1), 1);  // the real answer
      channel_.Answer(r, Key(1), 2);  // and again
    }
  };
  DdsEvaluator evaluator(&channel_, scenario_.system, options_);
  EXPECT_EQ(evaluator.Evaluate({Query(true)})[0].iterations, 1);
  // The duplicate is read with the next expansion's results.
  channel_.on_wait = nullptr;
  channel_.Answer(channel_.sent[0], Key(1), 2);
  AnswerAddressed({{"solver-a", {Key(1), 3}}});
  answered_ = channel_.sent.size();
  EXPECT_EQ(evaluator.Evaluate({Query(true, 1)})[0].iterations, 3);
  EXPECT_EQ(evaluator.stats().rejected, 2) << "the stranger's and the never-sent one";
  EXPECT_EQ(evaluator.stats().duplicates, 2);
}

TEST_F(FleetScheduler, TheCacheAnswersARepeatedQueryUntilItIsTrimmed) {
  options_.cache_entries = 2;
  channel_.Status("solver-a", WorkerRole::kSolver, "", Key(1));
  AnswerAddressed({{"solver-a", {Key(1), 1}}});
  DdsEvaluator evaluator(&channel_, scenario_.system, options_);
  for (int i = 0; i < 3; ++i) evaluator.Evaluate({Query(true, i)});
  ASSERT_EQ(channel_.sent.size(), 3u);
  evaluator.Evaluate({Query(true, 2)});  // still cached
  EXPECT_EQ(channel_.sent.size(), 3u);
  EXPECT_EQ(evaluator.stats().speculative_hits, 1);
  evaluator.Evaluate({Query(true, 0)});  // the oldest, trimmed: solved again
  EXPECT_EQ(channel_.sent.size(), 4u);
}

TEST_F(FleetScheduler, IdleWorkersSolveAheadAndUnstartedGuessesAreDropped) {
  options_.max_speculative = 8;
  channel_.Status("solver-a", WorkerRole::kSolver, "", Key(1));
  channel_.Status("solver-b", WorkerRole::kSolver, "", Key(2));
  // Solved answers (a posture of the right shape, no contacts), so that follow-ups are asked.
  channel_.on_wait = [&] {
    for (; answered_ < channel_.sent.size(); ++answered_) {
      const SolveRequestMessage& r = channel_.sent[answered_];
      channel_.Answer(r, r.worker_id == "solver-a" ? Key(1) : Key(2), 1);
      channel_.results.back().value.result.status = InverseStanceStatus::kSolved;
      channel_.results.back().value.result.q = scenario_.start_configuration;
    }
  };
  int asked = 0;
  EvaluationHints hints;
  hints.next_cost = 1.0;
  hints.follow_up = [&](size_t, const InverseStanceResult&) {
    FollowUp f;
    f.cost = 0.5;  // cheaper than the queue: it is expanded next
    if (asked++ == 0) f.queries = {Query(true, 10), Query(true, 11), Query(true, 12)};
    return f;
  };
  DdsEvaluator evaluator(&channel_, scenario_.system, options_);
  EXPECT_TRUE(evaluator.Evaluate({Query(true, 0)}, hints)[0].solved());
  EXPECT_EQ(evaluator.stats().speculative, 3);
  ASSERT_EQ(channel_.sent.size(), 3u) << "the two idle workers took a guess each";
  // The planner asks one guess: it is answered by the solve under way, not sent again, and
  // the guess no worker started is forgotten.
  EXPECT_TRUE(evaluator.Evaluate({Query(true, 10)}, hints)[0].solved());
  EXPECT_EQ(evaluator.stats().speculative_hits, 1);
  EXPECT_EQ(channel_.sent.size(), 3u);
  for (const SolveRequestMessage& r : channel_.sent)
    EXPECT_NE(r.query.weights.joint, 13.0) << "the dropped guess was never sent";
}

TEST_F(FleetScheduler, NoWorkerForTheWorkerWaitIsAnError) {
  DdsEvaluator evaluator(&channel_, scenario_.system, options_);
  EXPECT_THROW(evaluator.Evaluate({Query(true)}), transport::TransportError);
  EXPECT_GE(channel_.Elapsed(), options_.worker_wait_s);
  EXPECT_LT(channel_.Elapsed(), options_.worker_wait_s + 0.5);
  EXPECT_FALSE(evaluator.WaitForWorkers(1, 2.0));
}

TEST_F(FleetScheduler, TheRunsDeadlineAnswersWhatIsStillOutAsATimeLimit) {
  channel_.Status("solver-a", WorkerRole::kSolver, "", Key(1));  // never answers
  DdsEvaluator evaluator(&channel_, scenario_.system, options_);
  EvaluationHints hints;
  hints.deadline = channel_.now + std::chrono::milliseconds(2500);
  const auto r = evaluator.Evaluate({Query(true)}, hints);
  EXPECT_EQ(r[0].status, InverseStanceStatus::kTimeLimit);
  EXPECT_GE(channel_.Elapsed(), 2.5);
  EXPECT_LT(channel_.Elapsed(), 3.0);
}

// Look-ahead down the queue (queued_look_ahead): the next stances' expansions go to workers the
// expansion leaves idle, after its own requests, in queue order; a later expansion that asks
// them is answered from there; without the option nothing is solved ahead.
TEST_F(FleetScheduler, IdleWorkersSolveTheQueuedStancesExpansionsInQueueOrder) {
  for (int stances : {0, 2}) {
    FakeChannel channel;
    options_.queued_look_ahead = stances;
    channel.Status("solver-a", WorkerRole::kSolver, "", Key(1));
    channel.Status("solver-b", WorkerRole::kSolver, "", Key(2));
    channel.Status("solver-c", WorkerRole::kSolver, "", Key(3));
    size_t answered = 0;
    channel.on_wait = [&] {
      for (; answered < channel.sent.size(); ++answered) {
        const SolveRequestMessage& r = channel.sent[answered];
        channel.Answer(r, Key(static_cast<uint8_t>(r.worker_id.back() - 'a' + 1)), 1);
      }
    };
    int listed = 0;
    EvaluationHints hints;
    hints.next_cost = 1.0;
    hints.queued = [&](size_t k) -> std::optional<FollowUp> {
      ++listed;
      if (k >= 3) return std::nullopt;
      return FollowUp{1.0 + static_cast<double>(k), {Query(true, 20 + 2.0 * k)}};
    };
    DdsEvaluator evaluator(&channel, scenario_.system, options_);
    ASSERT_TRUE(evaluator.WaitForWorkers(3, 1.0));
    evaluator.Evaluate({Query(true, 0)}, hints);
    if (stances == 0) {
      EXPECT_EQ(listed, 0);
      EXPECT_EQ(channel.sent.size(), 1u);
      continue;
    }
    // The expansion's own query first, then the first two queued stances' (the third is past
    // the option's two), one idle worker each.
    ASSERT_EQ(channel.sent.size(), 3u);
    EXPECT_EQ(channel.sent[0].query.weights.joint, 1.0);
    EXPECT_EQ(channel.sent[1].query.weights.joint, 21.0);
    EXPECT_EQ(channel.sent[2].query.weights.joint, 23.0);
    EXPECT_EQ(evaluator.stats().speculative, 2);
    // The next expansion is the first queued stance's: answered without a new request.
    evaluator.Evaluate({Query(true, 20)}, EvaluationHints{});
    EXPECT_EQ(evaluator.stats().speculative_hits, 1);
    EXPECT_EQ(channel.sent.size(), 3u);
  }
}

// Deeper guesses (look_ahead_depth): the answer to a guess of the cheapest child's expansion
// leads to a guess of the stance it yields (FollowUp::next); depth 1 stops at the child.
TEST_F(FleetScheduler, AGuessedAnswerLeadsToAGuessOneStanceFurther) {
  for (int depth : {1, 2}) {
    FakeChannel channel;
    options_.max_speculative = 8;
    options_.look_ahead_depth = depth;
    channel.Status("solver-a", WorkerRole::kSolver, "", Key(1));
    channel.Status("solver-b", WorkerRole::kSolver, "", Key(2));
    size_t answered = 0;
    channel.on_wait = [&] {
      for (; answered < channel.sent.size(); ++answered) {
        const SolveRequestMessage& r = channel.sent[answered];
        channel.Answer(r, r.worker_id == "solver-a" ? Key(1) : Key(2), 1);
        channel.results.back().value.result.status = InverseStanceStatus::kSolved;
        channel.results.back().value.result.q = scenario_.start_configuration;
      }
    };
    int deeper = 0;
    EvaluationHints hints;
    hints.next_cost = 1.0;
    hints.follow_up = [&](size_t, const InverseStanceResult&) {
      FollowUp f;
      f.cost = 0.5;
      f.queries = {Query(true, 10)};
      f.next = [&](size_t, const InverseStanceResult&) {
        ++deeper;
        return FollowUp{0.4, {Query(true, 30)}, {}};
      };
      return f;
    };
    DdsEvaluator evaluator(&channel, scenario_.system, options_);
    ASSERT_TRUE(evaluator.WaitForWorkers(2, 1.0));
    evaluator.Evaluate({Query(true, 0)}, hints);
    // The child's guess is under way; it is answered while the next expansion (whose own
    // answers lead nowhere cheaper) runs, and leads one stance further only with depth 2.
    EvaluationHints later;
    later.next_cost = 1.0;
    later.follow_up = [](size_t, const InverseStanceResult&) {
      return FollowUp{std::numeric_limits<double>::infinity(), {}, {}};
    };
    evaluator.Evaluate({Query(true, 1)}, later);
    std::vector<double> sent;
    for (const SolveRequestMessage& r : channel.sent) sent.push_back(r.query.weights.joint);
    if (depth == 1) {
      EXPECT_EQ(deeper, 0);
      EXPECT_EQ(std::count(sent.begin(), sent.end(), 31.0), 0);
    } else {
      EXPECT_EQ(deeper, 1);
      EXPECT_EQ(std::count(sent.begin(), sent.end(), 31.0), 1) << "the grandchild's guess";
    }
    EXPECT_EQ(std::count(sent.begin(), sent.end(), 11.0), 1) << "the child's guess, once";
  }
}

}  // namespace
}  // namespace mcsp

// What mcsp-fleet lists, from the statuses it reads: the latest status of each live worker, a
// worker that left (disposed) or was lost (no writers) gone, plans likewise; the table aligned
// on ids and hosts of any length.
#include "coordinator/fleet_roster.h"

#include <gtest/gtest.h>

#include <string>

namespace mcsp {
namespace {

using transport::InstanceState;
using transport::Received;
using transport::WorkerRole;
using transport::WorkerStatusMessage;

Received<WorkerStatusMessage> Status(const std::string& id, WorkerRole role, uint32_t in_flight,
                                     InstanceState state = InstanceState::kAlive) {
  Received<WorkerStatusMessage> r;
  r.value.worker_id = id;
  r.value.role = role;
  r.value.robot = role == WorkerRole::kAgent ? "hrp2" : "";
  r.value.capacity = 1;
  r.value.in_flight = in_flight;
  r.value.host = "host-a";
  r.value.pid = 4242;
  r.value.incarnation = 0xabcdefULL;
  r.value.solved = 7;
  r.state = state;
  r.valid_data = state == InstanceState::kAlive;
  return r;
}

TEST(FleetRoster, KeepsTheLatestStatusOfEachLiveWorker) {
  FleetRoster roster;
  EXPECT_EQ(roster.Table(), "no workers\n");
  roster.Update(Status("solver-1", WorkerRole::kSolver, 0));
  roster.Update(Status("agent-hrp2", WorkerRole::kAgent, 0));
  roster.Update(Status("solver-1", WorkerRole::kSolver, 1));  // busy now
  ASSERT_EQ(roster.Workers().size(), 2u);
  EXPECT_EQ(roster.Workers()[0].worker_id, "agent-hrp2");  // by id
  EXPECT_EQ(roster.Workers()[1].in_flight, 1u);
  const std::string table = roster.Table();
  EXPECT_NE(table.find("solver-1    solver  -      host-a     4242        1/1         7  "
                       "0000000000abcdef\n"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("agent-hrp2  agent   hrp2   host-a"), std::string::npos) << table;
  EXPECT_NE(table.find("2 workers, 0 plans\n"), std::string::npos) << table;
}

TEST(FleetRoster, AWorkerThatLeftOrWasLostIsGone) {
  FleetRoster roster;
  roster.Update(Status("solver-1", WorkerRole::kSolver, 0));
  roster.Update(Status("solver-2", WorkerRole::kSolver, 0));
  roster.Update(Status("solver-1", WorkerRole::kSolver, 0, InstanceState::kDisposed));
  roster.Update(Status("solver-2", WorkerRole::kSolver, 0, InstanceState::kNoWriters));
  EXPECT_TRUE(roster.Workers().empty());
  EXPECT_EQ(roster.Table(), "no workers\n");
}

TEST(FleetRoster, RunningPlansAreListedUntilDisposed) {
  FleetRoster roster;
  roster.Update(Status("solver-1", WorkerRole::kSolver, 1));
  Received<transport::PlanProgressMessage> p;
  p.value.plan_id = "terrain-1";
  p.value.expansions = 12;
  p.value.solves = 40;
  p.value.elapsed_s = 3.25;
  roster.Update(p);
  EXPECT_NE(roster.Table().find("plan terrain-1: 12 expansions, tree 0, queue 0, 40 solves, "
                                "best cost 0.000, 3.2 s\n"),
            std::string::npos)
      << roster.Table();
  EXPECT_NE(roster.Table().find("1 worker, 1 plan\n"), std::string::npos) << roster.Table();
  p.state = InstanceState::kDisposed;
  p.valid_data = false;
  roster.Update(p);
  EXPECT_TRUE(roster.Plans().empty());
}

}  // namespace
}  // namespace mcsp

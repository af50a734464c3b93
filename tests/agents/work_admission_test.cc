// A plan is its id and the participant that published it; what any one participant can make a
// worker hold is bounded, and each cause of a refusal is logged once.
#include "agents/work_admission.h"

#include <gtest/gtest.h>

namespace mcsp {
namespace {

using transport::PeerKey;

PeerKey Peer(uint8_t n) {
  PeerKey k;
  k.bytes[0] = n;
  k.bytes[11] = 0xab;
  return k;
}

PlanKey Plan(uint8_t peer, const std::string& id) { return PlanKey{Peer(peer), id}; }

TEST(WorkAdmission, TheSameIdFromTwoParticipantsIsTwoPlans) {
  EXPECT_FALSE(Plan(1, "p") == Plan(2, "p"));
  EXPECT_TRUE(Plan(1, "p") < Plan(2, "p") || Plan(2, "p") < Plan(1, "p"));
  WorkAdmission a;
  EXPECT_EQ(a.AdmitPlan(Plan(1, "p")), Admission::kAccepted);
  EXPECT_EQ(a.AdmitPlan(Plan(2, "p")), Admission::kAccepted);
  EXPECT_EQ(a.PlansOf(Peer(1)), 1u);
  EXPECT_EQ(a.AdmitPlan(Plan(1, "p")), Admission::kAccepted);  // again: counted once
  EXPECT_EQ(a.PlansOf(Peer(1)), 1u);
  a.EndPlan(Plan(2, "p"));
  EXPECT_EQ(a.PlansOf(Peer(2)), 0u);
  EXPECT_EQ(a.PlansOf(Peer(1)), 1u);
}

TEST(WorkAdmission, PlansPerPublisherAreBounded) {
  AdmissionLimits l;
  l.max_plans_per_publisher = 2;
  WorkAdmission a(l);
  EXPECT_EQ(a.AdmitPlan(Plan(1, "a")), Admission::kAccepted);
  EXPECT_EQ(a.AdmitPlan(Plan(1, "b")), Admission::kAccepted);
  EXPECT_EQ(a.AdmitPlan(Plan(1, "c")), Admission::kOverLimit);
  EXPECT_EQ(a.AdmitPlan(Plan(2, "c")), Admission::kAccepted) << "another publisher is not";
  a.EndPlan(Plan(1, "a"));
  EXPECT_EQ(a.AdmitPlan(Plan(1, "c")), Admission::kAccepted);
  a.EndPlan(Plan(1, "never"));  // ending what was never taken on changes nothing
  EXPECT_EQ(a.PlansOf(Peer(1)), 2u);
}

TEST(WorkAdmission, QueuedRequestsAreBoundedPerPlanPerPublisherAndInAll) {
  AdmissionLimits l;
  l.max_queued_per_plan = 3;
  l.max_queued_per_publisher = 4;
  l.max_queued = 6;
  WorkAdmission a(l);
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(a.AdmitRequest(Plan(1, "p")), Admission::kAccepted);
    a.Queued(Plan(1, "p"));
  }
  EXPECT_EQ(a.AdmitRequest(Plan(1, "p")), Admission::kOverLimit);  // the plan is full
  EXPECT_EQ(a.AdmitRequest(Plan(2, "p")), Admission::kAccepted) << "another's plan p is not";
  ASSERT_EQ(a.AdmitRequest(Plan(1, "q")), Admission::kAccepted);
  a.Queued(Plan(1, "q"));
  EXPECT_EQ(a.AdmitRequest(Plan(1, "r")), Admission::kOverLimit);  // the publisher is full
  EXPECT_EQ(a.QueuedFor(Peer(1)), 4u);
  a.Queued(Plan(2, "r"));
  a.Queued(Plan(3, "s"));
  EXPECT_EQ(a.AdmitRequest(Plan(4, "t")), Admission::kOverLimit);  // the worker is full
  a.Dequeued(Plan(1, "p"));
  EXPECT_EQ(a.QueuedFor(Peer(1)), 3u);
  EXPECT_EQ(a.AdmitRequest(Plan(1, "p")), Admission::kAccepted);
  EXPECT_EQ(a.AdmitRequest(Plan(4, "t")), Admission::kAccepted);
}

TEST(WorkAdmission, AnUnknownSenderIsRefused) {
  WorkAdmission a;
  EXPECT_EQ(a.AdmitPlan(PlanKey{PeerKey{}, "p"}), Admission::kUnknownPeer);
  EXPECT_EQ(a.PlansOf(PeerKey{}), 0u);
  EXPECT_EQ(a.AdmitRequest(PlanKey{PeerKey{}, "p"}), Admission::kUnknownPeer);
}

TEST(WorkAdmission, EachCauseIsLoggedOnceAndTheMemoryOfCausesIsBounded) {
  AdmissionLimits l;
  l.max_log_causes = 3;
  WorkAdmission a(l);
  EXPECT_TRUE(a.FirstTime("x"));
  EXPECT_FALSE(a.FirstTime("x"));
  EXPECT_TRUE(a.FirstTime("y"));
  EXPECT_TRUE(a.FirstTime("z"));
  EXPECT_TRUE(a.FirstTime("w"));  // past the bound the memory starts again
  EXPECT_FALSE(a.FirstTime("w"));
}

TEST(WorkAdmission, PeerNamesAreTheGuidPrefixInHex) {
  EXPECT_EQ(transport::PeerName(Peer(1)), "0100000000000000000000ab");
}

}  // namespace
}  // namespace mcsp

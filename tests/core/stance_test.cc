// Contacts, stances and adjacency (Definitions 1-3) on a small system: ground, a free-base
// robot with two surfaces on different bodies, and a cube.
#include "core/stance.h"

#include <gtest/gtest.h>

#include "core/adjacency.h"
#include "core/error.h"
#include "core/robot_system.h"
#include "tests/core/test_robots.h"

namespace mcsp {
namespace {

Surface Square(const std::string& name, int robot, int body) {
  Surface s;
  s.name = name;
  s.robot = robot;
  s.body = body;
  s.polygon = {{-0.1, -0.1}, {0.1, -0.1}, {0.1, 0.1}, {-0.1, 0.1}};
  return s;
}

RobotModel Ground() {
  Body b;
  b.name = "ground";
  return RobotModel("ground", RobotKind::kEnvironment, {b});
}

// Robots: 0 ground, 1 branchy, 2 cube. Surfaces listed out of robot order on purpose.
RobotSystem MakeSystem() {
  std::vector<RobotModel> robots{Ground(), testing::MakeBranchyFreeBase(), testing::MakeCube()};
  std::vector<Surface> s{Square("top", 2, 0),  Square("floor", 0, 0), Square("floor2", 0, 0),
                         Square("hand", 1, 3), Square("foot", 1, 6),  Square("back", 1, 6)};
  return RobotSystem(std::move(robots), std::move(s));
}

TEST(RobotSystem, SurfacesSortedByRobotAndFoundByName) {
  const RobotSystem sys = MakeSystem();
  EXPECT_EQ(sys.SurfaceName(0), "ground/floor");
  EXPECT_EQ(sys.SurfaceName(1), "ground/floor2");
  EXPECT_EQ(*sys.FindSurface("cube/top"), 5);
  EXPECT_FALSE(sys.FindSurface("cube/nope").has_value());
  EXPECT_FALSE(sys.FindSurface("nope").has_value());
}

TEST(Contact, OrderingRulesOfDefinitionOne) {
  const RobotSystem sys = MakeSystem();
  const int floor = *sys.FindSurface("ground/floor");
  const int hand = *sys.FindSurface("branchy/hand");
  const int foot = *sys.FindSurface("branchy/foot");
  const int top = *sys.FindSurface("cube/top");
  bool swapped = false;
  // Environment always second: r2 <= r1.
  SurfacePair p = sys.MakePair(floor, hand, &swapped);
  EXPECT_TRUE(swapped);
  EXPECT_EQ(p.r1, 1);
  EXPECT_EQ(p.r2, 0);
  EXPECT_EQ(p.s1, hand);
  EXPECT_EQ(sys.MakePair(hand, floor), p);
  // Cube (robot 2) before branchy (robot 1).
  p = sys.MakePair(hand, top);
  EXPECT_EQ(p.r1, 2);
  EXPECT_EQ(p.s2, hand);
  // Same robot, different bodies: s2 < s1.
  p = sys.MakePair(hand, foot);
  EXPECT_EQ(p.r1, p.r2);
  EXPECT_GT(p.s1, p.s2);
  // Environment-environment, same body, same surface: not contacts, each for its reason.
  const int floor2 = *sys.FindSurface("ground/floor2");
  const int back = *sys.FindSurface("branchy/back");
  EXPECT_TRUE(sys.CheckContactPair(hand, floor).possible());
  EXPECT_EQ(sys.CheckContactPair(floor, floor2).status, ContactPairStatus::kBothEnvironment);
  EXPECT_EQ(sys.CheckContactPair(foot, back).status, ContactPairStatus::kSameBody);
  EXPECT_EQ(sys.CheckContactPair(foot, foot).status, ContactPairStatus::kSameSurface);
  EXPECT_NE(sys.CheckContactPair(foot, back).message.find("both surfaces are on body"),
            std::string::npos);
  EXPECT_THROW(sys.MakePair(floor, floor2), InputError);
  EXPECT_THROW(sys.MakePair(foot, *sys.FindSurface("branchy/back")), InputError);
  EXPECT_THROW(sys.MakePair(foot, foot), InputError);
}

TEST(RobotSystem, CandidatePairsHonourSelfContactAndPatterns) {
  RobotSystem sys = MakeSystem();
  // 2 floors x (hand, foot, back, top) = 8, hand-top, foot-top, back-top = 3; no self contact.
  EXPECT_EQ(sys.CandidatePairs().size(), 11u);
  sys.SetSelfContact(1, SelfContact::kAllowed);
  // hand-foot and hand-back (foot-back share a body).
  EXPECT_EQ(sys.CandidatePairs().size(), 13u);

  std::vector<Surface> s{Square("floor", 0, 0), Square("hand", 1, 3), Square("foot", 1, 6),
                         Square("top", 2, 0)};
  s[1].contact_with = {"cube/*"};  // the hand only touches the cube
  s[3].contact_with = {"branchy/h?nd", "ground/*"};
  RobotSystem restricted({Ground(), testing::MakeBranchyFreeBase(), testing::MakeCube()}, s);
  std::vector<std::string> names;
  for (const SurfacePair& p : restricted.CandidatePairs()) names.push_back(restricted.PairName(p));
  EXPECT_EQ(names,
            (std::vector<std::string>{"branchy/foot on ground/floor", "cube/top on ground/floor",
                                      "cube/top on branchy/hand"}));
}

TEST(RobotSystem, RejectsBadInput) {
  std::vector<Surface> s{Square("floor", 0, 0), Square("floor", 0, 0)};
  EXPECT_THROW(RobotSystem({Ground()}, s), InputError);
  s = {Square("floor", 0, 3)};
  EXPECT_THROW(RobotSystem({Ground()}, s), InputError);
  s = {Square("floor", 0, 0)};
  s[0].friction = -0.5;
  EXPECT_THROW(RobotSystem({Ground()}, s), InputError);
  // Environment after a robot.
  EXPECT_THROW(RobotSystem({testing::MakeCube(), Ground()}, {}), InputError);
}

TEST(Stance, SortedUniqueAndImmutableOperations) {
  const RobotSystem sys = MakeSystem();
  const int floor = *sys.FindSurface("ground/floor");
  const Contact hand{sys.MakePair(*sys.FindSurface("branchy/hand"), floor), {0.1, 0.2, 0.3}};
  const Contact foot{sys.MakePair(*sys.FindSurface("branchy/foot"), floor), {-0.1, 0, 0}};
  const Stance sigma({foot, hand});
  EXPECT_EQ(sigma.size(), 2u);
  EXPECT_TRUE(sigma.contacts()[0].pair < sigma.contacts()[1].pair);
  EXPECT_NEAR(sigma.Find(hand.pair)->placement.theta, 0.3, 0);
  EXPECT_THROW(Stance({hand, hand}), InputError);
  EXPECT_THROW(sigma.With(hand), InputError);
  const Stance fewer = sigma.Without(hand.pair);
  EXPECT_EQ(fewer.size(), 1u);
  EXPECT_EQ(sigma.size(), 2u);
  EXPECT_THROW(fewer.Without(hand.pair), InputError);
  EXPECT_TRUE(fewer.With(hand).pairs() == sigma.pairs());
}

TEST(Adjacency, RemovalsAndAdditionClasses) {
  const RobotSystem sys = MakeSystem();
  const int floor = *sys.FindSurface("ground/floor");
  const SurfacePair hand = sys.MakePair(*sys.FindSurface("branchy/hand"), floor);
  const SurfacePair foot = sys.MakePair(*sys.FindSurface("branchy/foot"), floor);
  const Stance sigma({Contact{hand, {}}, Contact{foot, {}}});
  const Adjacency adj(sys.CandidatePairs(), {});
  // card Adj-(sigma) = card(sigma).
  const auto removals = adj.Removals(sigma);
  ASSERT_EQ(removals.size(), 2u);
  for (const Stance& s : removals) EXPECT_EQ(s.size(), 1u);
  // Adj+(sigma)/~sigma: every candidate pair but the two in sigma.
  const auto classes = adj.AdditionClasses(sigma);
  EXPECT_EQ(classes.size(), sys.CandidatePairs().size() - 2);
  for (const SurfacePair& p : classes) EXPECT_FALSE(sigma.Contains(p));
  // A persistent contact is never removed.
  const Adjacency held(sys.CandidatePairs(), {hand});
  const auto removable = held.RemovableContacts(sigma);
  ASSERT_EQ(removable.size(), 1u);
  EXPECT_EQ(removable[0], foot);
  EXPECT_TRUE(held.IsPersistent(hand));
}

}  // namespace
}  // namespace mcsp

// Screening before any NLP, on the hill of biped_terrain: far patches are out of reach of a
// sole while the other sole stays on the first patch, the next patch is not; lifting the only
// foot left leaves the humanoid without support; lifting one of two does not.
#include "solver/candidate_screen.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "io/scenario_loader.h"

namespace mcsp {
namespace {

class CandidateScreen : public ::testing::Test {
 protected:
  void SetUp() override {
    sc_ =
        LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/biped_terrain.pbtxt").scenario;
  }
  SurfacePair Pair(const std::string& a, const std::string& b) const {
    const int s1 = *sc_.system.FindSurface(a), s2 = *sc_.system.FindSurface(b);
    return {sc_.system.surface(s1).robot, s1, sc_.system.surface(s2).robot, s2};
  }
  InverseStanceQuery Base() const {
    InverseStanceQuery q;
    q.stance = sc_.start_stance;
    q.warm_start = sc_.start_configuration;
    q.component = {1};
    return q;
  }
  Scenario sc_;
};

TEST_F(CandidateScreen, FarPatchesAreOutOfReachTheNextOneIsNot) {
  InverseStanceQuery q = Base();
  q.type = QueryType::kType3;
  // From one foot on p1 (the other lifted), the sole can reach p2 but not p7, 4 m away.
  q.stance = sc_.start_stance.Without(Pair("hrp2/r_sole", "hill/p1"));
  q.added = Pair("hrp2/r_sole", "hill/p2");
  EXPECT_EQ(ScreenQuery(sc_.system, q).reason, ScreenReason::kWorthSolving);
  q.added = Pair("hrp2/r_sole", "hill/p7");
  EXPECT_EQ(ScreenQuery(sc_.system, q).reason, ScreenReason::kOutOfReach);
}

TEST_F(CandidateScreen, TheLastFootCannotBeLifted) {
  InverseStanceQuery q = Base();
  q.type = QueryType::kType2;
  q.removed = Pair("hrp2/r_sole", "hill/p1");
  EXPECT_EQ(ScreenQuery(sc_.system, q).reason, ScreenReason::kWorthSolving);
  q.stance = sc_.start_stance.Without(Pair("hrp2/l_sole", "hill/p1"));
  EXPECT_EQ(ScreenQuery(sc_.system, q).reason, ScreenReason::kNoForcePath);
}

}  // namespace
}  // namespace mcsp

namespace mcsp {
namespace {

// A fingertip resting on one patch of the ball cannot also rest on another: a plane touches a
// sphere at one point.
TEST(CandidateScreenBall, AFingertipOnThePatchOfABallTakesNoSecondPatch) {
  const Scenario sc =
      LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/dexterous_ball.pbtxt").scenario;
  const Contact& held = sc.start_stance.contacts().front();  // a fingertip on a patch
  InverseStanceQuery q;
  q.type = QueryType::kType3;
  q.stance = sc.start_stance;
  q.warm_start = sc.start_configuration;
  q.component = {held.pair.r1, held.pair.r2};
  const int other = held.pair.s2 + 1 < static_cast<int>(sc.system.surfaces().size()) &&
                            sc.system.surface(held.pair.s2 + 1).robot == held.pair.r2
                        ? held.pair.s2 + 1
                        : held.pair.s2 - 1;
  q.added = {held.pair.r1, held.pair.s1, held.pair.r2, other};
  EXPECT_EQ(ScreenQuery(sc.system, q).reason, ScreenReason::kNotCoplanar)
      << sc.system.PairName(q.added);
}

}  // namespace
}  // namespace mcsp

namespace mcsp {
namespace {

// box_turn: a carried box goes only where the contacts it keeps let it.
class CandidateScreenBox : public ::testing::Test {
 protected:
  void SetUp() override {
    sc_ = LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/box_turn.pbtxt").scenario;
  }
  SurfacePair Pair(const std::string& a, const std::string& b) const {
    return sc_.system.MakePair(*sc_.system.FindSurface(a), *sc_.system.FindSurface(b));
  }
  Contact Held(const std::string& hand, const std::string& face) const {
    return {Pair(hand, face), {}};
  }
  InverseStanceQuery Add(const Stance& stance, const std::string& a, const std::string& b) const {
    InverseStanceQuery q;
    q.type = QueryType::kType3;
    q.stance = stance;
    q.warm_start = sc_.start_configuration;
    q.component = {*sc_.system.FindRobot("box"), *sc_.system.FindRobot("hrp2")};
    q.added = Pair(a, b);
    return q;
  }
  Scenario sc_;
};

TEST_F(CandidateScreenBox, ABoxRestingOnTheCounterCannotTakeAnotherFace) {
  // Resting on the worktop on its marked face, the box is fixed: no other face can reach it.
  const Stance& resting = sc_.start_stance;
  for (const char* face : {"box/top", "box/px"})
    EXPECT_EQ(ScreenQuery(sc_.system, Add(resting, face, "counter/worktop")).reason,
              ScreenReason::kOutOfReach)
        << face;
  // A hand can still come.
  EXPECT_TRUE(ScreenQuery(sc_.system, Add(resting, "hrp2/r_hand", "box/my")).worth_solving());
}

TEST_F(CandidateScreenBox, AHeldBoxReachesNoFartherThanTheCarriersChain) {
  // Squeezed between the palms and lifted off the worktop.
  const Stance held = sc_.start_stance.Without(Pair("box/marked", "counter/worktop"))
                          .With(Held("hrp2/r_hand", "box/my"))
                          .With(Held("hrp2/l_hand", "box/py"));
  InverseStanceQuery q = Add(held, "box/px", "counter/worktop");
  EXPECT_EQ(ScreenQuery(sc_.system, q).reason, ScreenReason::kWorthSolving);
  // The same hold 6 m further back (robot and box moved together): the worktop's centre, 6.5 m
  // from the soles, less the worktop's 1.4 m radius, is beyond the chain from sole to palm.
  for (const char* robot : {"box", "hrp2"}) q.warm_start[*sc_.system.FindRobot(robot)][0] -= 6.0;
  EXPECT_EQ(ScreenQuery(sc_.system, q).reason, ScreenReason::kOutOfReach);
}

}  // namespace
}  // namespace mcsp

namespace mcsp {
namespace {

// The surface index leaves out only environment partners the screen refuses by reach, on the
// hill of biped_terrain and on a field of 100 stepping stones (generated at build time), from
// the start and from seeded postures and stances around it; and on the field it leaves out
// most of them.
void ExpectPartnersInReachAreASuperset(const std::string& file, int* left_out, int* kept) {
  const Scenario sc = LoadScenarioFile(file).scenario;
  const RobotSystem& sys = sc.system;
  const SurfaceIndex index(sys);
  const int robot = *sys.FindRobot("hrp2");
  const std::vector<SurfacePair> candidates = sys.CandidatePairs();
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> shift(-0.8, 0.8), noise(-0.3, 0.3);
  for (int sample = 0; sample < 12; ++sample) {
    SystemConfiguration q = sc.start_configuration;
    if (sample > 0) {
      Eigen::VectorXd& x = q[static_cast<size_t>(robot)];
      x[0] += 2.0 * shift(rng);
      x[1] += shift(rng);
      for (int k = 7; k < x.size(); ++k) x[k] += noise(rng);
    }
    std::vector<Stance> stances = {sc.start_stance};
    for (const Contact& c : sc.start_stance.contacts())
      stances.push_back(sc.start_stance.Without(c.pair));
    for (const Stance& stance : stances) {
      for (const char* sole : {"hrp2/r_sole", "hrp2/l_sole"}) {
        const int s = *sys.FindSurface(sole);
        const std::optional<std::vector<int>> partners =
            EnvironmentPartnersInReach(sys, index, s, stance, q);
        ASSERT_TRUE(partners.has_value());
        for (const SurfacePair& p : candidates) {
          if (p.s1 != s && p.s2 != s) continue;
          if (stance.Contains(p)) continue;
          const int e = p.s1 == s ? p.s2 : p.s1;
          if (std::binary_search(partners->begin(), partners->end(), e)) {
            ++*kept;
            continue;
          }
          ++*left_out;
          InverseStanceQuery query;
          query.type = QueryType::kType3;
          query.stance = stance;
          query.warm_start = q;
          query.component = {robot};
          query.added = p;
          EXPECT_EQ(ScreenQuery(sys, query).reason, ScreenReason::kOutOfReach)
              << file << ": sample " << sample << ", " << sys.PairName(p);
        }
      }
    }
  }
}

TEST(EnvironmentPartnersInReach, LeaveOutOnlyWhatTheScreenRefuses) {
  int left_out = 0, kept = 0;
  ExpectPartnersInReachAreASuperset(std::string(MCSP_SOURCE_DIR) + "/scenarios/biped_terrain.pbtxt",
                                    &left_out, &kept);
  EXPECT_GT(left_out, 0);
  left_out = kept = 0;
  ExpectPartnersInReachAreASuperset(
      std::string(MCSP_BINARY_DIR) + "/stepping_stones/stepping_stones_100.pbtxt", &left_out,
      &kept);
  EXPECT_GT(left_out, 4 * kept) << "left out " << left_out << ", kept " << kept;
}

TEST(EnvironmentPartnersInReach, ACarriedObjectHasNoBoundFromTheIndex) {
  const Scenario sc =
      LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/box_turn.pbtxt").scenario;
  const SurfaceIndex index(sc.system);
  EXPECT_FALSE(EnvironmentPartnersInReach(sc.system, index, *sc.system.FindSurface("box/px"),
                                          sc.start_stance, sc.start_configuration)
                   .has_value());
  EXPECT_TRUE(EnvironmentPartnersInReach(sc.system, index, *sc.system.FindSurface("hrp2/r_sole"),
                                         sc.start_stance, sc.start_configuration)
                  .has_value());
}

}  // namespace
}  // namespace mcsp

// Quasi-static motion between plan steps (issue 22), in one process: every transition of a
// planned scenario gets a motion whose every sample passes the independent checks, the moving
// contacts lift off and approach along the normal, and the motion is a pure function of the
// plan (solved twice, or in rounds of any size, it is the same).
#include "coordinator/plan_motion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "coordinator/best_first_stance_planner.h"
#include "coordinator/in_process_evaluator.h"
#include "core/error.h"
#include "io/plan_io.h"
#include "io/scenario_loader.h"

namespace mcsp {
namespace {

Scenario LoadScenario(const std::string& name) {
  return LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/" + name).scenario;
}

Plan PlanIt(const Scenario& sc) {
  const SolverOptions options = SolverOptionsFor(sc.options);
  InProcessEvaluator evaluator(sc.system, options);
  BestFirstStancePlanner planner(sc, &evaluator, options);
  PlannerRunOptions run;
  run.time_limit_s = 300;
  return planner.Run(run);
}

void PrintMotion(const std::string& name, const Plan& plan, const MotionRunStatistics& st) {
  int samples = 0;
  for (const TransitionMotion& m : plan.motion) samples += static_cast<int>(m.samples.size());
  const double duration = plan.motion.empty() || plan.motion.back().samples.empty()
                              ? 0.0
                              : plan.motion.back().samples.back().time_s;
  std::printf(
      "%s motion: %zu transitions, %d samples, %d solves in %d rounds, %.2f s of "
      "solves, %.2f s wall, %.1f s of motion, %d failed\n",
      name.c_str(), plan.motion.size(), samples, st.solves, st.rounds, st.solve_time_s,
      st.wall_time_s, duration, st.failed);
  for (const TransitionMotion& m : plan.motion) {
    if (!m.solved())
      std::printf("  transition %d-%d: %s %s\n", m.from_step, m.to_step, ToString(m.status),
                  m.message.c_str());
  }
}

// One plan and its motion for the tests below: biped_flat, solved in-process once.
class BipedFlatMotion : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new Scenario(LoadScenario("biped_flat.pbtxt"));
    plan_ = new Plan(PlanIt(*scenario_));
    ASSERT_EQ(plan_->status, PlanStatus::kSolved) << plan_->message;
    InProcessEvaluator evaluator(scenario_->system, SolverOptionsFor(scenario_->options));
    MotionRunStatistics st;
    plan_->motion = SolvePlanMotion(scenario_->system, *plan_, &evaluator, MotionOptions(),
                                    MotionRunOptions(), &st);
    plan_->motion_options = MotionOptions();
    PrintMotion("biped_flat", *plan_, st);
  }
  static void TearDownTestSuite() {
    delete plan_;
    delete scenario_;
  }
  static MotionValidationReport Check(const Plan& plan) {
    return ValidatePlanMotion(scenario_->system, plan, plan.motion_options,
                              SolverOptions().collision_margin);
  }
  // The first transition whose released contact lifts off.
  static size_t LiftingTransition() {
    const std::vector<TransitionProblem> t = TransitionsOf(scenario_->system, *plan_);
    for (size_t i = 0; i < t.size(); ++i)
      if (t[i].lift_off) return i;
    return t.size();
  }
  static Scenario* scenario_;
  static Plan* plan_;
};
Scenario* BipedFlatMotion::scenario_ = nullptr;
Plan* BipedFlatMotion::plan_ = nullptr;

TEST_F(BipedFlatMotion, EveryTransitionHasAMotionThatValidates) {
  ASSERT_EQ(plan_->motion.size(), plan_->steps.size() - 1);
  const MotionValidationReport r = Check(*plan_);
  EXPECT_EQ(r.failures, std::vector<std::string>{});
  EXPECT_LE(r.largest_step.joint, MotionOptions().max_joint_step * (1 + 1e-9));
  EXPECT_LE(r.largest_step.body, MotionOptions().max_body_step * (1 + 1e-9));
  std::printf("largest step %.4f rad %.4f m, clearance residual %.2e, min distance %.4f m\n",
              r.largest_step.joint, r.largest_step.body, r.max_clearance_residual,
              r.worst.min_distance);
  double t = -1.0;
  for (const TransitionMotion& m : plan_->motion) {
    ASSERT_TRUE(m.solved()) << m.message;
    EXPECT_GT(m.samples.back().time_s, t) << "every step of the walk takes time";
    t = m.samples.back().time_s;
  }
}

// The walk alternates: a removal (weight onto one foot, nothing lifts yet), then an addition
// (the released foot lifts off, swings, and sets down on its new place).
TEST_F(BipedFlatMotion, ASwingLiftsOffTravelsAndApproaches) {
  const std::vector<TransitionProblem> transitions = TransitionsOf(scenario_->system, *plan_);
  const size_t i = LiftingTransition();
  ASSERT_LT(i, transitions.size());
  const TransitionProblem& t = transitions[i];
  ASSERT_TRUE(t.approach.has_value()) << "the lifted foot is set down again";
  const TransitionMotion& m = plan_->motion[i];
  std::vector<MotionPhase> phases;
  for (const MotionSample& s : m.samples)
    if (phases.empty() || phases.back() != s.phase) phases.push_back(s.phase);
  EXPECT_EQ(phases, (std::vector<MotionPhase>{MotionPhase::kStep, MotionPhase::kLiftOff,
                                              MotionPhase::kTransfer, MotionPhase::kApproach,
                                              MotionPhase::kStep}));
  // The last lift-off sample is at the clearance; its foot over where it stood.
  double top = 0.0;
  for (const MotionSample& s : m.samples) {
    if (s.phase == MotionPhase::kLiftOff) {
      ASSERT_TRUE(s.clearance.has_value());
      EXPECT_EQ(s.clearance->pair, t.lift_off->pair);
      top = std::max(top, s.clearance->gap);
    }
    // The stance foot bears the weight throughout; the moving one carries nothing.
    if (s.phase != MotionPhase::kStep) {
      EXPECT_TRUE(s.force_stance.Contains(t.stance.contacts()[0].pair));
      EXPECT_FALSE(s.force_stance.Contains(t.lift_off->pair));
    }
  }
  EXPECT_DOUBLE_EQ(top, MotionOptions().clearance);
  // A pure weight shift has no lift-off or approach.
  const TransitionProblem& first = transitions[0];
  EXPECT_FALSE(first.lift_off.has_value());
  EXPECT_FALSE(first.approach.has_value());
}

// Transitions are independent: one solved alone (a plan of its two steps) gets the motion it
// gets among all the others, bit for bit; so the motion does not depend on how rounds are
// batched or on how many workers share them.
TEST_F(BipedFlatMotion, ATransitionSolvedAloneGetsTheSameMotion) {
  const size_t i = LiftingTransition();
  ASSERT_LT(i + 1, plan_->steps.size());
  Plan two = *plan_;
  two.steps = {plan_->steps[i], plan_->steps[i + 1]};
  two.motion.clear();
  InProcessEvaluator evaluator(scenario_->system, SolverOptionsFor(scenario_->options));
  const std::vector<TransitionMotion> alone =
      SolvePlanMotion(scenario_->system, two, &evaluator, MotionOptions());
  ASSERT_EQ(alone.size(), 1u);
  const TransitionMotion& a = alone[0];
  const TransitionMotion& b = plan_->motion[i];
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (size_t k = 0; k < a.samples.size(); ++k) {
    EXPECT_EQ(a.samples[k].phase, b.samples[k].phase);
    for (size_t r = 0; r < a.samples[k].q.size(); ++r)
      EXPECT_EQ(a.samples[k].q[r], b.samples[k].q[r]) << "sample " << k << " robot " << r;
  }
}

// The validator sees what makes samples a motion: each defect below fails it.
TEST_F(BipedFlatMotion, TheValidatorRefusesBrokenMotions) {
  const size_t i = LiftingTransition();
  ASSERT_LT(i, plan_->motion.size());
  const std::vector<MotionSample>& samples = plan_->motion[i].samples;
  size_t lift = 0, middle = samples.size() / 2;
  while (samples[lift].phase != MotionPhase::kLiftOff) ++lift;
  auto fails = [&](const std::function<void(TransitionMotion*)>& damage, const std::string& what) {
    Plan p = *plan_;
    damage(&p.motion[i]);
    const MotionValidationReport r = Check(p);
    EXPECT_FALSE(r.ok) << what;
    if (!r.failures.empty()) std::printf("%s: %s\n", what.c_str(), r.failures.front().c_str());
  };
  fails([&](TransitionMotion* m) { m->samples[middle].q[1][10] += 0.2; }, "a joint moved");
  fails([&](TransitionMotion* m) { m->samples[lift].clearance->gap += 0.005; }, "a gap misstated");
  fails([&](TransitionMotion* m) { m->samples[lift].clearance.reset(); }, "no clearance");
  fails([&](TransitionMotion* m) { m->samples.erase(m->samples.begin() + middle); },
        "a sample left out");
  fails([&](TransitionMotion* m) { m->samples[middle].time_s = -1.0; }, "time backwards");
  fails([&](TransitionMotion* m) { m->samples.front().q = m->samples[1].q; }, "not the step");
  fails([&](TransitionMotion* m) { m->samples.resize(1); }, "one sample");
  fails([&](TransitionMotion* m) { m->status = InverseStanceStatus::kInfeasible; }, "failed");
  fails([&](TransitionMotion* m) { m->samples[middle].phase = MotionPhase::kLiftOff; },
        "a phase out of order");
  fails(
      [&](TransitionMotion* m) {
        for (ContactForce& f : m->samples[middle].forces)
          for (Vector3& v : f.vertex_forces) v *= 0.5;
      },
      "half the weight");
  Plan none = *plan_;
  none.motion.pop_back();
  EXPECT_FALSE(Check(none).ok) << "a transition missing";
}

TEST_F(BipedFlatMotion, PlanFilesAndJsonCarryTheMotion) {
  for (const std::string ext : {".pbtxt", ".pb"}) {
    const std::string path = ::testing::TempDir() + "/motion" + ext;
    WritePlanFile(path, *scenario_, *plan_);
    const Plan back = ReadPlanFile(path, *scenario_);
    ASSERT_EQ(back.motion.size(), plan_->motion.size()) << ext;
    EXPECT_EQ(back.motion_options.clearance, plan_->motion_options.clearance);
    EXPECT_EQ(Check(back).failures, std::vector<std::string>{}) << ext;
    for (size_t i = 0; i < back.motion.size(); ++i) {
      ASSERT_EQ(back.motion[i].samples.size(), plan_->motion[i].samples.size());
      for (size_t k = 0; k < back.motion[i].samples.size(); ++k) {
        const MotionSample& a = back.motion[i].samples[k];
        const MotionSample& b = plan_->motion[i].samples[k];
        EXPECT_EQ(a.phase, b.phase);
        EXPECT_EQ(a.time_s, b.time_s);
        EXPECT_EQ(a.clearance.has_value(), b.clearance.has_value());
        for (size_t r = 0; r < a.q.size(); ++r) EXPECT_TRUE(a.q[r].isApprox(b.q[r], 1e-12));
      }
    }
  }
  const std::string json = PlanToJson(*scenario_, *plan_);
  EXPECT_NE(json.find("\"motion\""), std::string::npos);
  EXPECT_NE(json.find("\"lift_off\""), std::string::npos);
}

TEST(MotionOptions, OutOfRangeIsRefusedNamingTheField) {
  EXPECT_NO_THROW(CheckMotionOptions(MotionOptions(), 0.005));
  MotionOptions o;
  o.clearance = 0.004;
  try {
    CheckMotionOptions(o, 0.005);
    FAIL() << "a clearance inside the collision margin";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("clearance"), std::string::npos) << e.what();
  }
  o = MotionOptions();
  o.max_body_step = std::nan("");
  EXPECT_THROW(CheckMotionOptions(o, 0.005), InputError);
  o = MotionOptions();
  o.max_joint_step = 0.0;
  EXPECT_THROW(CheckMotionOptions(o, 0.005), InputError);
  o = MotionOptions();
  o.max_samples = 1;
  EXPECT_THROW(CheckMotionOptions(o, 0.005), InputError);
  o = MotionOptions();
  o.base_speed = std::numeric_limits<double>::infinity();
  EXPECT_THROW(CheckMotionOptions(o, 0.005), InputError);
}

TEST(QuasiStaticMotion, InterpolationAndStepMeasures) {
  const Scenario sc = LoadScenario("biped_flat.pbtxt");
  const SystemConfiguration a = sc.start_configuration;
  SystemConfiguration b = a;
  b[1][0] += 0.1;  // the root 10 cm along x
  const double turn = 0.4;
  b[1].segment<4>(3) << 0, 0, std::sin(turn / 2), std::cos(turn / 2);  // about z
  b[1][10] += 0.3;
  const SystemConfiguration mid = InterpolateConfiguration(sc.system, a, b, 0.5);
  EXPECT_EQ(InterpolateConfiguration(sc.system, a, b, 0.0)[1], a[1]);
  EXPECT_NEAR(mid[1].segment<4>(3).norm(), 1.0, 1e-12);
  EXPECT_NEAR(mid[1][0], a[1][0] + 0.05, 1e-12);
  EXPECT_NEAR(mid[1][10], a[1][10] + 0.15, 1e-12);
  const MotionStep d = MeasureStep(sc.system, a, b);
  EXPECT_NEAR(d.joint, std::max(0.3, turn), 1e-9);
  EXPECT_GE(d.body, 0.1 - 1e-12) << "the root moved 10 cm";
  const MotionStep half = MeasureStep(sc.system, a, mid);
  EXPECT_NEAR(half.joint, 0.5 * d.joint, 1e-9);
  MotionOptions o;
  o.joint_speed = 2.0;
  o.base_speed = 0.05;  // 0.1 m at 0.05 m/s: the slowest
  EXPECT_NEAR(IntervalDuration(sc.system, a, b, o), 2.0, 1e-9);
}
}  // namespace
}  // namespace mcsp

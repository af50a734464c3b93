// Known answers of the inverse stance solver on the humanoid. Every solved result is also
// re-checked by the independent validator inside Solve (status kInvalid otherwise).
#include "solver/inverse_stance_solver.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/contact_patch.h"
#include "core/error.h"
#include "core/kinematics.h"
#include "io/scenario_loader.h"
#include "io/urdf_loader.h"
#include "solver/support_margin_constraint.h"

namespace mcsp {
namespace {

class HumanoidSolve : public ::testing::Test {
 protected:
  void SetUp() override {
    sc_ = LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/biped_flat.pbtxt").scenario;
  }
  InverseStanceQuery Query(QueryType type) const {
    InverseStanceQuery q;
    q.type = type;
    q.stance = sc_.start_stance;
    q.warm_start = sc_.start_configuration;
    q.goal = sc_.start_configuration;
    q.weights = sc_.options.weights;
    q.component = {1};
    return q;
  }
  Vector3 Com(const SystemConfiguration& q) const {
    const RobotModel& m = sc_.system.robot(1);
    RobotData d = m.MakeData();
    ForwardKinematics(m, q[1], &d);
    return CenterOfMass(m, d);
  }
  Scenario sc_;
};

TEST_F(HumanoidSolve, Type1HalfSittingForcesCarryTheWeight) {
  InverseStanceSolver solver(sc_.system);
  const InverseStanceResult r = solver.Solve(Query(QueryType::kType1));
  ASSERT_TRUE(r.solved()) << ToString(r.status) << " ipopt " << r.ipopt_status << " " << r.message;
  Vector3 total = Vector3::Zero();
  for (const ContactForce& f : r.forces) {
    for (const Vector3& v : f.vertex_forces) total += v;
  }
  const double mg = sc_.system.robot(1).total_mass() * 9.81;
  EXPECT_NEAR(total.z(), mg, 1e-3 * mg);
  EXPECT_NEAR(total.head<2>().norm(), 0.0, 1e-3 * mg);
  std::printf("type 1: %d iterations, %.2f ms\n", r.iterations, 1e3 * r.solve_time_s);
}

// How far the centre of pressure of the result's single force-bearing contact lies inside the
// bearer's polygon (min over its edges).
double CopMargin(const RobotSystem& sys, const InverseStanceResult& r) {
  EXPECT_EQ(r.force_stance.size(), 1u);
  const ContactPatch patch = MakeContactPatch(sys, r.force_stance.contacts()[0]);
  const std::vector<Eigen::Vector2d>& poly = sys.surface(patch.bearer).polygon;
  const Vector3 z = sys.ComputeSurfaceFrameAt(patch.bearer, r.q).z;
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();
  double total = 0.0;
  for (size_t k = 0; k < poly.size(); ++k) {
    const double n = z.dot(r.forces[0].vertex_forces[k]);
    cop += n * poly[k];
    total += n;
  }
  cop /= total;
  double margin = std::numeric_limits<double>::infinity();
  for (size_t e = 0; e < poly.size(); ++e) {
    const Eigen::Vector2d a = poly[e], b = poly[(e + 1) % poly.size()];
    const Eigen::Vector2d d = b - a;
    margin = std::min(margin, (d.x() * (cop.y() - a.y()) - d.y() * (cop.x() - a.x())) / d.norm());
  }
  return margin;
}

// Standing on one foot with a support margin: the centre of pressure keeps the stated share of
// the sole's half width from every edge.
TEST_F(HumanoidSolve, SupportMarginKeepsTheCentreOfPressureInside) {
  InverseStanceQuery q = Query(QueryType::kType2);
  q.removed = sc_.start_stance.contacts()[0].pair;
  SolverOptions o;
  o.support_margin = 0.4;
  const InverseStanceResult r = InverseStanceSolver(sc_.system, o).Solve(q);
  ASSERT_TRUE(r.solved()) << ToString(r.status) << " " << r.message;
  const ContactPatch patch = MakeContactPatch(sc_.system, r.force_stance.contacts()[0]);
  const double d = SupportMargin(sc_.system.surface(patch.bearer).polygon, 0.4);
  const double m = CopMargin(sc_.system, r);
  EXPECT_GE(m, d - 1e-6);
  const InverseStanceResult plain = InverseStanceSolver(sc_.system).Solve(q);
  ASSERT_TRUE(plain.solved());
  std::printf("centre of pressure %.4f m inside the sole (margin %.4f); %.4f m without it\n", m, d,
              CopMargin(sc_.system, plain));
}

// Ipopt stopped by its iteration limit still answers with the best feasible point it met
// (which Solve validates like any other): a posture in equilibrium is all the planner needs.
TEST_F(HumanoidSolve, IterationLimitKeepsTheBestFeasiblePointMet) {
  constexpr int kMaximumIterationsExceeded = -1;  // Ipopt::ApplicationReturnStatus
  const InverseStanceResult full = InverseStanceSolver(sc_.system).Solve(Query(QueryType::kType1));
  ASSERT_TRUE(full.solved());
  ASSERT_GT(full.iterations, 4);
  bool cut_short_but_solved = false, cut_short_unsolved = false;
  for (int limit = 1; limit < full.iterations; ++limit) {
    SolverOptions options;
    options.max_iterations = limit;
    options.active_set_rounds = 0;
    const InverseStanceResult r =
        InverseStanceSolver(sc_.system, options).Solve(Query(QueryType::kType1));
    if (r.ipopt_status != kMaximumIterationsExceeded) continue;
    if (r.solved()) {
      cut_short_but_solved = true;  // and validated inside Solve
    } else {
      cut_short_unsolved = true;
      EXPECT_EQ(r.status, InverseStanceStatus::kIterationLimit);
    }
  }
  // Early limits stop before any feasible point, later ones after one.
  EXPECT_TRUE(cut_short_unsolved);
  EXPECT_TRUE(cut_short_but_solved);
}

TEST_F(HumanoidSolve, Type2RemovingAFootMovesTheCoMOverTheOther) {
  InverseStanceSolver solver(sc_.system);
  InverseStanceQuery q = Query(QueryType::kType2);
  const int r_sole = *sc_.system.FindSurface("hrp2/r_sole");
  const Contact* right = nullptr;
  for (const Contact& c : sc_.start_stance.contacts()) {
    if (c.pair.s1 == r_sole) right = &c;
  }
  ASSERT_NE(right, nullptr);
  q.removed = right->pair;
  const InverseStanceResult r = solver.Solve(q);
  ASSERT_TRUE(r.solved()) << ToString(r.status) << " ipopt " << r.ipopt_status << " " << r.message;
  // The left sole polygon in world: x in [-0.09, 0.14], y in [0.039, 0.170] around (0.0095, 0.095).
  const Vector3 com = Com(r.q);
  EXPECT_GT(com.y(), 0.095 - 0.056 - 1e-6);
  EXPECT_LT(com.y(), 0.095 + 0.075 + 1e-6);
  EXPECT_GT(com.x(), 0.0095 - 0.100 - 1e-6);
  EXPECT_LT(com.x(), 0.0095 + 0.130 + 1e-6);
  // The removed foot carries nothing: only the left contact bears force.
  ASSERT_EQ(r.force_stance.size(), 1u);
  std::printf("type 2: %d iterations, %.2f ms, CoM (%.4f, %.4f)\n", r.iterations,
              1e3 * r.solve_time_s, com.x(), com.y());
}

Scenario LoadData(const std::string& name, const std::string& from = "",
                  const std::string& to = "") {
  const std::string dir = std::string(MCSP_SOURCE_DIR) + "/tests/data/";
  std::string text = ReadTextFile(dir + name);
  if (!from.empty()) text.replace(text.find(from), from.size(), to);
  return LoadScenarioText(text, name, [&](const std::string& u) { return ReadTextFile(dir + u); })
      .scenario;
}

InverseStanceQuery StartQuery(const Scenario& sc, QueryType type) {
  InverseStanceQuery q;
  q.type = type;
  q.stance = sc.start_stance;
  q.warm_start = sc.start_configuration;
  q.goal = sc.start_configuration;
  q.weights = sc.options.weights;
  q.component = {*sc.system.FindRobot("hrp2")};
  return q;
}

// From single support on the left foot (a type 2 answer), a type 3 query puts the right foot
// on the step, pulled there by the goal.
InverseStanceQuery StepQuery(const Scenario& sc, InverseStanceSolver* solver) {
  const int hrp2 = *sc.system.FindRobot("hrp2");
  const SurfacePair right = sc.system.MakePair(*sc.system.FindSurface("hrp2/r_sole"),
                                               *sc.system.FindSurface("ground/top"));
  InverseStanceQuery lift = StartQuery(sc, QueryType::kType2);
  lift.removed = right;
  const InverseStanceResult lifted = solver->Solve(lift);
  EXPECT_TRUE(lifted.solved()) << ToString(lifted.status);
  InverseStanceQuery q = StartQuery(sc, QueryType::kType3);
  q.stance = sc.start_stance.Without(right);
  q.warm_start = lifted.q;
  q.added =
      sc.system.MakePair(*sc.system.FindSurface("hrp2/r_sole"), *sc.system.FindSurface("step/top"));
  q.goal = sc.start_configuration;
  q.goal[static_cast<size_t>(hrp2)][0] += 0.35;  // waist forward: the right foot goes up
  q.weights.surface_position = 10.0;
  return q;
}

TEST(HumanoidStep, Type3PlacesTheRightFootOnTheStep) {
  const Scenario sc = LoadData("biped_step.pbtxt");
  InverseStanceSolver solver(sc.system);
  const InverseStanceResult r = solver.Solve(StepQuery(sc, &solver));
  ASSERT_TRUE(r.solved()) << ToString(r.status) << " ipopt " << r.ipopt_status << " " << r.message;
  // The right sole lies on the step top: z = 0.05 and inside x in [0.2, 0.6].
  const int s = *sc.system.FindSurface("hrp2/r_sole");
  const SurfaceFrame f = sc.system.ComputeSurfaceFrameAt(s, r.q);
  EXPECT_NEAR(f.o.z(), 0.05, 1e-5);
  EXPECT_GT(f.o.x(), 0.2 + 0.1 - 1e-6);
  EXPECT_LT(f.o.x(), 0.6 - 0.13 + 1e-6);
  EXPECT_NEAR(f.z.z(), 1.0, 1e-5);
  // The new contact carries no force yet: forces only on the left foot.
  EXPECT_EQ(r.force_stance.size(), 1u);
  EXPECT_EQ(r.geometry.size(), 2u);
  std::printf("type 3: %d iterations, %.2f ms, foot at (%.3f, %.3f, %.3f)\n", r.iterations,
              1e3 * r.solve_time_s, f.o.x(), f.o.y(), f.o.z());
}

// The time bound is the solving thread's CPU time, checked at every iteration: a bound of none
// ends the run at its first iteration, before any feasible point of the step, as a time limit
// (and a longer bound leaves the run alone: the step is solved within the default 10 s).
TEST(HumanoidStep, ATimeBoundOfNoCpuTimeEndsTheRunAsATimeLimit) {
  const Scenario sc = LoadData("biped_step.pbtxt");
  InverseStanceSolver timely(sc.system);
  const InverseStanceQuery step = StepQuery(sc, &timely);  // solves the lift before it
  SolverOptions none;
  none.max_solve_time_s = 0.0;
  none.active_set_rounds = 0;
  const InverseStanceResult r = InverseStanceSolver(sc.system, none).Solve(step);
  EXPECT_EQ(r.status, InverseStanceStatus::kTimeLimit) << ToString(r.status) << " " << r.message;
  constexpr int kUserRequestedStop = 5;  // Ipopt::ApplicationReturnStatus
  EXPECT_EQ(r.ipopt_status, kUserRequestedStop);
  EXPECT_LE(r.iterations, 1);
}

// A run whose lowest feasible cost has stopped dropping ends there (solver_options.h): with a
// deliberately impatient rule (3 iterations, 50 %) the run stops soon after its first feasible
// point and answers that point (validated inside Solve like any other), its cost near the one
// of a run let go on to convergence (here the feasible point met on the way may even be a hair
// lower than the converged one: Ipopt's end point meets the constraints to its own tolerance).
TEST(HumanoidStep, AStalledCostEndsTheRunAtItsBestFeasiblePoint) {
  const Scenario sc = LoadData("biped_step.pbtxt");
  SolverOptions patient;
  patient.stall_iterations = 0;
  InverseStanceSolver full_solver(sc.system, patient);
  const InverseStanceResult full = full_solver.Solve(StepQuery(sc, &full_solver));
  ASSERT_TRUE(full.solved()) << ToString(full.status);
  SolverOptions impatient;
  impatient.stall_iterations = 3;
  impatient.stall_improvement = 0.5;
  InverseStanceSolver solver(sc.system, impatient);
  const InverseStanceResult r = solver.Solve(StepQuery(sc, &solver));
  ASSERT_TRUE(r.solved()) << ToString(r.status) << " " << r.message;
  constexpr int kUserRequestedStop = 5;  // Ipopt::ApplicationReturnStatus
  EXPECT_EQ(r.ipopt_status, kUserRequestedStop);
  EXPECT_LT(r.iterations, full.iterations);
  EXPECT_NEAR(r.cost, full.cost, 0.05 * full.cost);
  const SurfaceFrame f =
      sc.system.ComputeSurfaceFrameAt(*sc.system.FindSurface("hrp2/r_sole"), r.q);
  EXPECT_NEAR(f.o.z(), 0.05, 1e-5);
  std::printf("stalled after %d iterations at cost %.6g; run to the end: %d iterations, %.6g\n",
              r.iterations, r.cost, full.iterations, full.cost);
}

// The largest joint or base coordinate difference between two solved postures (rad or m), and
// whether they are the same bits (which would mean two set-ups never differed).
struct PostureDifference {
  double largest = 0.0;
  bool identical = true;
};

PostureDifference Compare(const InverseStanceResult& a, const InverseStanceResult& b) {
  PostureDifference d;
  EXPECT_EQ(a.q.size(), b.q.size());
  for (size_t r = 0; r < a.q.size() && r < b.q.size(); ++r) {
    EXPECT_EQ(a.q[r].size(), b.q[r].size());
    if (a.q[r].size() == 0 || a.q[r].size() != b.q[r].size()) continue;  // an environment
    d.largest = std::max(d.largest, (a.q[r] - b.q[r]).cwiseAbs().maxCoeff());
    d.identical = d.identical && a.q[r] == b.q[r];
  }
  return d;
}

// The two ways of putting the L-BFGS Hessian into Ipopt's linear system take the same steps up
// to rounding: the same posture, to the solver's tolerances.
TEST(HumanoidStep, BothLbfgsSystemsReachTheSamePosture) {
  const Scenario sc = LoadData("biped_step.pbtxt");
  SolverOptions extended;
  extended.lbfgs_system = LbfgsSystem::kExtended;
  InverseStanceSolver a(sc.system, extended);
  const InverseStanceResult ra = a.Solve(StepQuery(sc, &a));
  SolverOptions low_rank;
  low_rank.lbfgs_system = LbfgsSystem::kLowRankUpdate;
  InverseStanceSolver b(sc.system, low_rank);
  const InverseStanceResult rb = b.Solve(StepQuery(sc, &b));
  ASSERT_TRUE(ra.solved()) << ToString(ra.status);
  ASSERT_TRUE(rb.solved()) << ToString(rb.status);
  EXPECT_NEAR(ra.cost, rb.cost, 0.01 * rb.cost);
  const PostureDifference d = Compare(ra, rb);
  EXPECT_LT(d.largest, 1e-2) << "rad or m";
  // Bit-identical postures would mean the option never reached Ipopt.
  EXPECT_FALSE(d.identical);
  std::printf("extended: %d iterations, cost %.6g; low-rank update: %d, %.6g; largest |dq| %.2g\n",
              ra.iterations, ra.cost, rb.iterations, rb.cost, d.largest);
}

TEST(HumanoidStep, StepOutOfReachIsNotSolved) {
  // The same step surface moved 3 m ahead.
  const Scenario sc =
      LoadData("biped_step.pbtxt", "position { x: 0.4 z: 0.05 }", "position { x: 3.4 z: 0.05 }");
  // Screening proves it at once; the NLP, asked anyway, must not pretend otherwise.
  InverseStanceSolver screening(sc.system);
  EXPECT_EQ(screening.Solve(StepQuery(sc, &screening)).status, InverseStanceStatus::kScreened);
  SolverOptions no_screen;
  no_screen.screening = Screening::kOff;
  InverseStanceSolver solver(sc.system, no_screen);
  const InverseStanceResult r = solver.Solve(StepQuery(sc, &solver));
  EXPECT_FALSE(r.solved());
  EXPECT_TRUE(r.status == InverseStanceStatus::kInfeasible ||
              r.status == InverseStanceStatus::kNumericalTrouble ||
              r.status == InverseStanceStatus::kIterationLimit)
      << ToString(r.status);
  std::printf("out of reach: %s after %d iterations\n", ToString(r.status), r.iterations);
}

TEST(HumanoidSlope, TooLittleFrictionOnThirtyDegreesIsInfeasible) {
  // Standing on 30 degrees needs mu >= tan 30 = 0.58 (0.82 with the inscribed pyramid).
  const Scenario slippery = LoadData("biped_slope.pbtxt");
  InverseStanceSolver solver(slippery.system);
  const InverseStanceResult r = solver.Solve(StartQuery(slippery, QueryType::kType1));
  EXPECT_FALSE(r.solved());
  std::printf("mu 0.1: %s after %d iterations\n", ToString(r.status), r.iterations);
  // The same stance with mu = 1 is feasible: friction, not geometry, made it fail.
  const Scenario grippy = LoadData("biped_slope.pbtxt", "friction: 0.1", "friction: 1.0");
  InverseStanceSolver solver2(grippy.system);
  const InverseStanceResult ok = solver2.Solve(StartQuery(grippy, QueryType::kType1));
  EXPECT_TRUE(ok.solved()) << ToString(ok.status) << " " << ok.message;
}

// Both KKT solvers (internal/kkt_ldlt.h, MUMPS) agree on queries with no answer: too little
// friction on the slope, and the step out of reach asked of the NLP itself.
TEST(HumanoidSlope, BothKktSolversFailWhereThereIsNoPosture) {
  const Scenario slippery = LoadData("biped_slope.pbtxt");
  const Scenario far =
      LoadData("biped_step.pbtxt", "position { x: 0.4 z: 0.05 }", "position { x: 3.4 z: 0.05 }");
  for (const KktSolver kkt : {KktSolver::kAuto, KktSolver::kMumps}) {
    SCOPED_TRACE(kkt == KktSolver::kAuto ? "own factorization" : "MUMPS");
    SolverOptions o;
    o.kkt_solver = kkt;
    o.screening = Screening::kOff;
    InverseStanceSolver slope_solver(slippery.system, o);
    const InverseStanceResult slope = slope_solver.Solve(StartQuery(slippery, QueryType::kType1));
    EXPECT_FALSE(slope.solved()) << ToString(slope.status);
    InverseStanceSolver step_solver(far.system, o);
    const InverseStanceResult step = step_solver.Solve(StepQuery(far, &step_solver));
    EXPECT_FALSE(step.solved()) << ToString(step.status);
    std::printf("%s: slope %s after %d iterations, step %s after %d\n",
                kkt == KktSolver::kAuto ? "own" : "MUMPS", ToString(slope.status), slope.iterations,
                ToString(step.status), step.iterations);
  }
}

// The friction margin keeps vertex forces inside the cone of (1 - margin) mu: on 30 degrees
// with mu 0.9 the inscribed pyramid (0.9 / sqrt 2 = 0.64 >= tan 30 = 0.58) holds the robot,
// with a margin of 0.2 (0.72 / sqrt 2 = 0.51) it does not.
TEST(HumanoidSlope, FrictionMarginShrinksTheCone) {
  const Scenario sc = LoadData("biped_slope.pbtxt", "friction: 0.1", "friction: 0.9");
  const InverseStanceResult plain =
      InverseStanceSolver(sc.system).Solve(StartQuery(sc, QueryType::kType1));
  EXPECT_TRUE(plain.solved()) << ToString(plain.status) << " " << plain.message;
  SolverOptions o;
  o.friction_margin = 0.2;
  const InverseStanceResult margin =
      InverseStanceSolver(sc.system, o).Solve(StartQuery(sc, QueryType::kType1));
  EXPECT_FALSE(margin.solved());
  std::printf("mu 0.9: %s without a margin, %s with 0.2\n", ToString(plain.status),
              ToString(margin.status));
}

}  // namespace
}  // namespace mcsp

namespace mcsp {
// Ipopt's KKT systems solved by internal/kkt_ldlt.h (through the MA27 interface) or by MUMPS:
// the same posture to the solver's tolerances, not the same bits (different pivoting).
TEST(HumanoidStep, BothKktSolversReachTheSamePosture) {
  const Scenario sc = LoadData("biped_step.pbtxt");
  SolverOptions mumps;
  mumps.kkt_solver = KktSolver::kMumps;
  InverseStanceSolver a(sc.system, mumps);
  const InverseStanceResult ra = a.Solve(StepQuery(sc, &a));
  InverseStanceSolver b(sc.system);
  const InverseStanceResult rb = b.Solve(StepQuery(sc, &b));
  ASSERT_TRUE(ra.solved()) << ToString(ra.status);
  ASSERT_TRUE(rb.solved()) << ToString(rb.status);
  EXPECT_NEAR(ra.cost, rb.cost, 0.01 * ra.cost);
  const PostureDifference d = Compare(ra, rb);
  const double largest = d.largest;
  EXPECT_LT(largest, 1e-2) << "rad or m";
  EXPECT_FALSE(d.identical) << "both runs used the same linear solver";
  std::printf("MUMPS: %d iterations, %.2f ms, cost %.6g; own LDL^T: %d, %.2f ms, %.6g; |dq| %.2g\n",
              ra.iterations, 1e3 * ra.solve_time_s, ra.cost, rb.iterations, 1e3 * rb.solve_time_s,
              rb.cost, largest);
}

namespace {

// A solve is a pure function of its query: twice in one solver, and in a fresh solver, the
// answer is the same bit for bit (the planner's determinism rests on it).
TEST(Determinism, SameQuerySameAnswerBitForBit) {
  const Scenario sc = LoadData("biped_step.pbtxt");
  InverseStanceSolver a(sc.system);
  const InverseStanceQuery q = StepQuery(sc, &a);
  const InverseStanceResult r1 = a.Solve(q);
  const InverseStanceResult r2 = a.Solve(q);
  InverseStanceSolver b(sc.system);
  const InverseStanceResult r3 = b.Solve(q);
  ASSERT_TRUE(r1.solved());
  for (const InverseStanceResult* r : {&r2, &r3}) {
    EXPECT_EQ(r->iterations, r1.iterations);
    for (size_t i = 0; i < r1.q.size(); ++i) EXPECT_TRUE(r->q[i] == r1.q[i]) << "robot " << i;
    EXPECT_EQ(r->added_placement.x, r1.added_placement.x);
    EXPECT_EQ(r->added_placement.theta, r1.added_placement.theta);
    for (size_t k = 0; k < r1.forces.size(); ++k) {
      for (size_t v = 0; v < r1.forces[k].vertex_forces.size(); ++v) {
        EXPECT_TRUE(r->forces[k].vertex_forces[v] == r1.forces[k].vertex_forces[v]);
      }
    }
  }
}

}  // namespace
}  // namespace mcsp

namespace mcsp {
namespace {

TEST(SolverEnvironment, ABadIpoptPrintLevelOrOptionsFileIsRefusedByName) {
  const Scenario sc = LoadData("biped_step.pbtxt");
  const auto refused = [&](const char* variable, const char* value, const std::string& want) {
    setenv(variable, value, 1);
    try {
      InverseStanceSolver solver(sc.system);
      solver.Solve(StepQuery(sc, &solver));
      ADD_FAILURE() << variable << "=" << value << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
    }
    unsetenv(variable);
  };
  refused("MCSP_IPOPT_PRINT_LEVEL", "13", "MCSP_IPOPT_PRINT_LEVEL: '13' is not an integer 0..12");
  refused("MCSP_IPOPT_PRINT_LEVEL", "5x", "'5x' is not an integer");
  refused("MCSP_IPOPT_OPTIONS_FILE", "/dev/zero", "not a MCSP_IPOPT_OPTIONS_FILE file");
}

}  // namespace
}  // namespace mcsp

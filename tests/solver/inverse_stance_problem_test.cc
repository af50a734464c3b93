// The assembled inverse stance NLP: every constraint row and the cost gradient against central
// finite differences, for the three query types, at points off the constraint manifold.
#include "solver/inverse_stance_problem.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "core/contact_component.h"
#include "core/contact_patch.h"
#include "core/error.h"
#include "io/scenario_loader.h"
#include "solver/fcl_collision_checker.h"
#include "solver/support_margin_constraint.h"

namespace mcsp {
namespace {

Scenario LoadBiped() {
  return LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/biped_flat.pbtxt").scenario;
}

InverseStanceQuery BaseQuery(const Scenario& sc) {
  InverseStanceQuery q;
  q.stance = sc.start_stance;
  q.warm_start = sc.start_configuration;
  q.goal = sc.goal.configuration;
  q.weights = sc.options.weights;
  q.weights.surface_position = 10.0;
  q.weights.base_orientation = 0.5;
  q.component = {1};
  return q;
}

// Perturbed point with non-zero forces, so that every term has non-trivial derivatives.
Eigen::VectorXd RandomPoint(const InverseStanceProblem& p, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd x = p.InitialPoint();
  for (int i = 0; i < x.size(); ++i) x[i] += 0.05 * u(*rng);
  for (const ForceBlock& b : p.layout().forces) {
    for (int i = 0; i < b.size; ++i) x[b.offset + i] = 50.0 * u(*rng);
  }
  return x;
}

void CheckDerivatives(InverseStanceProblem* p, const Eigen::VectorXd& x) {
  const double h = 1e-6;
  const Eigen::MatrixXd J = p->DenseJacobian(x);
  Eigen::VectorXd grad(p->num_variables());
  p->CostGradient(x, grad);
  Eigen::MatrixXd Jfd(p->num_constraints(), p->num_variables());
  Eigen::VectorXd gfd(p->num_variables());
  Eigen::VectorXd gp(p->num_constraints()), gm(p->num_constraints());
  for (int i = 0; i < p->num_variables(); ++i) {
    Eigen::VectorXd xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    p->Constraints(xp, gp);
    p->Constraints(xm, gm);
    Jfd.col(i) = (gp - gm) / (2 * h);
    gfd[i] = (p->Cost(xp) - p->Cost(xm)) / (2 * h);
  }
  for (int r = 0; r < p->num_constraints(); ++r) {
    const double err = (J.row(r) - Jfd.row(r)).norm() / std::max(1.0, Jfd.row(r).norm());
    // Distances between cylinders come from GJK, converged to about 1e-8 m: their finite
    // differences carry that noise (measured worst 7.5e-6 relative).
    const double tol = p->RowName(r) == "collision" ? 1e-4 : 1e-6;
    EXPECT_LT(err, tol) << "row " << r << " (" << p->RowName(r) << ")";
  }
  EXPECT_LT((grad - gfd).norm() / std::max(1.0, gfd.norm()), 1e-6);
}

TEST(InverseStanceProblem, Type1DerivativesMatchFiniteDifferences) {
  const Scenario sc = LoadBiped();
  InverseStanceQuery q = BaseQuery(sc);
  q.type = QueryType::kType1;
  InverseStanceProblem p(sc.system, q, SolverOptions(), nullptr, {});
  std::mt19937 rng(1);
  for (int trial = 0; trial < 3; ++trial) CheckDerivatives(&p, RandomPoint(p, &rng));
}

TEST(InverseStanceProblem, Type2DerivativesMatchFiniteDifferences) {
  const Scenario sc = LoadBiped();
  InverseStanceQuery q = BaseQuery(sc);
  q.type = QueryType::kType2;
  q.removed = sc.start_stance.contacts()[0].pair;
  InverseStanceProblem p(sc.system, q, SolverOptions(), nullptr, {});
  EXPECT_EQ(p.force_stance().size(), 1u);
  std::mt19937 rng(2);
  CheckDerivatives(&p, RandomPoint(p, &rng));
}

// Bilateral contacts (grasps): the table carried by two humanoids, whose hands hold its handles
// with one wrench each, applied to the hand and, opposite, to the table. Every row of the
// coupled problem, the grasp wrench rows among them, against finite differences.
TEST(InverseStanceProblem, GraspWrenchRowsOfACoupledProblemMatchFiniteDifferences) {
  const Scenario sc =
      LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/table_carry.pbtxt").scenario;
  InverseStanceQuery q = StartQuery(sc);
  q.weights.base_orientation = 0.5;
  ASSERT_EQ(ContactComponents(sc.system, sc.start_stance).size(), 1u) << "one coupled component";
  InverseStanceProblem p(sc.system, q, SolverOptions(), nullptr, {});
  int grasps = 0;
  for (const Contact& c : p.force_stance().contacts())
    grasps += MakeContactPatch(sc.system, c).type == ContactType::kBilateral ? 1 : 0;
  ASSERT_GE(grasps, 2) << "the table is held by grasps";
  std::mt19937 rng(5);
  CheckDerivatives(&p, RandomPoint(p, &rng));
}

// The first start contact added back to the stance without it.
InverseStanceQuery Type3Query(const Scenario& sc) {
  InverseStanceQuery q = BaseQuery(sc);
  q.type = QueryType::kType3;
  q.added = sc.start_stance.contacts()[0].pair;
  q.stance = sc.start_stance.Without(q.added);
  return q;
}

TEST(InverseStanceProblem, Type3DerivativesMatchFiniteDifferencesQuadraticCone) {
  const Scenario sc = LoadBiped();
  const InverseStanceQuery q = Type3Query(sc);
  SolverOptions o;
  o.friction_cone = FrictionCone::kQuadratic;
  InverseStanceProblem p(sc.system, q, o, nullptr, {});
  EXPECT_EQ(p.geometry().size(), 2u);
  EXPECT_GE(p.layout().placement_offset, 0);
  std::mt19937 rng(3);
  CheckDerivatives(&p, RandomPoint(p, &rng));
}

// The Hessian of the Lagrangian sigma f + lambda . g (InverseStanceProblem::HessianValues:
// differences of the analytic gradient) against second differences of the Lagrangian's value
// alone, and its gradient against first differences: at a point off the constraint manifold,
// with multipliers on every row, on a type 3 query (every kind of variable) with the quadratic
// cone, and on the coupled table (grasp wrenches).
// column_stride: every how many columns of the Hessian are checked (each costs 4 n evaluations).
void CheckLagrangianHessian(InverseStanceProblem* p, const Eigen::VectorXd& x, std::mt19937* rng,
                            int column_stride) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = p->num_variables(), m = p->num_constraints();
  Eigen::VectorXd lambda(m);
  for (int i = 0; i < m; ++i) lambda[i] = u(*rng);
  const double sigma = 0.7;
  Eigen::VectorXd g(m);
  auto lagrangian = [&](const Eigen::VectorXd& at) {
    p->Constraints(at, g);
    return sigma * p->Cost(at) + lambda.dot(g);
  };
  const Eigen::VectorXd grad = p->LagrangianGradient(x, sigma, lambda);
  std::vector<int> rows, cols;
  p->HessianStructure(&rows, &cols);
  ASSERT_EQ(rows.size(), static_cast<size_t>(n * (n + 1) / 2));
  std::vector<double> values(rows.size());
  p->HessianValues(x, sigma, lambda, values.data());
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  for (size_t k = 0; k < rows.size(); ++k) {
    ASSERT_GE(rows[k], cols[k]) << "lower triangle";
    H(rows[k], cols[k]) = H(cols[k], rows[k]) = values[k];
  }
  const double h = 1e-6, h2 = 1e-4;
  const double value = lagrangian(x);
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    const double gi = (lagrangian(xp) - lagrangian(xm)) / (2 * h);
    // Rounding of the difference grows with the Lagrangian's size: eps |L| / h.
    EXPECT_NEAR(grad[i], gi, 1e-6 * std::max(1.0, std::abs(gi)) + 1e-9 * std::abs(value))
        << "variable " << i;
  }
  Eigen::MatrixXd Hfd = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; j += column_stride) {
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd a = x, b = x, c = x, d = x;
      a[i] += h2, a[j] += h2;
      b[i] += h2, b[j] -= h2;
      c[i] -= h2, c[j] += h2;
      d[i] -= h2, d[j] -= h2;
      Hfd(i, j) = (lagrangian(a) - lagrangian(b) - lagrangian(c) + lagrangian(d)) / (4 * h2 * h2);
    }
  }
  for (int j = 0; j < n; j += column_stride) {
    const double err = (H.col(j) - Hfd.col(j)).norm() / std::max(1.0, Hfd.col(j).norm());
    EXPECT_LT(err, 1e-3) << "column " << j;
  }
}

// Like RandomPoint, but with forces of the size the solver sees (scaled to O(1)): differences of
// the Lagrangian's value lose to rounding what RandomPoint's forces of 50 square into it.
Eigen::VectorXd PointWithUnitForces(const InverseStanceProblem& p, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd x = RandomPoint(p, rng);
  for (const ForceBlock& b : p.layout().forces) {
    for (int i = 0; i < b.size; ++i) x[b.offset + i] = u(*rng);
  }
  return x;
}

TEST(InverseStanceProblem, HessianOfTheLagrangianMatchesSecondDifferences) {
  const Scenario sc = LoadBiped();
  SolverOptions o;
  o.friction_cone = FrictionCone::kQuadratic;
  InverseStanceProblem p(sc.system, Type3Query(sc), o, nullptr, {});
  std::mt19937 rng(7);
  CheckLagrangianHessian(&p, PointWithUnitForces(p, &rng), &rng, 1);
}

TEST(InverseStanceProblem, HessianOfACoupledProblemMatchesSecondDifferences) {
  const Scenario sc =
      LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/table_carry.pbtxt").scenario;
  InverseStanceProblem p(sc.system, StartQuery(sc), SolverOptions(), nullptr, {});
  std::mt19937 rng(8);
  CheckLagrangianHessian(&p, PointWithUnitForces(p, &rng), &rng, 9);
}

// The surface term of a type 3 query pulls the new contact's surface towards q_goal, brought
// within surface_pull_limit of where the warm start holds it: at the warm start the term is
// w d^2 without the limit and w L^2 with it (d > L); its derivatives stay exact.
TEST(InverseStanceProblem, SurfacePullLimitBringsTheTargetNear) {
  const Scenario sc = LoadBiped();
  InverseStanceQuery q = Type3Query(sc);
  q.goal = sc.start_configuration;
  q.goal[1][0] += 2.0;  // the humanoid 2 m ahead: the sole's goal 2 m from where it is
  const int sole =
      sc.system.robot(q.added.r1).kind() == RobotKind::kEnvironment ? q.added.s2 : q.added.s1;
  const double d = (sc.system.ComputeSurfaceFrameAt(sole, q.goal).o -
                    sc.system.ComputeSurfaceFrameAt(sole, q.warm_start).o)
                       .norm();
  ASSERT_NEAR(d, 2.0, 1e-9);
  const SolverOptions o;
  InverseStanceProblem far(sc.system, q, o, nullptr, {});
  q.weights.surface_pull_limit = 0.25;
  InverseStanceProblem near(sc.system, q, o, nullptr, {});
  const Eigen::VectorXd x0 = far.InitialPoint();
  ASSERT_TRUE(x0.isApprox(near.InitialPoint()));
  const double w = q.weights.surface_position;
  EXPECT_NEAR(far.Cost(x0) - near.Cost(x0), w * (d * d - 0.25 * 0.25), 1e-6);
  std::mt19937 rng(5);
  CheckDerivatives(&near, RandomPoint(near, &rng));
}

// surface_pull_reach: the same limit as a share of the sole's distance from the pelvis (the
// humanoid's root) at the warm start; with a looser surface_pull_limit the tighter one holds.
TEST(InverseStanceProblem, SurfacePullReachScalesTheLimitWithTheRobot) {
  const Scenario sc = LoadBiped();
  InverseStanceQuery q = Type3Query(sc);
  q.goal = sc.start_configuration;
  q.goal[1][0] += 2.0;
  const int sole =
      sc.system.robot(q.added.r1).kind() == RobotKind::kEnvironment ? q.added.s2 : q.added.s1;
  const int robot = sc.system.surface(sole).robot;
  const double reach = (sc.system.ComputeSurfaceFrameAt(sole, q.warm_start).o -
                        Vector3(q.warm_start[static_cast<size_t>(robot)].head<3>()))
                           .norm();
  ASSERT_GT(reach, 0.3);  // hrp2like: the sole about 0.65 m below the pelvis
  const SolverOptions o;
  InverseStanceProblem far(sc.system, q, o, nullptr, {});
  q.weights.surface_pull_reach = 0.3;
  q.weights.surface_pull_limit = 5.0;
  InverseStanceProblem near(sc.system, q, o, nullptr, {});
  const Eigen::VectorXd x0 = far.InitialPoint();
  const double w = q.weights.surface_position;
  const double limit = 0.3 * reach;
  EXPECT_NEAR(far.Cost(x0) - near.Cost(x0), w * (4.0 - limit * limit), 1e-6);
  std::mt19937 rng(6);
  CheckDerivatives(&near, RandomPoint(near, &rng));
}

// The support margin rows (the centre of pressure inside the shrunk sole) and their
// derivatives, on the type 1 and type 3 problems.
TEST(InverseStanceProblem, SupportMarginRowsMatchFiniteDifferences) {
  const Scenario sc = LoadBiped();
  SolverOptions o;
  o.support_margin = 0.3;
  InverseStanceQuery q1 = BaseQuery(sc);
  q1.type = QueryType::kType1;
  InverseStanceProblem p1(sc.system, q1, o, nullptr, {});
  int rows = 0;
  for (int r = 0; r < p1.num_constraints(); ++r) rows += p1.RowName(r) == "support margin";
  EXPECT_EQ(rows, 8);  // two soles, four edges each
  std::mt19937 rng(7);
  CheckDerivatives(&p1, RandomPoint(p1, &rng));
  InverseStanceProblem p3(sc.system, Type3Query(sc), o, nullptr, {});
  CheckDerivatives(&p3, RandomPoint(p3, &rng));
}

TEST(SupportMargin, AShareOfTheHalfWidth) {
  // A 0.2 x 0.1 sole: half width 0.05.
  const std::vector<Eigen::Vector2d> sole = {
      {-0.1, -0.05}, {0.1, -0.05}, {0.1, 0.05}, {-0.1, 0.05}};
  EXPECT_NEAR(SupportMargin(sole, 0.3), 0.015, 1e-12);
  EXPECT_NEAR(SupportMargin(sole, 0.9), 0.025, 1e-12) << "clamped to 0.5";
  EXPECT_EQ(SupportMargin(sole, 0.0), 0.0);
  // A triangle of height 0.3 over its longest side: half of its smallest height.
  const std::vector<Eigen::Vector2d> tri = {{0, 0}, {0.4, 0}, {0.2, 0.3}};
  EXPECT_NEAR(SupportMargin(tri, 0.5), 0.25 * 0.3, 1e-12);  // heights 0.3, 0.333, 0.333
}

TEST(InverseStanceProblem, CollisionRowsMatchFiniteDifferences) {
  const Scenario sc = LoadBiped();
  InverseStanceQuery q = BaseQuery(sc);
  q.type = QueryType::kType1;
  const CollisionModel model(sc.system);
  const FclCollisionChecker checker(sc.system, model);
  // Separated pairs (smooth distances) of the humanoid and the ground.
  const std::vector<CollisionPair> all = checker.PairsFor(q.stance, q.component);
  const std::vector<CollisionDistance> d = checker.Distances(q.warm_start, all);
  ActiveSet active = AllTorqueBounds(sc.system, q.component);
  for (size_t i = 0; i < all.size() && active.collision_pairs.size() < 40; ++i) {
    if (d[i].distance > 0.05) active.collision_pairs.push_back(all[i]);
  }
  ASSERT_EQ(active.collision_pairs.size(), 40u);
  InverseStanceProblem p(sc.system, q, SolverOptions(), &model, active);
  std::mt19937 rng(5);
  Eigen::VectorXd x = p.InitialPoint();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < x.size(); ++i) x[i] += 0.01 * u(rng);
  CheckDerivatives(&p, x);
}

TEST(InverseStanceProblem, RejectsMalformedQueries) {
  const Scenario sc = LoadBiped();
  InverseStanceQuery q = BaseQuery(sc);
  q.warm_start[1][10] = std::nan("");
  EXPECT_THROW(InverseStanceProblem(sc.system, q, SolverOptions(), nullptr, {}), InputError);
  q = BaseQuery(sc);
  q.warm_start[1].resize(5);
  EXPECT_THROW(InverseStanceProblem(sc.system, q, SolverOptions(), nullptr, {}), InputError);
  q = BaseQuery(sc);
  q.component = {0};  // the environment
  EXPECT_THROW(InverseStanceProblem(sc.system, q, SolverOptions(), nullptr, {}), InputError);
  q = BaseQuery(sc);
  q.type = QueryType::kType2;
  q.removed = SurfacePair{1, 2, 1, 1};
  EXPECT_THROW(InverseStanceProblem(sc.system, q, SolverOptions(), nullptr, {}), InputError);
}

// A foot held 3 cm above where it stood: the contact rows with a gap, against differences.
TEST(InverseStanceProblem, ClearanceRowsMatchFiniteDifferences) {
  const Scenario sc = LoadBiped();
  InverseStanceQuery q = BaseQuery(sc);
  const Contact foot = sc.start_stance.contacts()[0];
  q.stance = sc.start_stance.Without(foot.pair);
  q.clearance = ContactClearance{foot.pair, foot.placement, 0.03};
  // And a target for the lifted foot's surface: its term in the cost gradient.
  q.surface_targets = {SurfaceTarget{foot.pair.s1, Vector3(0.1, 0.2, 0.3)}};
  InverseStanceProblem p(sc.system, q, SolverOptions(), nullptr, {});
  int contact_terms = 0;
  for (int r = 0; r < p.num_constraints(); ++r) contact_terms += p.RowName(r) == "contact";
  EXPECT_EQ(contact_terms, 16) << "the standing foot's rows and the lifted foot's";
  std::mt19937 rng(6);
  CheckDerivatives(&p, RandomPoint(p, &rng));
}

TEST(InverseStanceProblem, RejectsMalformedClearances) {
  const Scenario sc = LoadBiped();
  const Contact foot = sc.start_stance.contacts()[0];
  InverseStanceQuery q = BaseQuery(sc);
  q.stance = sc.start_stance.Without(foot.pair);
  q.clearance = ContactClearance{foot.pair, foot.placement, 0.03};
  EXPECT_NO_THROW(InverseStanceProblem(sc.system, q, SolverOptions(), nullptr, {}));
  InverseStanceQuery bad = q;
  bad.clearance->gap = -0.01;
  EXPECT_THROW(InverseStanceProblem(sc.system, bad, SolverOptions(), nullptr, {}), InputError);
  bad = q;
  bad.clearance->gap = std::nan("");
  EXPECT_THROW(InverseStanceProblem(sc.system, bad, SolverOptions(), nullptr, {}), InputError);
  bad = q;
  bad.clearance->placement.x = std::numeric_limits<double>::infinity();
  EXPECT_THROW(InverseStanceProblem(sc.system, bad, SolverOptions(), nullptr, {}), InputError);
  bad = q;
  bad.stance = sc.start_stance;  // the pair is in contact
  EXPECT_THROW(InverseStanceProblem(sc.system, bad, SolverOptions(), nullptr, {}), InputError);
  bad = q;
  std::swap(bad.clearance->pair.s1, bad.clearance->pair.s2);
  std::swap(bad.clearance->pair.r1, bad.clearance->pair.r2);
  EXPECT_THROW(InverseStanceProblem(sc.system, bad, SolverOptions(), nullptr, {}), InputError);
  bad = q;
  bad.clearance->pair.s1 = sc.system.num_surfaces();
  EXPECT_THROW(InverseStanceProblem(sc.system, bad, SolverOptions(), nullptr, {}), InputError);
  bad = q;
  bad.surface_targets = {SurfaceTarget{sc.system.num_surfaces(), Vector3::Zero()}};
  EXPECT_THROW(InverseStanceProblem(sc.system, bad, SolverOptions(), nullptr, {}), InputError);
  bad.surface_targets = {SurfaceTarget{foot.pair.s1, Vector3(0, std::nan(""), 0)}};
  EXPECT_THROW(InverseStanceProblem(sc.system, bad, SolverOptions(), nullptr, {}), InputError);
  bad.surface_targets.assign(kMaxSurfaceTargets + 1, SurfaceTarget{foot.pair.s1, Vector3::Zero()});
  EXPECT_THROW(InverseStanceProblem(sc.system, bad, SolverOptions(), nullptr, {}), InputError);
  bad = q;
  bad.type = QueryType::kType2;
  bad.removed = sc.start_stance.contacts()[1].pair;
  bad.stance = sc.start_stance.Without(foot.pair);
  EXPECT_THROW(InverseStanceProblem(sc.system, bad, SolverOptions(), nullptr, {}), InputError);
}

}  // namespace
}  // namespace mcsp

namespace mcsp {
namespace {

// A fingertip added on a curved ball patch: the placement moves the contact point over the
// sphere, so the frame derivatives by (x, y) enter the contact rows.
TEST(InverseStanceProblem, Type3OnCurvedPatchDerivativesMatchFiniteDifferences) {
  const Scenario sc =
      LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/dexterous_ball.pbtxt").scenario;
  InverseStanceQuery q;
  q.type = QueryType::kType3;
  const Contact first = sc.start_stance.contacts()[0];
  q.added = first.pair;
  q.stance = sc.start_stance.Without(first.pair);
  q.warm_start = sc.start_configuration;
  q.goal = sc.start_configuration;
  q.weights = sc.options.weights;
  q.component = {0, 1, 2, 3, 4};
  InverseStanceProblem p(sc.system, q, SolverOptions(), nullptr, {});
  std::mt19937 rng(4);
  Eigen::VectorXd x = RandomPoint(p, &rng);
  x.segment<3>(p.layout().placement_offset) << 0.012, -0.008, 0.4;
  CheckDerivatives(&p, x);
}

// A fingertip held 1 cm off its curved ball patch: both sides move (the ball is free), so the
// gap's turn with the ball enters the rows.
TEST(InverseStanceProblem, ClearanceOnAMovingCurvedPatchMatchesFiniteDifferences) {
  const Scenario sc =
      LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/dexterous_ball.pbtxt").scenario;
  InverseStanceQuery q = StartQuery(sc);
  const Contact first = sc.start_stance.contacts()[0];
  q.stance = sc.start_stance.Without(first.pair);
  q.clearance = ContactClearance{first.pair, Placement{0.004, -0.003, 0.2}, 0.01};
  InverseStanceProblem p(sc.system, q, SolverOptions(), nullptr, {});
  std::mt19937 rng(7);
  CheckDerivatives(&p, RandomPoint(p, &rng));
}

}  // namespace
}  // namespace mcsp

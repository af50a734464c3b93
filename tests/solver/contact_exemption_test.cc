// What a contact exempts from collision checks: the shapes carrying its two surfaces (and the
// bodies adjacent to them), not every other shape of the touched bodies; and the scenario's
// collision rules (ignore, check) on top of the automatic ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/kinematics.h"
#include "io/scenario_loader.h"
#include "solver/collision_model.h"
#include "solver/fcl_collision_checker.h"

namespace mcsp {
namespace {

using Shape = CollisionGeometry::Shape;

CollisionGeometry Box(const std::string& name, const Vector3& size, const Vector3& at) {
  CollisionGeometry g;
  g.shape = Shape::kBox;
  g.size = size;
  g.X_BG = MakeIsometry(Matrix3::Identity(), at);
  g.name = name;
  return g;
}

Body RigidBody(const std::string& name, std::vector<CollisionGeometry> geometries) {
  Body b;
  b.name = name;
  b.mass = 1.0;
  b.inertia = Matrix3::Identity();
  b.geometries = std::move(geometries);
  return b;
}

Surface Square(const std::string& name, int robot, const Isometry3& X_BS, double half) {
  Surface s;
  s.name = name;
  s.robot = robot;
  s.body = 0;
  s.X_BS = X_BS;
  s.polygon = {{-half, -half}, {half, -half}, {half, half}, {-half, half}};
  return s;
}

// One environment link carrying a ground slab and a 15 cm platform at x = 1, and a 0.2 m crate.
RobotSystem Site() {
  const Matrix3 down = RotationFromRpy(Vector3(M_PI, 0, 0));  // z into the slab
  RobotModel site(
      "site", RobotKind::kEnvironment,
      {RigidBody("site", {Box("ground", Vector3(4, 4, 0.1), Vector3(0, 0, -0.05)),
                          Box("platform", Vector3(0.4, 0.4, 0.15), Vector3(1, 0, 0.075))})});
  RobotModel crate("crate", RobotKind::kRigidObject,
                   {RigidBody("crate", {Box("", Vector3(0.2, 0.2, 0.2), Vector3::Zero())})});
  return RobotSystem(
      {site, crate},
      {Square("ground", 0, MakeIsometry(down, Vector3(0, 0, 0)), 2.0),
       Square("platform", 0, MakeIsometry(down, Vector3(1, 0, 0.15)), 0.2),
       Square("bottom", 1, MakeIsometry(Matrix3::Identity(), Vector3(0, 0, -0.1)), 0.1)});
}

Stance OnGround(const RobotSystem& system) {
  return Stance({Contact{
      system.MakePair(*system.FindSurface("crate/bottom"), *system.FindSurface("site/ground")),
      {}}});
}

TEST(ContactExemption, TheSurfaceNearestShapeCarriesIt) {
  const RobotSystem system = Site();
  const ContactShapes ground = ContactShapesOf(system, *system.FindSurface("site/ground"));
  EXPECT_EQ(ground.carrying, std::vector<int>{0});
  EXPECT_TRUE(ground.neighbours.empty()) << "the platform stands inside the ground's outline";
  const ContactShapes platform = ContactShapesOf(system, *system.FindSurface("site/platform"));
  EXPECT_EQ(platform.carrying, std::vector<int>{1});
  EXPECT_TRUE(platform.neighbours.empty()) << "the ground is 15 cm below the platform's outline";
  EXPECT_EQ(ContactShapesOf(system, *system.FindSurface("crate/bottom")).carrying,
            std::vector<int>{0});
}

// Two slabs meeting at a crease, one flat and one rising at 15 degrees from x = 0.4 (the generated
// hill terrain's first two patches): each is the other's neighbour at the shared edge.
TEST(ContactExemption, TerrainPatchesMeetingAtACreaseAreNeighbours) {
  const double a = 0.2621577617;
  CollisionGeometry slope = Box("P2", Vector3(0.6212254019, 1, 0.05), Vector3::Zero());
  slope.X_BG =
      MakeIsometry(RotationFromRpy(Vector3(0, -a, 0)), Vector3(0.7064791298, 0, 0.05635417474));
  RobotModel hill(
      "hill", RobotKind::kEnvironment,
      {RigidBody("terrain", {Box("P1", Vector3(0.8, 1, 0.05), Vector3(0, 0, -0.025)), slope})});
  const Matrix3 down = RotationFromRpy(Vector3(M_PI, 0, 0));
  const Vector3 p2_centre(0.4 + 0.3 * std::cos(a), 0, 0.3 * std::sin(a));
  const RobotSystem system(
      {hill},
      {Square("p1", 0, MakeIsometry(down, Vector3::Zero()), 0.4),
       Square("p2", 0, MakeIsometry(RotationFromRpy(Vector3(M_PI, -a, 0)), p2_centre), 0.3)});
  const ContactShapes p1 = ContactShapesOf(system, 0);
  EXPECT_EQ(p1.carrying, std::vector<int>{0});
  EXPECT_EQ(p1.neighbours, std::vector<int>{1});
  const ContactShapes p2 = ContactShapesOf(system, 1);
  EXPECT_EQ(p2.carrying, std::vector<int>{1});
  EXPECT_EQ(p2.neighbours, std::vector<int>{0});
}

TEST(ContactExemption, AContactOnTheGroundStillChecksThePlatformBeside) {
  const RobotSystem system = Site();
  const CollisionModel model(system);
  const FclCollisionChecker checker(system, model);
  // No contact: one body pair, both site shapes.
  const std::vector<CollisionPair> free = checker.PairsFor(Stance(), {});
  ASSERT_EQ(free.size(), 1u);
  EXPECT_EQ(free[0].geometry_a, -1);
  // On the ground: only the platform shape is left, as a geometry pair.
  const std::vector<CollisionPair> pairs = checker.PairsFor(OnGround(system), {});
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].a, (BodyRef{0, 0}));
  EXPECT_EQ(pairs[0].geometry_a, 1);
  EXPECT_EQ(pairs[0].geometry_b, 0);
  EXPECT_EQ(CollisionPairName(system, pairs[0]), "site/site[platform] - crate/crate[0]");

  // The crate resting on the ground at x = 0.5: 0.2 m from the platform's side (x = 0.8).
  SystemConfiguration q(2);
  q[1] = system.robot(1).NeutralConfiguration();
  q[1].head<3>() = Vector3(0.5, 0, 0.1);
  const std::vector<CollisionDistance> d = checker.Distances(q, pairs);
  EXPECT_NEAR(d[0].distance, 0.2, 1e-9);
  // Pushed into the platform: the check sees it, where exempting the whole link saw nothing.
  q[1].head<3>() = Vector3(0.85, 0, 0.1);
  const CollisionCheck c = checker.Check(q, OnGround(system), {});
  EXPECT_EQ(c.pairs, 1);
  EXPECT_NEAR(c.min_distance, -0.15, 1e-9);  // 0.95 - 0.8 along x, the cheapest way out
  EXPECT_EQ(c.pair, "site/site[platform] - crate/crate[0]");
}

TEST(ContactExemption, GeometryPairsAreOrderInsensitive) {
  const RobotSystem system = Site();
  const CollisionModel model(system);
  CollisionPairOptions options;
  // Given crate first: geometry indices follow their bodies.
  options.excluded = {CollisionPair{{1, 0}, {0, 0}, 0, 1}};
  const std::vector<CollisionPair> pairs = model.Pairs(options);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].geometry_a, 0);  // site's ground is left; its platform is exempt
  EXPECT_EQ(pairs[0].geometry_b, 0);
  options.excluded.push_back(CollisionPair{{0, 0}, {1, 0}, 0, -1});
  EXPECT_TRUE(model.Pairs(options).empty());
}

// base - upper - lower on revolute joints, lower's sphere overlapping base at neutral.
RobotSystem Chain() {
  auto link = [](const std::string& name, int parent, double z, CollisionGeometry g) {
    Body b = RigidBody(name, {g});
    b.parent = parent;
    if (parent >= 0) {
      b.joint.name = name + "_joint";
      b.joint.type = JointType::kRevolute;
      b.joint.X_PJ = MakeIsometry(Matrix3::Identity(), Vector3(0, 0, z));
      b.joint.axis = Vector3::UnitY();
      b.joint.limits.lower = -2.0;
      b.joint.limits.upper = 2.0;
      b.joint.limits.effort = 10.0;
    }
    return b;
  };
  CollisionGeometry sphere;
  sphere.shape = Shape::kSphere;
  sphere.size = Vector3(0.05, 0, 0);
  sphere.X_BG = MakeIsometry(Matrix3::Identity(), Vector3(0, 0, -0.9));
  return RobotSystem(
      {RobotModel("chain", RobotKind::kFixedBase,
                  {link("base", -1, 0, Box("", Vector3(0.2, 0.2, 0.2), Vector3::Zero())),
                   link("upper", 0, 0.3, Box("", Vector3(0.1, 0.1, 0.1), {0, 0, 0.4})),
                   link("lower", 1, 0.6, sphere)})},
      {});
}

TEST(CollisionRules, IgnoreDropsAPairAndCheckRestoresAnAutomaticOne) {
  RobotSystem system = Chain();
  const BodyRef base{0, 0}, upper{0, 1}, lower{0, 2};
  // Automatic: base-upper and upper-lower adjacent, base-lower overlapping at neutral.
  EXPECT_TRUE(CollisionModel(system).Pairs({}).empty());
  CollisionRules rules;
  rules.check = {{upper, base}, {base, lower}};
  system.SetCollisionRules(rules);
  const std::vector<CollisionPair> checked = CollisionModel(system).Pairs({});
  ASSERT_EQ(checked.size(), 2u);
  EXPECT_TRUE(SameBodies(checked[0], CollisionPair{base, upper}));
  EXPECT_TRUE(SameBodies(checked[1], CollisionPair{base, lower}));
  EXPECT_TRUE(CollisionModel(system).TouchingPairs().empty()) << "check wins over touching";
  rules.ignore = {{lower, base}};
  system.SetCollisionRules(rules);
  const std::vector<CollisionPair> left = CollisionModel(system).Pairs({});
  ASSERT_EQ(left.size(), 1u) << "ignore wins over check";
  EXPECT_TRUE(SameBodies(left[0], CollisionPair{base, upper}));
}

TEST(CollisionRules, UnknownBodiesAndStaticPairsAreRefused) {
  RobotSystem system = Site();
  CollisionRules rules;
  rules.ignore = {{{1, 0}, {1, 3}}};
  EXPECT_THROW(system.SetCollisionRules(rules), InputError);
  rules.ignore.clear();
  rules.check = {{{0, 0}, {0, 0}}};
  EXPECT_THROW(system.SetCollisionRules(rules), InputError);
}

// A field of 100 stepping stones, one link of 100 boxes (generated at build time): each stone's
// surface is carried by its own box alone (the stones are 10 cm apart), and the checker's
// shortcuts for far shapes (bounds instead of distances past a threshold, the closest pair found
// nearest bound first) give the answers of measuring every pair.
class SteppingStones : public ::testing::Test {
 protected:
  void SetUp() override {
    sc_ = LoadScenarioFile(std::string(MCSP_BINARY_DIR) +
                           "/stepping_stones/stepping_stones_100.pbtxt")
              .scenario;
  }
  Scenario sc_;
};

TEST_F(SteppingStones, EachStoneCarriesItsOwnSurfaceOnly) {
  const RobotSystem& sys = sc_.system;
  int stones = 0;
  for (int s = 0; s < sys.num_surfaces(); ++s) {
    if (sys.robot(sys.surface(s).robot).kind() != RobotKind::kEnvironment) continue;
    const ContactShapes shapes = ContactShapesOf(sys, s);
    // Stones are listed in the same order in the URDF and the scenario.
    EXPECT_EQ(shapes.carrying, std::vector<int>{stones}) << sys.SurfaceName(s);
    EXPECT_TRUE(shapes.neighbours.empty()) << sys.SurfaceName(s);
    ++stones;
  }
  EXPECT_EQ(stones, 100);
}

TEST_F(SteppingStones, FarPairsCostNoDistanceAndChangeNoAnswer) {
  const RobotSystem& sys = sc_.system;
  const CollisionModel model(sys);
  const FclCollisionChecker checker(sys, model);
  const int robot = *sys.FindRobot("hrp2");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> noise(-0.4, 0.4);
  int bounded = 0, exact = 0;
  for (int sample = 0; sample < 8; ++sample) {
    SystemConfiguration q = sc_.start_configuration;
    Eigen::VectorXd& x = q[static_cast<size_t>(robot)];
    if (sample > 0) {
      x[0] += noise(rng);
      x[2] += 0.2 * noise(rng);
      for (int k = 7; k < x.size(); ++k) x[k] += noise(rng);
    }
    const std::vector<CollisionPair> pairs = checker.PairsFor(sc_.start_stance, {});
    const std::vector<CollisionDistance> all = checker.Distances(q, pairs);
    const double beyond = 0.1;
    const std::vector<CollisionDistance> cut = checker.Distances(q, pairs, beyond);
    ASSERT_EQ(all.size(), cut.size());
    size_t closest = 0;
    for (size_t i = 0; i < all.size(); ++i) {
      if (all[i].distance < all[closest].distance) closest = i;
      if (cut[i].distance == all[i].distance && cut[i].p_WA == all[i].p_WA) {
        ++exact;
        continue;
      }
      ++bounded;
      EXPECT_GT(cut[i].distance, beyond) << CollisionPairName(sys, pairs[i]);
      EXPECT_LE(cut[i].distance, all[i].distance) << CollisionPairName(sys, pairs[i]);
    }
    const CollisionCheck check = checker.Check(q, sc_.start_stance, {});
    EXPECT_EQ(check.min_distance, all[closest].distance) << "sample " << sample;
    EXPECT_EQ(check.pair, CollisionPairName(sys, pairs[closest])) << "sample " << sample;
    EXPECT_EQ(check.pairs, static_cast<int>(pairs.size()));
  }
  EXPECT_GT(bounded, 10 * exact);  // most pairs of the field are far from the humanoid
  EXPECT_GT(exact, 0);
}

}  // namespace
}  // namespace mcsp

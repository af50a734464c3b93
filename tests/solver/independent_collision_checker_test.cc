// The validator's second collision path: known answers for every shape kind (including the
// turned box FCL's libccd alone gets wrong), intersections as -infinity, non-finite poses as
// NaN, agreement with the solver's CollisionModel on seeded random poses of robot-sized shapes,
// and the validator failing a step whose shapes intersect when no contact exempts them.
#include "solver/independent_collision_checker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/validator.h"
#include "solver/collision_model.h"
#include "tests/core/test_robots.h"
#include "tests/solver/shape_cases.h"

namespace mcsp {
namespace {

using namespace mcsp::testing;  // NOLINT: the shared shape cases
using Shape = CollisionGeometry::Shape;

const Vector3 kUnitBox(1, 1, 1);
constexpr double kInf = std::numeric_limits<double>::infinity();

// Objects, their solver model, the solver's pair rule and the checker under test.
struct Objects {
  explicit Objects(const std::vector<std::vector<CollisionGeometry>>& shapes)
      : system(Robots(shapes), {}), model(system), pairs(system, model), checker(system, pairs) {}
  static std::vector<RobotModel> Robots(const std::vector<std::vector<CollisionGeometry>>& shapes) {
    std::vector<RobotModel> out;
    for (size_t i = 0; i < shapes.size(); ++i) {
      out.push_back(Object("object" + std::to_string(i), shapes[i]));
    }
    return out;
  }
  RobotSystem system;
  CollisionModel model;
  FclCollisionChecker pairs;
  IndependentCollisionChecker checker;
};

TEST(IndependentCollisionChecker, KnownAnswers) {
  const Objects boxes({{Geom(Shape::kBox, kUnitBox)}, {Geom(Shape::kBox, kUnitBox)}});
  EXPECT_NEAR(boxes.checker.Distance(P(0, 1), At({0, 0, 0}), At({3.25, 0, 0})), 2.25, 1e-9);
  EXPECT_NEAR(boxes.checker.Distance(P(0, 1), At({0, 0, 0}), At({-2.25, 0.3, -0.2})), 1.25, 1e-9);
  // Turned 45 degrees about z, B's vertical edge is at x = 2 - sqrt(1/2). libccd's GJK alone
  // answers 0.937 here; the smaller of the two solvers' answers is right.
  const Matrix3 Rz = Eigen::AngleAxisd(M_PI / 4, Vector3::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(boxes.checker.Distance(P(0, 1), At({0, 0, 0}), At({2, 0, 0}, Rz)),
              1.5 - std::sqrt(0.5), 1e-9);

  const Objects sphere_box({{Geom(Shape::kBox, kUnitBox)}, {Geom(Shape::kSphere, {0.1, 0, 0})}});
  EXPECT_NEAR(sphere_box.checker.Distance(P(0, 1), At({0, 0, 0}), At({1, 0, 0})), 0.4, 1e-9);
  // Beyond a corner: from (0.5, 0.5, 0.5) to the centre (1, 1, 1), less the radius.
  EXPECT_NEAR(sphere_box.checker.Distance(P(0, 1), At({0, 0, 0}), At({1, 1, 1})),
              std::sqrt(0.75) - 0.1, 1e-9);

  // A cylinder of radius 0.1 and length 1, standing, then lying across above the box.
  const Objects cylinder_box(
      {{Geom(Shape::kBox, kUnitBox)}, {Geom(Shape::kCylinder, {0.1, 1.0, 0})}});
  EXPECT_NEAR(cylinder_box.checker.Distance(P(0, 1), At({0, 0, 0}), At({1, 0, 0})), 0.4, 1e-6);
  const Matrix3 Rx = Eigen::AngleAxisd(M_PI / 2, Vector3::UnitX()).toRotationMatrix();
  EXPECT_NEAR(cylinder_box.checker.Distance(P(0, 1), At({0, 0, 0}), At({0, 0, 1}, Rx)), 0.4, 1e-6);

  // A mesh's hull of a unit cube measures like the box primitive, offset in its body frame.
  const Objects hull_box(
      {{Geom(Shape::kBox, kUnitBox)}, {Hull(BoxCorners(kUnitBox), At({0.25, 0, 0}))}});
  EXPECT_NEAR(hull_box.checker.Distance(P(0, 1), At({0, 0, 0}), At({3, 0, 0})), 2.25, 1e-9);
  EXPECT_NEAR(hull_box.checker.Distance(P(0, 1), At({0, 0, 0}), At({1.5, 0, 0}, Rz)),
              1.0 - 0.75 * std::sqrt(0.5), 1e-6);
}

TEST(IndependentCollisionChecker, TheNearestGeometryOfABodyCountsAndAPairMayNameOne) {
  const Objects o({{Geom(Shape::kBox, kUnitBox)},
                   {Geom(Shape::kBox, kUnitBox, At({3, 0, 0})),
                    Geom(Shape::kSphere, {0.5, 0, 0}, At({0, 2, 0}))}});
  EXPECT_NEAR(o.checker.Distance(P(0, 1), At({0, 0, 0}), At({0, 0, 0})), 1.0, 1e-9);
  CollisionPair only_box = P(0, 1);
  only_box.geometry_b = 0;
  EXPECT_NEAR(o.checker.Distance(only_box, At({0, 0, 0}), At({0, 0, 0})), 2.0, 1e-9);
}

TEST(IndependentCollisionChecker, IntersectingShapesAreMinusInfinityAndNonFinitePosesNaN) {
  const Objects boxes({{Geom(Shape::kBox, kUnitBox)}, {Geom(Shape::kBox, kUnitBox)}});
  EXPECT_EQ(boxes.checker.Distance(P(0, 1), At({0, 0, 0}), At({0.99, 0, 0})), -kInf);
  EXPECT_EQ(boxes.checker.Distance(P(0, 1), At({0, 0, 0}), At({0.2, 0.1, 0})), -kInf);
  const Objects round(
      {{Geom(Shape::kCylinder, {0.5, 1.0, 0})}, {Geom(Shape::kSphere, {0.5, 0, 0})}});
  EXPECT_EQ(round.checker.Distance(P(0, 1), At({0, 0, 0}), At({0.999, 0, 0})), -kInf);
  Isometry3 bad = At({1, 0, 0});
  bad.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(boxes.checker.Distance(P(0, 1), At({0, 0, 0}), bad)));
}

// The two paths share FCL and nothing else; on robot-sized shapes in seeded random poses at
// known distances (placed by the model) they agree within the validator's tolerance, and
// every penetration the model measures is an intersection here.
TEST(IndependentCollisionChecker, AgreesWithTheSolversModelOnRandomPoses) {
  const std::vector<ShapeCase> shapes = RobotSizedShapes();
  std::mt19937 rng(7);
  int compared = 0;
  double worst = 0.0;
  for (size_t i = 0; i < shapes.size(); ++i) {
    for (size_t j = 0; j < shapes.size(); ++j) {
      const Objects o({{shapes[i].geometry}, {shapes[j].geometry}});
      for (int k = 0; k < 6; ++k) {
        const double target = std::vector<double>{0.004, 0.02, 0.15, -0.01, 0.005, 0.3}[k];
        const Isometry3 X_WA = At(0.3 * RandomUnit(&rng), RandomRotation(&rng));
        const Isometry3 X_WB =
            PlaceAtDistance(o.model, P(0, 1), X_WA, shapes[i].geometry, RandomRotation(&rng),
                            shapes[j].geometry, RandomUnit(&rng), target);
        const double model = o.model.Distance(P(0, 1), X_WA, X_WB).distance;
        const double second = o.checker.Distance(P(0, 1), X_WA, X_WB);
        const std::string what = std::string(shapes[i].name) + " - " + shapes[j].name +
                                 ", target " + std::to_string(target);
        if (model < -1e-6) {
          EXPECT_EQ(second, -kInf) << what << ": model " << model;
        } else if (model > 1e-6) {
          EXPECT_NEAR(second, model, 1e-5) << what;
          worst = std::max(worst, std::abs(second - model));
        }
        ++compared;
      }
    }
  }
  std::printf("  %d poses compared, largest separated difference %.2e m\n", compared, worst);
}

// The validator's verdict through this checker: a cube resting on the ground through a contact
// is valid (the contact exempts the pair; a post stays checked), the same cube sunk 2 cm with no
// contact declared fails as intersecting, and one hovering 3 mm above fails the 5 mm margin by its
// distance.
TEST(IndependentCollisionChecker, TheValidatorFailsAStepWhoseShapesIntersect) {
  Body ground;
  ground.name = "ground";
  ground.geometries.push_back(Geom(Shape::kBox, {4, 4, 0.1}, At({0, 0, -0.05})));
  const RobotModel cube = testing::MakeCube();
  Body post;  // a second environment body the cube is always checked against
  post.name = "post";
  post.geometries.push_back(Geom(Shape::kBox, {0.2, 0.2, 1.0}, At({1, 0, 0.5})));
  const RobotSystem system({RobotModel("ground", RobotKind::kEnvironment, {ground}),
                            RobotModel("post", RobotKind::kEnvironment, {post}), cube},
                           {testing::MakeGroundTop(0), testing::MakeCubeBottom(2)});
  const CollisionModel model(system);
  const FclCollisionChecker pairs(system, model);
  const IndependentCollisionChecker checker(system, pairs);

  const SurfacePair pair = system.MakePair(1, 0);
  const Stance resting({Contact{pair, Placement{0.0, 0.0, 0.0}}});
  const Stance none;
  const double weight = system.robot(2).body(0).mass * 9.81;
  ContactForce f;
  f.vertex_forces.assign(4, Vector3(0, 0, weight / 4));
  const std::vector<ContactForce> forces = {f};
  const std::vector<ContactForce> no_forces;
  SystemConfiguration q = {Eigen::VectorXd(), Eigen::VectorXd(),
                           system.robot(2).NeutralConfiguration()};
  auto validate = [&](const Stance& stance, const std::vector<ContactForce>& fs) {
    ValidationInput in;
    in.geometry = &stance;
    in.forces = &stance;
    in.contact_forces = &fs;
    in.q = &q;
    in.collisions = &checker;
    in.collision_margin = 0.005;
    return Validate(system, in);
  };

  q[2][2] = 0.1;
  const ValidationReport ok = validate(resting, forces);
  EXPECT_TRUE(ok.ok) << (ok.failures.empty() ? "" : ok.failures.front());
  EXPECT_NEAR(ok.min_distance, 0.8, 1e-9);  // to the post: the contact exempts the ground
  EXPECT_EQ(ok.collision_pairs, 1);

  q[2][2] = 0.08;
  const ValidationReport sunk = validate(none, no_forces);
  EXPECT_FALSE(sunk.ok);
  EXPECT_EQ(sunk.min_distance, -kInf);
  bool named = false;
  for (const std::string& s : sunk.failures) {
    named = named || s == "collision ground/ground - cube/cube: the shapes intersect";
  }
  EXPECT_TRUE(named) << ::testing::PrintToString(sunk.failures);

  q[2][2] = 0.103;
  const ValidationReport close = validate(none, no_forces);
  EXPECT_FALSE(close.ok);
  EXPECT_NEAR(close.min_distance, 0.003, 1e-9);
  bool margin = false;
  for (const std::string& s : close.failures) {
    margin = margin || s.rfind("collision ground/ground - cube/cube: distance", 0) == 0;
  }
  EXPECT_TRUE(margin) << ::testing::PrintToString(close.failures);
}

}  // namespace
}  // namespace mcsp

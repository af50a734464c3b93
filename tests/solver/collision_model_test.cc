// CollisionModel: distances with known answers (separated, touching, penetrating), the
// penetration contract checked through FCL's own separated distance, the distance gradient
// against central finite differences of rigid motions, the pair list of the humanoid and its
// collision-free half-sitting posture. Randomness is seeded.
#include "solver/collision_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/kinematics.h"
#include "io/convex_hull_builder.h"
#include "io/urdf_loader.h"
#include "tests/solver/shape_cases.h"

namespace mcsp {
namespace {

using namespace mcsp::testing;  // NOLINT: the shared shape cases
using Shape = CollisionGeometry::Shape;

// The contract every result must meet, whatever the case.
void ExpectConsistent(const CollisionDistance& d) {
  EXPECT_NEAR(d.normal_W.norm(), 1.0, 1e-12);
  EXPECT_LT((d.p_WB - d.p_WA - d.distance * d.normal_W).norm(), 1e-9) << "distance " << d.distance;
}

void ExpectVec(const Vector3& actual, const Vector3& expected, double tol) {
  EXPECT_LT((actual - expected).norm(), tol)
      << "actual (" << actual.transpose() << ") expected (" << expected.transpose() << ")";
}

const Vector3 kUnitBox(1, 1, 1);
const Vector3 kUnitCylinder(0.5, 1.0, 0.0);  // radius 0.5, length 1 along z
const Vector3 kHalfSphere(0.5, 0.0, 0.0);    // radius 0.5

TEST(CollisionDistance, BoxBoxKnownAnswers) {
  const CollisionModel m =
      ObjectsModel({{Geom(Shape::kBox, kUnitBox)}, {Geom(Shape::kBox, kUnitBox)}});
  const CollisionDistance d = m.Distance(P(0, 1), At({0, 0, 0}), At({3.25, 0, 0}));
  EXPECT_NEAR(d.distance, 2.25, 1e-12);
  EXPECT_NEAR(d.p_WA.x(), 0.5, 1e-12);
  EXPECT_NEAR(d.p_WB.x(), 2.75, 1e-12);
  ExpectVec(d.normal_W, Vector3::UnitX(), 1e-12);
  ExpectConsistent(d);

  EXPECT_NEAR(m.Distance(P(0, 1), At({0, 0, 0}), At({2.25, 0.3, -0.2})).distance, 1.25, 1e-12);
  // B swapped to the -x side: the normal follows B.
  const CollisionDistance back = m.Distance(P(0, 1), At({0, 0, 0}), At({-2.25, 0, 0}));
  EXPECT_NEAR(back.distance, 1.25, 1e-12);
  ExpectVec(back.normal_W, -Vector3::UnitX(), 1e-12);
  // B turned 45 degrees about z presents its vertical edge at x = 2 - sqrt(2)/2. FCL's libccd
  // GJK answers 0.937 here (a non-minimal pair of points); GST_INDEP is right.
  const Matrix3 Rz = Eigen::AngleAxisd(M_PI / 4, Vector3::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(m.Distance(P(0, 1), At({0, 0, 0}), At({2, 0, 0}, Rz)).distance, 1.5 - std::sqrt(0.5),
              1e-12);
}

TEST(CollisionDistance, SphereKnownAnswers) {
  const CollisionModel m = ObjectsModel({{Geom(Shape::kSphere, kHalfSphere)},
                                         {Geom(Shape::kSphere, Vector3(0.25, 0, 0))},
                                         {Geom(Shape::kBox, kUnitBox)}});
  const Vector3 dir = Vector3(1, -2, 2) / 3.0;
  const CollisionDistance ss = m.Distance(P(0, 1), At({0, 0, 0}), At(2.0 * dir));
  EXPECT_NEAR(ss.distance, 1.25, 1e-12);
  ExpectVec(ss.p_WA, 0.5 * dir, 1e-12);
  ExpectVec(ss.p_WB, 1.75 * dir, 1e-12);
  ExpectVec(ss.normal_W, dir, 1e-12);

  // Sphere A facing box face x = 1.5; then the box's corner (1.5, 1.5, 1.5).
  const CollisionDistance sb = m.Distance(P(0, 2), At({0, 0, 0}), At({2, 0.3, 0.2}));
  EXPECT_NEAR(sb.distance, 1.0, 1e-12);
  ExpectVec(sb.p_WB, Vector3(1.5, 0, 0), 1e-12);
  EXPECT_NEAR(m.Distance(P(0, 2), At({0, 0, 0}), At({2, 2, 2})).distance,
              1.5 * std::sqrt(3.0) - 0.5, 1e-12);
  // Same pair listed box first: witness points and normal swap roles.
  const CollisionDistance bs = m.Distance(P(2, 0), At({2, 0.3, 0.2}), At({0, 0, 0}));
  EXPECT_NEAR(bs.distance, 1.0, 1e-12);
  ExpectVec(bs.p_WA, Vector3(1.5, 0, 0), 1e-12);
  ExpectVec(bs.p_WB, Vector3(0.5, 0, 0), 1e-12);
  ExpectVec(bs.normal_W, -Vector3::UnitX(), 1e-12);
}

TEST(CollisionDistance, CylinderBoxKnownAnswers) {
  const CollisionModel m =
      ObjectsModel({{Geom(Shape::kCylinder, kUnitCylinder)}, {Geom(Shape::kBox, kUnitBox)}});
  // Side against face, cap against face, rim against the box edge {x = 1.5, z = 1.5}.
  // GJK on the round side converges to its tolerance only, hence 1e-9.
  const CollisionDistance side = m.Distance(P(0, 1), At({0, 0, 0}), At({2, 0.1, 0.1}));
  EXPECT_NEAR(side.distance, 1.0, 1e-9);
  ExpectVec(side.normal_W, Vector3::UnitX(), 1e-6);
  const CollisionDistance cap = m.Distance(P(0, 1), At({0, 0, 0}), At({0.1, 0.2, 2}));
  EXPECT_NEAR(cap.distance, 1.0, 1e-9);
  ExpectVec(cap.normal_W, Vector3::UnitZ(), 1e-6);
  const CollisionDistance rim = m.Distance(P(0, 1), At({0, 0, 0}), At({2, 0, 2}));
  EXPECT_NEAR(rim.distance, std::sqrt(2.0), 1e-9);
  ExpectVec(rim.p_WA, Vector3(0.5, 0, 0.5), 1e-5);
  ExpectVec(rim.p_WB, Vector3(1.5, 0, 1.5), 1e-5);
  ExpectConsistent(rim);
}

TEST(CollisionDistance, AxisAlignedCylindersKnownAnswers) {
  // Symmetric poses like these are where libccd's GJK returns non-minimal distances (off by
  // centimetres); the certified answer must still be exact.
  const CollisionModel m = ObjectsModel({{Geom(Shape::kCylinder, Vector3(0.3, 1.0, 0))},
                                         {Geom(Shape::kCylinder, Vector3(0.2, 0.6, 0))}});
  const Matrix3 Ry = Eigen::AngleAxisd(M_PI / 2, Vector3::UnitY()).toRotationMatrix();
  struct Case {
    const char* what;
    Isometry3 X_WB;
    double distance;
    Vector3 normal;
  };
  const Case cases[] = {
      {"side by side", At({1, 0, 0.1}), 0.5, Vector3::UnitX()},
      {"stacked on the axis", At({0, 0, 1.2}), 0.4, Vector3::UnitZ()},
      // B lies along x above A: A's cap at z = 0.5, B's lowest line at z = 1.8.
      {"crossed above the cap", At({0, 0, 2}, Ry), 1.3, Vector3::UnitZ()},
      {"side by side, 45 degrees around", At({0.5, 0.5, 0}), std::sqrt(0.5) - 0.5,
       Vector3(1, 1, 0).normalized()},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const CollisionDistance d = m.Distance(P(0, 1), At({0, 0, 0}), c.X_WB);
    EXPECT_NEAR(d.distance, c.distance, 1e-8);
    ExpectVec(d.normal_W, c.normal, 1e-6);
    ExpectConsistent(d);
  }
}

TEST(CollisionDistance, ConvexCubeMeasuresLikeTheBoxPrimitive) {
  // The hull of a box's corners is that box: every distance, separated or penetrating, must
  // equal the primitive's (box-box is exact: GJK on polytopes, SAT for penetration).
  const Vector3 size(0.3, 0.2, 0.1);
  const CollisionModel m = ObjectsModel({{Geom(Shape::kBox, size)},
                                         {Hull(BoxCorners(size))},
                                         {Geom(Shape::kBox, Vector3(0.25, 0.15, 0.2))}});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> offset(-0.35, 0.35);
  int separated = 0;
  int penetrating = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Isometry3 X_WA = At(Vector3::Zero(), RandomRotation(&rng));
    const Isometry3 X_WB = At(Vector3(offset(rng), offset(rng), offset(rng)), RandomRotation(&rng));
    const CollisionDistance box = m.Distance(P(0, 2), X_WA, X_WB);
    const CollisionDistance hull = m.Distance(P(1, 2), X_WA, X_WB);
    ExpectConsistent(hull);
    (box.distance > 0 ? separated : penetrating) += 1;
    EXPECT_NEAR(hull.distance, box.distance, box.distance > 0 ? 1e-9 : 1e-6) << "trial " << trial;
    if (box.distance > 1e-3) {
      EXPECT_LT((hull.normal_W - box.normal_W).norm(), 1e-6);
    }
  }
  EXPECT_GT(separated, 50);
  EXPECT_GT(penetrating, 50);
}

TEST(CollisionDistance, GeometryPosesInBodyFrameAreApplied) {
  // The sphere sits 1 m along the body's x axis; the body is turned 90 degrees about z, so
  // the sphere ends up at world (0, 1, 0), 1.5 from the box centred at (0, 3, 0).
  const Isometry3 X_BG = At({1, 0, 0});
  const CollisionModel m =
      ObjectsModel({{Geom(Shape::kSphere, kHalfSphere, X_BG)}, {Geom(Shape::kBox, kUnitBox)}});
  const Matrix3 Rz = Eigen::AngleAxisd(M_PI / 2, Vector3::UnitZ()).toRotationMatrix();
  const CollisionDistance d = m.Distance(P(0, 1), At({0, 0, 0}, Rz), At({0, 3, 0}));
  EXPECT_NEAR(d.distance, 1.0, 1e-12);
  ExpectVec(d.normal_W, Vector3::UnitY(), 1e-12);
}

TEST(CollisionDistance, BodyDistanceIsTheMinimumOverGeometries) {
  // Body 0: spheres at x = 0 and x = 5; the box at x = 6.5 is 0.5 from the second one only.
  const CollisionModel m = ObjectsModel(
      {{Geom(Shape::kSphere, kHalfSphere), Geom(Shape::kSphere, kHalfSphere, At({5, 0, 0}))},
       {Geom(Shape::kBox, kUnitBox)}});
  EXPECT_EQ(m.NumGeometries({0, 0}), 2);
  const CollisionDistance d = m.Distance(P(0, 1), At({0, 0, 0}), At({6.5, 0, 0}));
  EXPECT_NEAR(d.distance, 0.5, 1e-12);
  ExpectVec(d.p_WA, Vector3(5.5, 0, 0), 1e-12);
  // Moved near the first sphere, the box is penetrated by it: the minimum is negative.
  EXPECT_NEAR(m.Distance(P(0, 1), At({0, 0, 0}), At({0.9, 0, 0})).distance, -0.1, 1e-12);
}

TEST(CollisionDistance, PenetrationKnownAnswers) {
  const CollisionModel m = ObjectsModel({{Geom(Shape::kBox, kUnitBox)},
                                         {Geom(Shape::kBox, kUnitBox)},
                                         {Geom(Shape::kSphere, kHalfSphere)},
                                         {Geom(Shape::kSphere, Vector3(0.2, 0, 0))},
                                         {Geom(Shape::kCylinder, kUnitCylinder)},
                                         {Geom(Shape::kCylinder, Vector3(0.3, 1.0, 0))},
                                         {Geom(Shape::kCylinder, Vector3(0.3, 1.0, 0))}});
  struct Case {
    const char* what;
    CollisionPair pair;
    Vector3 p_A, p_B;
    double distance;
    Vector3 normal;
  };
  const Case cases[] = {
      {"box-box along +x", P(0, 1), {0, 0, 0}, {0.8, 0.1, 0.05}, -0.2, Vector3::UnitX()},
      {"box-box along -x", P(0, 1), {0, 0, 0}, {-0.8, 0.1, 0.05}, -0.2, -Vector3::UnitX()},
      {"box-box along z", P(0, 1), {0, 0, 0}, {0.1, -0.2, 0.95}, -0.05, Vector3::UnitZ()},
      {"sphere-sphere", P(2, 3), {0, 0, 0}, {0, 0.5, 0}, -0.2, Vector3::UnitY()},
      // Centre of the small sphere inside the box, 0.1 from its -x face: push the box +x.
      {"sphere inside box", P(3, 0), {0, 0, 0}, {0.4, 0, 0}, -0.3, Vector3::UnitX()},
      {"cylinder side into box", P(4, 0), {0, 0, 0}, {0.9, 0.1, 0.1}, -0.1, Vector3::UnitX()},
      {"cylinder cap into box", P(4, 0), {0, 0, 0}, {0.05, 0, 0.9}, -0.1, Vector3::UnitZ()},
      {"parallel cylinders", P(5, 6), {0, 0, 0}, {0.5, 0, 0.2}, -0.1, Vector3::UnitX()},
      {"sphere in cylinder", P(4, 2), {0, 0, 0}, {0, 0.6, 0.1}, -0.4, Vector3::UnitY()},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const CollisionDistance d = m.Distance(c.pair, At(c.p_A), At(c.p_B));
    EXPECT_NEAR(d.distance, c.distance, 1e-9);
    ExpectVec(d.normal_W, c.normal, 1e-6);
    ExpectConsistent(d);
  }
}

TEST(CollisionDistance, TouchingShapesGetAUsableNormal) {
  // A foot-like box standing exactly on a ground box, a cylinder on its cap, a sphere: FCL's
  // witness points coincide there and give no direction by themselves.
  const CollisionModel m = ObjectsModel({{Geom(Shape::kBox, Vector3(10, 10, 0.1))},
                                         {Geom(Shape::kBox, Vector3(0.23, 0.131, 0.03))},
                                         {Geom(Shape::kCylinder, Vector3(0.05, 0.2, 0))},
                                         {Geom(Shape::kSphere, Vector3(0.1, 0, 0))}});
  const Isometry3 ground = At({0, 0, -0.05});
  const double heights[] = {0.015, 0.1, 0.1};
  for (int body = 1; body <= 3; ++body) {
    SCOPED_TRACE("body " + std::to_string(body));
    const CollisionDistance d = m.Distance(P(0, body), ground, At({0.3, -0.2, heights[body - 1]}));
    EXPECT_NEAR(d.distance, 0.0, 1e-9);
    ExpectVec(d.normal_W, Vector3::UnitZ(), 1e-9);
    ExpectConsistent(d);
  }
}

TEST(CollisionDistance, PenetrationDepthIsSeparatingAndTight) {
  // For random penetrations of every shape pair, checked by FCL's GJK (which decides the sign
  // of every distance below): translating B along the normal by the reported depth plus 1e-7
  // separates the shapes, and by the depth minus 1e-6 does not. So the depth is an upper bound
  // (as it is by construction) and no shorter translation along the normal exists.
  const std::vector<ShapeCase> shapes = RobotSizedShapes();
  std::vector<std::vector<CollisionGeometry>> objects;
  for (const ShapeCase& s : shapes) objects.push_back({s.geometry});
  const CollisionModel m = ObjectsModel(objects);
  std::mt19937 rng(20240601);
  std::uniform_real_distribution<double> depth(0.0, 0.03);
  for (int a = 0; a < static_cast<int>(shapes.size()); ++a) {
    for (int b = a; b < static_cast<int>(shapes.size()); ++b) {
      const CollisionPair pair = P(a, b);
      const std::string name = std::string(shapes[static_cast<size_t>(a)].name) + "-" +
                               shapes[static_cast<size_t>(b)].name;
      for (int trial = 0; trial < 60; ++trial) {
        const Isometry3 X_WA = At(Vector3::Zero(), RandomRotation(&rng));
        const Matrix3 R_WB = RandomRotation(&rng);
        const Vector3 dir = RandomUnit(&rng);
        const Isometry3 X_WB =
            PlaceAtDistance(m, pair, X_WA, objects[static_cast<size_t>(a)][0], R_WB,
                            objects[static_cast<size_t>(b)][0], dir, -depth(rng));
        const CollisionDistance d = m.Distance(pair, X_WA, X_WB);
        ASSERT_LE(d.distance, 1e-9) << name << " trial " << trial;
        ExpectConsistent(d);
        auto moved = [&](double t) {
          Isometry3 X = X_WB;
          X.translation() += t * d.normal_W;
          return m.Distance(pair, X_WA, X).distance;
        };
        EXPECT_GT(moved(-d.distance + 1e-7), 0.0) << name << " trial " << trial;
        if (d.distance < -1e-5) {
          EXPECT_LT(moved(-d.distance - 1e-6), 0.0)
              << name << " trial " << trial << " depth " << -d.distance;
        }
      }
    }
  }
}

// Analytic first-order change of the distance for a small rigid motion of one body: the
// witness point fixed on that body moves by dt + dw x (p - origin).
double PredictedChange(const CollisionDistance& d, bool move_a, const Vector3& origin,
                       const Vector3& dt, const Vector3& dw) {
  const Vector3& p = move_a ? d.p_WA : d.p_WB;
  const double along = d.normal_W.dot(dt + dw.cross(p - origin));
  return move_a ? -along : along;
}

Isometry3 Moved(const Isometry3& X, const Vector3& dt, const Vector3& dw) {
  return At(X.translation() + dt, ExpSO3(dw) * X.linear());
}

struct GradientStats {
  double max_error = 0.0;
  int checks = 0;
};

// Central differences of distance for 12 rigid motions of A and 12 of B, step h, against
// PredictedChange; returns the worst absolute error of the derivative.
double WorstGradientError(const CollisionModel& m, const CollisionPair& pair, const Isometry3& X_WA,
                          const Isometry3& X_WB) {
  const double h = 1e-6;
  const CollisionDistance d0 = m.Distance(pair, X_WA, X_WB);
  double worst = 0.0;
  for (const bool move_a : {true, false}) {
    for (int k = 0; k < 6; ++k) {
      Vector3 dt = Vector3::Zero();
      Vector3 dw = Vector3::Zero();
      (k < 3 ? dt : dw)[k % 3] = h;
      const Isometry3& X = move_a ? X_WA : X_WB;
      auto at = [&](double sign) {
        const Isometry3 Xs = Moved(X, sign * dt, sign * dw);
        return (move_a ? m.Distance(pair, Xs, X_WB) : m.Distance(pair, X_WA, Xs)).distance;
      };
      const double numeric = (at(1.0) - at(-1.0)) / (2.0 * h);
      const double analytic = PredictedChange(d0, move_a, X.translation(), dt, dw) / h;
      worst = std::max(worst, std::abs(numeric - analytic));
    }
  }
  return worst;
}

TEST(CollisionDistance, GradientMatchesFiniteDifferencesWhenSeparated) {
  // Random separated poses at 1 to 30 cm, generic random rotations, so the closest features
  // are unique (vertex-face or edge-edge for boxes; box-box is only non-smooth on the measure
  // zero set of parallel features, which a seeded random draw does not hit). Tolerances are on
  // the derivative (dimensionless for translations, metres for rotations):
  //   pairs with a sphere: FCL's closed forms, 1e-6;
  //   box-box: GJK on polytopes is exact, 1e-6;
  //   cylinder with box or cylinder: GJK only converges (to 1e-12 in distance), which leaves
  //   the finite difference ~1e-6 of noise and the witness points a little more (worst seen
  //   ~1e-5), 1e-4.
  const std::vector<ShapeCase> shapes = RobotSizedShapes();
  std::vector<std::vector<CollisionGeometry>> objects;
  for (const ShapeCase& s : shapes) objects.push_back({s.geometry});
  const CollisionModel m = ObjectsModel(objects);
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> gap(0.01, 0.3);
  for (int a = 0; a < static_cast<int>(shapes.size()); ++a) {
    for (int b = a; b < static_cast<int>(shapes.size()); ++b) {
      const Shape sa = objects[static_cast<size_t>(a)][0].shape;
      const Shape sb = objects[static_cast<size_t>(b)][0].shape;
      const bool cylinder = sa == Shape::kCylinder || sb == Shape::kCylinder;
      const bool sphere = sa == Shape::kSphere || sb == Shape::kSphere;
      const double tol = (cylinder && !sphere) ? 1e-4 : 1e-6;
      double worst = 0.0;
      for (int trial = 0; trial < 20; ++trial) {
        const CollisionPair pair = P(a, b);
        const Isometry3 X_WA = At(Vector3(0.1, -0.2, 0.3), RandomRotation(&rng));
        const Matrix3 R_WB = RandomRotation(&rng);
        const Isometry3 X_WB =
            PlaceAtDistance(m, pair, X_WA, objects[static_cast<size_t>(a)][0], R_WB,
                            objects[static_cast<size_t>(b)][0], RandomUnit(&rng), gap(rng));
        ASSERT_GT(m.Distance(pair, X_WA, X_WB).distance, 0.005);
        worst = std::max(worst, WorstGradientError(m, pair, X_WA, X_WB));
      }
      std::printf("  %s-%s: worst |finite difference - normal.(dp_B - dp_A)| = %.2e (tol %.0e)\n",
                  shapes[static_cast<size_t>(a)].name, shapes[static_cast<size_t>(b)].name, worst,
                  tol);
      EXPECT_LT(worst, tol) << shapes[static_cast<size_t>(a)].name << "-"
                            << shapes[static_cast<size_t>(b)].name;
    }
  }
}

TEST(CollisionDistance, GradientMatchesFiniteDifferencesWhenPenetrating) {
  // Random penetrations of 2 to 20 mm, generic poses so the deepest features are unique. Box-box
  // and sphere pairs have closed-form depths; with a cylinder the depth comes from the search
  // over directions, converged to a step of 1e-7 rad, and still differentiates to ~1e-7.
  const std::vector<ShapeCase> shapes = RobotSizedShapes();
  std::vector<std::vector<CollisionGeometry>> objects;
  for (const ShapeCase& s : shapes) objects.push_back({s.geometry});
  const CollisionModel m = ObjectsModel(objects);
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> depth(0.002, 0.02);
  const double tol = 1e-5;
  struct Case {
    int a, b;
  };
  const Case cases[] = {{0, 3}, {0, 0}, {2, 0}, {2, 1}, {2, 2}, {4, 2}, {1, 0}, {1, 3},
                        {1, 4}, {4, 4}, {5, 0}, {5, 2}, {5, 5}, {1, 5}, {5, 1}, {4, 5}};
  // Cylinder-hull: the local search alone stalled near the cylinder's rims (derivative off by up
  // to 5 here) until the rim patches of the Minkowski difference became seeds.
  for (const Case& c : cases) {
    double worst = 0.0;
    for (int trial = 0; trial < 20; ++trial) {
      const CollisionPair pair = P(c.a, c.b);
      const Isometry3 X_WA = At(Vector3(0.1, -0.2, 0.3), RandomRotation(&rng));
      const Matrix3 R_WB = RandomRotation(&rng);
      const Isometry3 X_WB =
          PlaceAtDistance(m, pair, X_WA, objects[static_cast<size_t>(c.a)][0], R_WB,
                          objects[static_cast<size_t>(c.b)][0], RandomUnit(&rng), -depth(rng));
      worst = std::max(worst, WorstGradientError(m, pair, X_WA, X_WB));
    }
    std::printf("  penetrating %s-%s: worst derivative error %.2e (tol %.0e)\n",
                shapes[static_cast<size_t>(c.a)].name, shapes[static_cast<size_t>(c.b)].name, worst,
                tol);
    EXPECT_LT(worst, tol) << shapes[static_cast<size_t>(c.a)].name << "-"
                          << shapes[static_cast<size_t>(c.b)].name;
  }
}

TEST(CollisionDistance, ANonFinitePoseGivesNaNWithoutReachingFcl) {
  // Debian's FCL asserts on a NaN pose and aborts the process; the model answers NaN first.
  const std::vector<ShapeCase> shapes = RobotSizedShapes();
  std::vector<std::vector<CollisionGeometry>> objects;
  for (const ShapeCase& s : shapes) objects.push_back({s.geometry});
  const CollisionModel m = ObjectsModel(objects);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Isometry3 ok = At(Vector3(0.5, 0, 0), Matrix3::Identity());
  Isometry3 bad = ok;
  bad.translation().y() = nan;
  Isometry3 inf_rotation = ok;
  inf_rotation.linear()(0, 1) = std::numeric_limits<double>::infinity();
  for (int a = 0; a < static_cast<int>(shapes.size()); ++a) {
    for (int b = 0; b < static_cast<int>(shapes.size()); ++b) {
      EXPECT_TRUE(std::isnan(m.Distance(P(a, b), Isometry3::Identity(), bad).distance));
      EXPECT_TRUE(std::isnan(m.Distance(P(a, b), inf_rotation, ok).distance));
    }
  }
}

// The bounding-sphere bound never exceeds the distance, for single geometries and for bodies
// of several, separated or penetrating; and it is tight enough to be of use when far apart.
TEST(CollisionDistance, LowerBoundIsAtMostTheDistance) {
  const std::vector<ShapeCase> shapes = RobotSizedShapes();
  std::vector<std::vector<CollisionGeometry>> objects;
  for (const ShapeCase& s : shapes) objects.push_back({s.geometry});
  objects.push_back({shapes[0].geometry, shapes[2].geometry, shapes[5].geometry});
  const CollisionModel m = ObjectsModel(objects);
  std::mt19937 rng(11);
  const int n = static_cast<int>(objects.size());
  int far = 0;
  for (int k = 0; k < 400; ++k) {
    const int i = k % n, j = (k / n) % n;
    const Isometry3 X_WA = At(0.3 * RandomUnit(&rng), RandomRotation(&rng));
    const Isometry3 X_WB = At((0.05 + 0.01 * (k % 50)) * RandomUnit(&rng), RandomRotation(&rng));
    const double d = m.Distance(P(i, j), X_WA, X_WB).distance;
    const double bound = m.LowerBound(P(i, j), X_WA, X_WB);
    EXPECT_LE(bound, d + 1e-12) << i << " - " << j << ", pose " << k;
    if (bound > 0.0) ++far;
  }
  EXPECT_GT(far, 20);
  Isometry3 nan = Isometry3::Identity();
  nan.translation().x() = std::nan("");
  EXPECT_TRUE(std::isnan(m.LowerBound(P(0, 1), nan, Isometry3::Identity())));
}

TEST(CollisionDistance, IsAPureFunctionOfItsInputs) {
  const std::vector<ShapeCase> shapes = RobotSizedShapes();
  std::vector<std::vector<CollisionGeometry>> objects;
  for (const ShapeCase& s : shapes) objects.push_back({s.geometry});
  const CollisionModel m = ObjectsModel(objects);
  const CollisionModel copy = m;
  std::mt19937 rng(5);
  std::vector<std::pair<Isometry3, Isometry3>> poses;
  for (int i = 0; i < 20; ++i) {
    poses.push_back({At(0.1 * RandomUnit(&rng), RandomRotation(&rng)),
                     At(0.2 * RandomUnit(&rng), RandomRotation(&rng))});
  }
  std::vector<CollisionDistance> first;
  for (const auto& [X_WA, X_WB] : poses) first.push_back(m.Distance(P(1, 3), X_WA, X_WB));
  // Other queries in between, then the same ones in reverse order and through a copy.
  for (const auto& [X_WA, X_WB] : poses) m.Distance(P(0, 4), X_WA, X_WB);
  for (size_t i = poses.size(); i-- > 0;) {
    const CollisionDistance again = copy.Distance(P(1, 3), poses[i].first, poses[i].second);
    EXPECT_EQ(again.distance, first[i].distance);
    EXPECT_EQ(again.p_WA, first[i].p_WA);
    EXPECT_EQ(again.normal_W, first[i].normal_W);
  }
}

TEST(CollisionModel, RejectsMissingGeometryAndBadSizes) {
  const CollisionModel m = ObjectsModel({{Geom(Shape::kBox, kUnitBox)}, {}});
  EXPECT_TRUE(m.HasGeometry({0, 0}));
  EXPECT_FALSE(m.HasGeometry({1, 0}));
  EXPECT_FALSE(m.HasGeometry({2, 0}));
  EXPECT_FALSE(m.HasGeometry({0, 1}));
  EXPECT_TRUE(m.Pairs({}).empty());  // the body without geometry pairs with nothing
  EXPECT_THROW(m.Distance(P(0, 1), At({0, 0, 0}), At({2, 0, 0})), InputError);
  EXPECT_THROW(m.Distance(P(0, 5), At({0, 0, 0}), At({2, 0, 0})), InputError);
  EXPECT_THROW(ObjectsModel({{Geom(Shape::kBox, Vector3(1, 0, 1))}}), InputError);
  EXPECT_THROW(ObjectsModel({{Geom(Shape::kCylinder, Vector3(0.1, -1, 0))}}), InputError);
}

std::string ModelPath(const std::string& file) {
  return std::string(MCSP_SOURCE_DIR) + "/scenarios/models/" + file;
}

RobotModel Ground(const std::string& name = "ground") {
  return LoadUrdfModel(ModelPath("flat_ground.urdf"), name, RobotKind::kEnvironment);
}

RobotModel Humanoid() {
  return LoadUrdfModel(ModelPath("hrp2like.urdf"), "hrp2", RobotKind::kFreeBase);
}

std::string Name(const RobotSystem& s, const BodyRef& b) {
  return s.robot(b.robot).name() + "/" + s.robot(b.robot).body(b.body).name;
}

TEST(CollisionModel, HumanoidOnGroundPairs) {
  const RobotSystem system({Ground(), Humanoid()}, {});
  const CollisionModel m(system);
  const RobotModel& hrp2 = system.robot(1);
  const std::vector<CollisionPair> pairs = m.Pairs({});

  // Independent count: every body pair with geometry, minus adjacent self pairs.
  int with_geometry = 0;
  int expected_self = 0;
  for (int i = 0; i < hrp2.num_bodies(); ++i) {
    if (hrp2.body(i).geometries.empty()) continue;
    ++with_geometry;
    for (int j = i + 1; j < hrp2.num_bodies(); ++j) {
      if (!hrp2.body(j).geometries.empty() && !hrp2.AreAdjacent(i, j)) ++expected_self;
    }
  }
  EXPECT_EQ(static_cast<int>(pairs.size()), expected_self + with_geometry);
  int self = 0;
  int with_ground = 0;
  for (size_t k = 0; k < pairs.size(); ++k) {
    const CollisionPair& p = pairs[k];
    EXPECT_TRUE(p.a < p.b);
    if (k > 0) {
      const CollisionPair& q = pairs[k - 1];
      EXPECT_TRUE(q.a < p.a || (q.a == p.a && q.b < p.b)) << "not sorted at " << k;
    }
    EXPECT_TRUE(m.HasGeometry(p.a) && m.HasGeometry(p.b));
    EXPECT_FALSE(p.a.robot == 0 && p.b.robot == 0) << "environment-environment pair";
    if (p.a.robot == p.b.robot) {
      ++self;
      EXPECT_FALSE(hrp2.AreAdjacent(p.a.body, p.b.body))
          << Name(system, p.a) << " - " << Name(system, p.b);
    } else {
      ++with_ground;
    }
  }
  EXPECT_EQ(with_ground, with_geometry);
  std::printf(
      "  hrp2like on flat ground: %zu pairs (%d self, %d with the ground), %d bodies "
      "with geometry out of %d\n",
      pairs.size(), self, with_ground, with_geometry, hrp2.num_bodies());

  // Exclusions are order-insensitive.
  const BodyRef ground{0, 0};
  const BodyRef rfoot{1, *hrp2.FindBody("RLEG_LINK5")};
  const BodyRef lfoot{1, *hrp2.FindBody("LLEG_LINK5")};
  const BodyRef rhand{1, *hrp2.FindBody("RARM_LINK6")};
  const BodyRef chest{1, *hrp2.FindBody("CHEST_LINK1")};
  CollisionPairOptions options;
  options.excluded = {{rfoot, ground}, {ground, lfoot}, {rhand, chest}};
  const std::vector<CollisionPair> kept = m.Pairs(options);
  EXPECT_EQ(kept.size(), pairs.size() - 3);
  for (const CollisionPair& p : kept) {
    for (const CollisionPair& e : options.excluded) {
      EXPECT_FALSE(SameBodies(p, e)) << Name(system, p.a) << " - " << Name(system, p.b);
    }
  }
}

TEST(CollisionModel, SelfPairsThatOverlapByDesignAreLeftOutAndListed) {
  // A chain base - upper - lower on two revolute joints. base and lower are not adjacent;
  // lower's geometry is pulled back onto base, so they overlap at the neutral configuration.
  auto link = [](const std::string& name, int parent, const Vector3& joint_at,
                 std::vector<CollisionGeometry> geometries) {
    Body b;
    b.name = name;
    b.parent = parent;
    b.mass = 1.0;
    b.inertia = Matrix3::Identity();
    b.geometries = std::move(geometries);
    if (parent >= 0) {
      b.joint.name = name + "_joint";
      b.joint.type = JointType::kRevolute;
      b.joint.X_PJ = At(joint_at);
      b.joint.axis = Vector3::UnitY();
      b.joint.limits.lower = -2.0;
      b.joint.limits.upper = 2.0;
      b.joint.limits.effort = 10.0;
    }
    return b;
  };
  std::vector<Body> bodies = {
      link("base", -1, Vector3::Zero(), {Geom(Shape::kBox, Vector3(0.2, 0.2, 0.2))}),
      link("upper", 0, Vector3(0, 0, 0.3),
           {Geom(Shape::kBox, Vector3(0.1, 0.1, 0.1), At({0, 0, 0.4}))}),
      link("lower", 1, Vector3(0, 0, 0.6),
           {Geom(Shape::kSphere, Vector3(0.05, 0, 0), At({0, 0, -0.9}))})};
  const RobotSystem system({RobotModel("chain", RobotKind::kFixedBase, bodies)}, {});
  const CollisionModel m(system);
  ASSERT_EQ(m.TouchingPairs().size(), 1u);
  const TouchingPair& t = m.TouchingPairs()[0];
  EXPECT_EQ(t.pair.a, (BodyRef{0, 0}));
  EXPECT_EQ(t.pair.b, (BodyRef{0, 2}));
  EXPECT_EQ(t.reason, TouchingReason::kAtNeutral);
  for (const CollisionPair& p : m.Pairs({})) EXPECT_FALSE(SameBodies(p, t.pair));
  // The humanoid overlaps nowhere by design.
  EXPECT_TRUE(CollisionModel(RobotSystem({Ground(), Humanoid()}, {})).TouchingPairs().empty());
}

TEST(CollisionModel, NoEnvironmentEnvironmentPairs) {
  const RobotSystem system(
      {Ground(), LoadUrdfModel(ModelPath("counter.urdf"), "counter", RobotKind::kEnvironment),
       Object("ball", {Geom(Shape::kSphere, Vector3(0.1, 0, 0))})},
      {});
  const CollisionModel m(system);
  const std::vector<CollisionPair> pairs = m.Pairs({});
  ASSERT_EQ(pairs.size(), 2u);  // ground-ball, counter-ball
  for (const CollisionPair& p : pairs) EXPECT_EQ(p.b.robot, 2);
}

Eigen::VectorXd HalfSitting(const RobotModel& model) {
  Eigen::VectorXd q = model.NeutralConfiguration();
  q.head<3>() = Vector3(0, 0, 0.648702);
  q.segment<4>(3) = Eigen::Vector4d(0, 0, 0, 1);
  auto set = [&](const std::string& joint, double value) {
    const std::optional<int> b = model.FindJoint(joint);
    ASSERT_TRUE(b.has_value()) << joint;
    q[model.body(*b).joint.q_index] = value;
  };
  for (const std::string side : {"RLEG", "LLEG"}) {
    set(side + "_JOINT2", -0.453786);
    set(side + "_JOINT3", 0.872665);
    set(side + "_JOINT4", -0.418879);
  }
  set("RARM_JOINT0", 0.261799);
  set("RARM_JOINT1", -0.17453);
  set("RARM_JOINT3", -0.523599);
  set("RARM_JOINT6", 0.1);
  set("LARM_JOINT0", 0.261799);
  set("LARM_JOINT1", 0.17453);
  set("LARM_JOINT3", -0.523599);
  set("LARM_JOINT6", 0.1);
  return q;
}

TEST(CollisionModel, HumanoidHalfSittingIsCollisionFree) {
  const RobotSystem system({Ground(), Humanoid()}, {});
  const CollisionModel m(system);
  const RobotModel& hrp2 = system.robot(1);
  RobotData data = hrp2.MakeData();
  ForwardKinematics(hrp2, HalfSitting(hrp2), &data);
  const RobotModel& ground = system.robot(0);
  RobotData ground_data = ground.MakeData();
  ForwardKinematics(ground, Eigen::VectorXd(0), &ground_data);
  auto pose = [&](const BodyRef& b) -> const Isometry3& {
    return (b.robot == 0 ? ground_data : data).X_WB[static_cast<size_t>(b.body)];
  };

  double min_self = std::numeric_limits<double>::infinity();
  CollisionPair closest;
  int self_pairs = 0;
  const std::vector<CollisionPair> pairs = m.Pairs({});
  const auto t0 = std::chrono::steady_clock::now();
  for (const CollisionPair& p : pairs) {
    const CollisionDistance d = m.Distance(p, pose(p.a), pose(p.b));
    if (p.a.robot != 1 || p.b.robot != 1) continue;
    ++self_pairs;
    EXPECT_GT(d.distance, 0.0) << Name(system, p.a) << " - " << Name(system, p.b);
    if (d.distance < min_self) {
      min_self = d.distance;
      closest = p;
    }
  }
  const double us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  std::printf("  half-sitting: %d self pairs, minimum self distance %.4f m between %s and %s\n",
              self_pairs, min_self, Name(system, closest.a).c_str(),
              Name(system, closest.b).c_str());
  std::printf("  all %zu pairs evaluated in %.1f us\n", pairs.size(), us);

  for (const char* foot : {"RLEG_LINK5", "LLEG_LINK5"}) {
    const BodyRef f{1, *hrp2.FindBody(foot)};
    const CollisionDistance d = m.Distance({{0, 0}, f}, pose({0, 0}), pose(f));
    std::printf("  %s to ground: %.3e m, normal (%.3f, %.3f, %.3f)\n", foot, d.distance,
                d.normal_W.x(), d.normal_W.y(), d.normal_W.z());
    // The sole box bottom lies on the sole plane, 2e-7 m above the ground in this posture.
    EXPECT_NEAR(d.distance, 0.0, 1e-6) << foot;
    EXPECT_GT(d.normal_W.z(), 0.999) << foot;
  }
}

}  // namespace
}  // namespace mcsp

// Coupled components: several robots sharing contacts, solved together with one wrench per
// shared contact applied with opposite signs (Newton's third law).
#include <gtest/gtest.h>

#include "core/contact_component.h"
#include "core/error.h"
#include "io/scenario_loader.h"
#include "solver/inverse_stance_solver.h"

namespace mcsp {
namespace {

Scenario Load(const std::string& name) {
  return LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/" + name).scenario;
}

TEST(TableCarry, TwoHumanoidsHoldTheTableInEquilibrium) {
  const Scenario sc = Load("table_carry.pbtxt");
  // Grasps link both humanoids and the table into one component.
  const auto components = ContactComponents(sc.system, sc.start_stance);
  ASSERT_EQ(components.size(), 1u);
  InverseStanceQuery q = StartQuery(sc);
  q.component = components[0];
  InverseStanceSolver solver(sc.system);
  const InverseStanceResult r = solver.Solve(q);
  ASSERT_TRUE(r.solved()) << ToString(r.status) << " ipopt " << r.ipopt_status << " " << r.message;
  // The grasps carry the table's weight between them: the vertical forces the four handles
  // receive from the hands (the opposite of what the hands get) sum to m_table g.
  double lift = 0.0;
  for (size_t k = 0; k < r.force_stance.size(); ++k) {
    const Contact& c = r.force_stance.contacts()[k];
    if (sc.system.robot(c.pair.r2).name() != "table") continue;
    const ContactPatch patch = MakeContactPatch(sc.system, c);
    const double sign = sc.system.surface(patch.bearer).robot == c.pair.r2 ? 1.0 : -1.0;
    lift += sign * r.forces[k].wrench[2];
  }
  EXPECT_NEAR(lift, 10.0 * 9.81, 1e-2);
  std::printf("table: %d iterations, %.1f ms\n", r.iterations, 1e3 * r.solve_time_s);
}

}  // namespace
}  // namespace mcsp

namespace mcsp {
namespace {

TEST(DexterousBall, FourFingersHoldTheBallAgainstGravity) {
  const Scenario sc = Load("dexterous_ball.pbtxt");
  const auto components = ContactComponents(sc.system, sc.start_stance);
  ASSERT_EQ(components.size(), 1u);
  ASSERT_EQ(components[0].size(), 5u);
  InverseStanceQuery q = StartQuery(sc);
  q.component = components[0];
  InverseStanceSolver solver(sc.system);
  const InverseStanceResult r = solver.Solve(q);
  ASSERT_TRUE(r.solved()) << ToString(r.status) << " ipopt " << r.ipopt_status << " " << r.message;
  // The fingertips push the ball up with its weight, 3 kg g, in total.
  Vector3 on_ball = Vector3::Zero();
  for (size_t k = 0; k < r.force_stance.size(); ++k) {
    const ContactPatch patch = MakeContactPatch(sc.system, r.force_stance.contacts()[k]);
    const double sign = sc.system.surface(patch.bearer).robot == 0 ? 1.0 : -1.0;
    for (const Vector3& f : r.forces[k].vertex_forces) on_ball += sign * f;
  }
  EXPECT_NEAR(on_ball.z(), 3.0 * 9.81, 1e-2);
  EXPECT_NEAR(on_ball.head<2>().norm(), 0.0, 1e-2);
  // Each fingertip touches the sphere itself, not only the tangent patch.
  for (const Contact& c : r.geometry.contacts()) {
    const Vector3 tip = sc.system.ComputeSurfaceFrameAt(c.pair.s1, r.q).o;
    const Vector3 centre = r.q[0].head<3>();
    EXPECT_NEAR((tip - centre).norm(), 0.10, 1e-5);
  }
  std::printf("ball: %d iterations, %.1f ms\n", r.iterations, 1e3 * r.solve_time_s);
}

}  // namespace
}  // namespace mcsp

namespace mcsp {
namespace {

TEST(TableCarry, PersistentGraspIsNeverRemoved) {
  const Scenario sc = Load("table_carry.pbtxt");
  InverseStanceQuery q;
  q.type = QueryType::kType2;
  q.stance = sc.start_stance;
  q.warm_start = sc.start_configuration;
  q.goal = sc.start_configuration;
  q.component = ContactComponents(sc.system, sc.start_stance)[0];
  q.persistent = sc.persistent;
  q.removed = sc.persistent[0];
  InverseStanceSolver solver(sc.system);
  EXPECT_THROW(solver.Solve(q), InputError);
}

}  // namespace
}  // namespace mcsp

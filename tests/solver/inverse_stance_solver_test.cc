// Known answers of the inverse stance solver on the humanoid. Every solved result is also
// re-checked by the independent validator inside Solve (status kInvalid otherwise).
#include "solver/inverse_stance_solver.h"

#include <gtest/gtest.h>

#include "core/contact_patch.h"
#include "core/kinematics.h"
#include "io/scenario_loader.h"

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

}  // namespace
}  // namespace mcsp

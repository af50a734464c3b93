// Plan JSON (PlanToJson) as the viewer reads it: valid JSON whatever the strings hold, each robot
// with its URDF text and fixed placement, every surface in its body frame, and per step the
// contact patches, released contacts, centres of mass and forces in world, checked against the
// core kinematics. Plans are built by hand from scenario starts: no solver runs here.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/contact_patch.h"
#include "core/error.h"
#include "core/input_file.h"
#include "core/kinematics.h"
#include "io/plan_io.h"
#include "io/scenario_loader.h"
#include "io/urdf_loader.h"

namespace mcsp {
namespace {

// The parsed plan JSON as the tests read it (nlohmann/json parses, strictly: raw control
// characters in strings and trailing text are errors, as for a browser's JSON.parse).
struct JsonValue {
  enum Type { kNull, kBool, kNumber, kString, kArray, kObject } type = kNull;
  double number = 0;
  bool boolean = false;
  std::string string;
  std::vector<JsonValue> array;
  std::map<std::string, JsonValue> object;

  const JsonValue& operator[](const std::string& key) const {
    static const JsonValue kMissing;
    const auto it = object.find(key);
    return it == object.end() ? kMissing : it->second;
  }
  const JsonValue& operator[](size_t i) const { return array.at(i); }
  bool Has(const std::string& key) const { return object.count(key) > 0; }
  Vector3 Vec() const {
    return Vector3(array.at(0).number, array.at(1).number, array.at(2).number);
  }
};

JsonValue From(const nlohmann::json& j) {
  JsonValue v;
  if (j.is_object()) {
    v.type = JsonValue::kObject;
    for (const auto& [key, value] : j.items()) v.object[key] = From(value);
  } else if (j.is_array()) {
    v.type = JsonValue::kArray;
    for (const nlohmann::json& e : j) v.array.push_back(From(e));
  } else if (j.is_string()) {
    v.type = JsonValue::kString;
    v.string = j.get<std::string>();
  } else if (j.is_boolean()) {
    v.type = JsonValue::kBool;
    v.boolean = j.get<bool>();
  } else if (j.is_number()) {
    v.type = JsonValue::kNumber;
    v.number = j.get<double>();
  }
  return v;
}

JsonValue Parse(const std::string& text) { return From(nlohmann::json::parse(text)); }

Scenario Load(const std::string& name) {
  return LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/" + name).scenario;
}

// A one-step plan at the scenario's start: every contact carries force, vertex forces for
// unilateral contacts and a wrench for bilateral ones (as the solver reports them).
Plan StartPlan(const Scenario& sc) {
  Plan plan;
  plan.status = PlanStatus::kSolved;
  plan.planner = "continuous";
  PlanStep step;
  step.stance = sc.start_stance;
  step.geometry = sc.start_stance;
  step.force_stance = sc.start_stance;
  step.q = sc.start_configuration;
  step.change = "start";
  for (const Contact& c : sc.start_stance.contacts()) {
    const ContactPatch patch = MakeContactPatch(sc.system, c);
    ContactForce f;
    if (patch.type == ContactType::kBilateral) {
      f.wrench << 1, 2, 3, 4, 5, 6;
    } else {
      for (size_t v = 0; v < patch.p_bearer.size(); ++v) {
        f.vertex_forces.push_back(Vector3(0.1 * static_cast<double>(v), 0, 100));
      }
    }
    step.forces.push_back(f);
  }
  plan.steps.push_back(step);
  return plan;
}

const JsonValue* FindByName(const JsonValue& array, const std::string& robot,
                            const std::string& name) {
  for (const JsonValue& v : array.array) {
    if (v["name"].string == name && (robot.empty() || v["robot"].string == robot)) return &v;
  }
  return nullptr;
}

TEST(PlanJson, RobotsCarryTheirUrdfAndPlacement) {
  const Scenario sc = Load("biped_flat.pbtxt");
  const JsonValue j = Parse(PlanToJson(sc, StartPlan(sc)));
  EXPECT_EQ(j["version"].number, 2);
  ASSERT_EQ(j["robots"].array.size(), 2u);
  const JsonValue& ground = j["robots"][0];
  EXPECT_EQ(ground["name"].string, "ground");
  EXPECT_EQ(ground["kind"].string, "environment");
  EXPECT_EQ(ground["urdf"].string, "models/flat_ground.urdf");
  EXPECT_EQ(ground["base_placement"]["quaternion"][3].number, 1.0);
  const JsonValue& hrp2 = j["robots"][1];
  EXPECT_EQ(hrp2["kind"].string, "free_base");
  EXPECT_EQ(hrp2["root_body"].string, "BODY");
  EXPECT_NEAR(hrp2["mass"].number, 58.0, 1e-9);
  EXPECT_FALSE(hrp2.Has("base_placement")) << "free bases are placed by each step's base";
  // The URDF text survives escaping byte for byte (it has newlines and quotes).
  EXPECT_EQ(hrp2["urdf_text"].string,
            ReadTextFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/models/hrp2like.urdf"));
}

TEST(PlanJson, FixedBasesCarryTheirPlacement) {
  const Scenario sc = Load("dexterous_ball.pbtxt");
  const JsonValue j = Parse(PlanToJson(sc, StartPlan(sc)));
  int fingers = 0;
  for (int r = 0; r < sc.system.num_robots(); ++r) {
    const RobotModel& m = sc.system.robot(r);
    const JsonValue& jr = j["robots"][static_cast<size_t>(r)];
    EXPECT_EQ(jr["name"].string, m.name());
    if (m.kind() != RobotKind::kFixedBase) continue;
    ++fingers;
    EXPECT_EQ(jr["kind"].string, "fixed_base");
    const Vector3 p = jr["base_placement"]["position"].Vec();
    EXPECT_LT((p - m.base_placement().translation()).norm(), 1e-12) << m.name();
    const JsonValue& q = jr["base_placement"]["quaternion"];
    const Eigen::Quaterniond quat(q[3].number, q[0].number, q[1].number, q[2].number);
    EXPECT_LT((quat.toRotationMatrix() - m.base_placement().linear()).norm(), 1e-12) << m.name();
  }
  EXPECT_EQ(fingers, 4);
}

TEST(PlanJson, SurfacesInTheirBodyFrames) {
  const Scenario sc = Load("biped_flat.pbtxt");
  const JsonValue j = Parse(PlanToJson(sc, StartPlan(sc)));
  ASSERT_EQ(j["surfaces"].array.size(), static_cast<size_t>(sc.system.num_surfaces()));
  for (const Surface& s : sc.system.surfaces()) {
    const RobotModel& m = sc.system.robot(s.robot);
    const JsonValue* js = FindByName(j["surfaces"], m.name(), s.name);
    ASSERT_NE(js, nullptr) << s.name;
    EXPECT_EQ((*js)["body"].string, m.body(s.body).name);
    EXPECT_EQ((*js)["type"].string, "unilateral");
    ASSERT_EQ((*js)["polygon"].array.size(), s.polygon.size());
    for (size_t v = 0; v < s.polygon.size(); ++v) {
      EXPECT_EQ((*js)["polygon"][v][0].number, s.polygon[v].x());
      EXPECT_EQ((*js)["polygon"][v][1].number, s.polygon[v].y());
    }
    const JsonValue& q = (*js)["frame"]["quaternion"];
    const Eigen::Quaterniond quat(q[3].number, q[0].number, q[1].number, q[2].number);
    EXPECT_LT((quat.toRotationMatrix() - s.X_BS.linear()).norm(), 1e-12) << s.name;
    EXPECT_LT(((*js)["frame"]["position"].Vec() - s.X_BS.translation()).norm(), 1e-15);
  }
  // The ground's top faces down into the ground: rotated by pi about x.
  const JsonValue* top = FindByName(j["surfaces"], "ground", "top");
  EXPECT_NEAR(std::abs((*top)["frame"]["quaternion"][0].number), 1.0, 1e-12);
}

TEST(PlanJson, ContactPatchesCentresOfMassAndForcesInWorld) {
  const Scenario sc = Load("biped_flat.pbtxt");
  const Plan plan = StartPlan(sc);
  const JsonValue j = Parse(PlanToJson(sc, plan));
  ASSERT_EQ(j["steps"].array.size(), 1u);
  const JsonValue& step = j["steps"][0];
  const PlanStep& ps = plan.steps[0];
  ASSERT_EQ(step["contacts"].array.size(), ps.stance.size());
  EXPECT_TRUE(step["released"].array.empty());
  for (size_t k = 0; k < ps.stance.size(); ++k) {
    const Contact& c = ps.stance.contacts()[k];
    const JsonValue& jc = step["contacts"][k];
    const ContactPatch patch = MakeContactPatch(sc.system, c);
    const Surface& bearer = sc.system.surface(patch.bearer);
    EXPECT_EQ(jc["bearer"].string, sc.system.SurfaceName(patch.bearer));
    EXPECT_EQ(jc["type"].string, "unilateral");
    EXPECT_EQ(jc["friction"].number, 1.0);
    const RobotModel& m = sc.system.robot(bearer.robot);
    RobotData d = m.MakeData();
    ForwardKinematics(m, ps.q[static_cast<size_t>(bearer.robot)], &d);
    ASSERT_EQ(jc["points"].array.size(), patch.p_bearer.size());
    for (size_t v = 0; v < patch.p_bearer.size(); ++v) {
      const Vector3 want = d.X_WB[static_cast<size_t>(bearer.body)] * patch.p_bearer[v];
      EXPECT_LT((jc["points"][v].Vec() - want).norm(), 1e-12);
      // Feet flat on the ground at the start.
      EXPECT_NEAR(want.z(), 0.0, 1e-5);
    }
    const JsonValue& jf = step["forces"][k];
    EXPECT_EQ(jf["bearer"].string, jc["bearer"].string);
    ASSERT_EQ(jf["points"].array.size(), patch.p_bearer.size());
    for (size_t v = 0; v < patch.p_bearer.size(); ++v) {
      EXPECT_LT((jf["points"][v]["point"].Vec() - jc["points"][v].Vec()).norm(), 1e-15);
      EXPECT_LT((jf["points"][v]["force"].Vec() - ps.forces[k].vertex_forces[v]).norm(), 1e-15);
    }
  }
  const int r = *sc.system.FindRobot("hrp2");
  RobotData d = sc.system.robot(r).MakeData();
  ForwardKinematics(sc.system.robot(r), ps.q[static_cast<size_t>(r)], &d);
  EXPECT_LT((step["com"]["hrp2"].Vec() - CenterOfMass(sc.system.robot(r), d)).norm(), 1e-12);
  EXPECT_FALSE(step["com"].Has("ground")) << "the environment has no centre of mass";
  // The old fields stay.
  EXPECT_TRUE(step["base"]["hrp2"].Has("quaternion"));
  EXPECT_TRUE(step["configuration"]["hrp2"].Has("RLEG_JOINT3"));
  EXPECT_EQ(step["contacts"][0]["surface2"].string, "top");
}

TEST(PlanJson, ReleasedContactsAreListedApart) {
  const Scenario sc = Load("biped_flat.pbtxt");
  Plan plan = StartPlan(sc);
  // A "remove" step: both feet still closed at q, the left one gone from the stance.
  PlanStep lift = plan.steps[0];
  const Contact left = lift.stance.contacts()[0].pair.s1 == *sc.system.FindSurface("hrp2/l_sole")
                           ? lift.stance.contacts()[0]
                           : lift.stance.contacts()[1];
  lift.stance = lift.stance.Without(left.pair);
  lift.change = "remove hrp2/l_sole on ground/top";
  plan.steps.push_back(lift);
  const JsonValue j = Parse(PlanToJson(sc, plan));
  const JsonValue& step = j["steps"][1];
  ASSERT_EQ(step["contacts"].array.size(), 1u);
  ASSERT_EQ(step["released"].array.size(), 1u);
  EXPECT_EQ(step["released"][0]["surface1"].string, "l_sole");
  EXPECT_EQ(step["released"][0]["points"].array.size(), 4u);
}

TEST(PlanJson, BilateralGraspsAsWrenchesAtTheirOrigin) {
  const Scenario sc = Load("table_carry.pbtxt");
  const Plan plan = StartPlan(sc);
  const JsonValue j = Parse(PlanToJson(sc, plan));
  const JsonValue& step = j["steps"][0];
  int grasps = 0;
  for (size_t k = 0; k < plan.steps[0].force_stance.size(); ++k) {
    const Contact& c = plan.steps[0].force_stance.contacts()[k];
    const ContactPatch patch = MakeContactPatch(sc.system, c);
    if (patch.type != ContactType::kBilateral) continue;
    ++grasps;
    const JsonValue& jf = step["forces"][k];
    EXPECT_EQ(jf["type"].string, "bilateral");
    EXPECT_EQ(step["contacts"][k]["type"].string, "bilateral");
    EXPECT_EQ(jf["wrench"]["force"].Vec(), Vector3(1, 2, 3));
    EXPECT_EQ(jf["wrench"]["torque"].Vec(), Vector3(4, 5, 6));
    const Surface& b = sc.system.surface(patch.bearer);
    RobotData d = sc.system.robot(b.robot).MakeData();
    ForwardKinematics(sc.system.robot(b.robot), plan.steps[0].q[static_cast<size_t>(b.robot)], &d);
    const Vector3 origin = d.X_WB[static_cast<size_t>(b.body)] * patch.origin_bearer;
    EXPECT_LT((jf["wrench"]["origin"].Vec() - origin).norm(), 1e-12);
  }
  EXPECT_EQ(grasps, 4);
  // The table is an object: it has a centre of mass, two humanoids share one URDF text.
  EXPECT_TRUE(step["com"].Has("table"));
  EXPECT_EQ((*FindByName(j["robots"], "", "hrp2a"))["urdf_text"].string,
            (*FindByName(j["robots"], "", "hrp2b"))["urdf_text"].string);
}

TEST(PlanJson, StringsAreEscaped) {
  Scenario sc = Load("biped_flat.pbtxt");
  sc.name = std::string("a \"quoted\"\\ name\twith\nlines\r and \x01 control");
  Plan plan = StartPlan(sc);
  plan.message = "line 1\nline 2";
  const JsonValue j = Parse(PlanToJson(sc, plan));
  EXPECT_EQ(j["scenario"].string, sc.name);
  EXPECT_EQ(j["message"].string, plan.message);
}

TEST(PlanJson, ScenarioBuiltInCodeHasNoUrdfText) {
  Scenario sc = Load("biped_flat.pbtxt");
  sc.robot_sources.clear();
  const JsonValue j = Parse(PlanToJson(sc, StartPlan(sc)));
  EXPECT_EQ(j["robots"][1]["urdf_text"].type, JsonValue::kNull);
  EXPECT_EQ(j["robots"][1]["urdf"].type, JsonValue::kNull);
}

// The statistics file of a run that found nothing reads back as written; a file that is not one
// is refused naming it.
TEST(RunStatistics, RoundTripAndBadFile) {
  const Scenario sc = Load("biped_flat.pbtxt");
  Plan plan = StartPlan(sc);
  plan.status = PlanStatus::kTimeLimit;
  plan.planner = "continuous";
  plan.stats.steps = 0;
  plan.stats.tree_size = 17;
  plan.stats.expansions = 5;
  plan.stats.solves_type1 = 1;
  plan.stats.solves_type2 = 4;
  plan.stats.solves_type3 = 9;
  plan.stats.screened = 3;
  plan.stats.solve_time_s = 12.5;
  plan.stats.wall_time_s = 14.25;
  const std::string path = ::testing::TempDir() + "/run_statistics.pbtxt";
  WriteRunStatistics(path, sc, plan);
  const Plan back = ReadRunStatistics(path);
  EXPECT_EQ(back.status, PlanStatus::kTimeLimit);
  EXPECT_EQ(back.planner, "continuous");
  EXPECT_TRUE(back.steps.empty());
  EXPECT_EQ(back.stats.tree_size, 17);
  EXPECT_EQ(back.stats.expansions, 5);
  EXPECT_EQ(back.stats.solves(), 14);
  EXPECT_EQ(back.stats.screened, 3);
  EXPECT_DOUBLE_EQ(back.stats.wall_time_s, 14.25);
  EXPECT_FALSE(back.stats.fleet.has_value()) << "an in-process run has no fleet counters";

  // A fleet run's counters go into its statistics, and never into its plan file.
  plan.stats.fleet = FleetStatistics{40, 3, 1, 2, 5, 7, 6};
  WriteRunStatistics(path, sc, plan);
  const Plan fleet = ReadRunStatistics(path);
  ASSERT_TRUE(fleet.stats.fleet.has_value());
  const FleetStatistics& f = *fleet.stats.fleet;
  EXPECT_EQ(f.requests, 40);
  EXPECT_EQ(f.reassigned, 3);
  EXPECT_EQ(f.timed_out, 1);
  EXPECT_EQ(f.rejected, 2);
  EXPECT_EQ(f.duplicates, 5);
  EXPECT_EQ(f.speculative, 7);
  EXPECT_EQ(f.speculative_hits, 6);
  plan.status = PlanStatus::kSolved;
  const std::string plan_path = ::testing::TempDir() + "/fleet_plan.pbtxt";
  WritePlanFile(plan_path, sc, plan);
  EXPECT_EQ(ReadInputFile(plan_path, kMaxTextFileBytes, "plan").find("fleet"), std::string::npos);

  const std::string bad = ::testing::TempDir() + "/not_statistics.pbtxt";
  WriteTextFile(bad, "tree_size: [\n");
  try {
    ReadRunStatistics(bad);
    FAIL() << "a malformed statistics file was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mcsp

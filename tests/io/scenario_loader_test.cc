// Scenario loading: a sound file, then one defect at a time, each reported with file:line:col
// and the offending field.
#include "io/scenario_loader.h"

#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <string>
#include <utility>

#include "core/contact_equations.h"
#include "core/error.h"
#include "io/urdf_loader.h"
#include "scenario.pb.h"  // generated: the defaults a file gets
#include "solver/solver_options.h"

namespace mcsp {
namespace {

const std::string kDataDir = std::string(MCSP_SOURCE_DIR) + "/tests/data";

std::string SmallText() { return ReadTextFile(kDataDir + "/small.pbtxt"); }

LoadedScenario LoadText(const std::string& text) {
  ScenarioReaders readers;
  readers.read_urdf = [](const std::string& urdf) { return ReadTextFile(kDataDir + "/" + urdf); };
  readers.mesh_hulls = [](const std::string& urdf, const MeshHullOptions& options) {
    return DiskMeshHulls(kDataDir + "/" + urdf, options, nullptr);
  };
  return LoadScenarioText(text, "small.pbtxt", readers);
}

// The text with the first occurrence of from replaced by to.
std::string Edit(const std::string& from, const std::string& to) {
  std::string t = SmallText();
  const size_t pos = t.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return t.replace(pos, from.size(), to);
}

std::string ErrorOf(const std::string& text) {
  try {
    LoadText(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// "small.pbtxt:L:C: " with L the 1-based line of the first occurrence of needle.
int LineOf(const std::string& text, const std::string& needle) {
  const size_t pos = text.find(needle);
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

void ExpectLocated(const std::string& error, int line, const std::string& fragment) {
  const std::regex located("^small\\.pbtxt:([0-9]+):([0-9]+): ");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(error, m, located)) << error;
  EXPECT_EQ(std::stoi(m[1]), line) << error;
  EXPECT_NE(error.find(fragment), std::string::npos) << error;
}

TEST(ScenarioLoader, LoadsTheSmallScenario) {
  const LoadedScenario loaded = LoadScenarioFile(kDataDir + "/small.pbtxt");
  const Scenario& sc = loaded.scenario;
  const RobotSystem& sys = sc.system;
  ASSERT_EQ(sys.num_robots(), 3);
  EXPECT_EQ(sys.robot(0).kind(), RobotKind::kEnvironment);  // environment numbered first
  EXPECT_EQ(sys.robot(2).name(), "arm");
  EXPECT_NEAR(sys.robot(2).base_placement().translation().x(), 0.5, 0);
  EXPECT_EQ(sys.num_surfaces(), 3);
  EXPECT_NEAR(sys.surface(*sys.FindSurface("block/bottom")).friction, 0.8, 0);
  // pad only touches the block: bottom-top and pad-bottom.
  EXPECT_EQ(sys.CandidatePairs().size(), 2u);
  ASSERT_EQ(sc.start_stance.size(), 1u);
  const Contact& c = sc.start_stance.contacts()[0];
  EXPECT_EQ(sys.SurfaceName(c.pair.s1), "block/bottom");
  // Placement recovered from the start configuration: the block rests at the origin.
  const auto res =
      ContactEquations(sys.ComputeSurfaceFrameAt(c.pair.s1, sc.start_configuration),
                       sys.ComputeSurfaceFrameAt(c.pair.s2, sc.start_configuration), c.placement);
  EXPECT_LT(res.norm(), 1e-9);
  EXPECT_NEAR(sc.start_configuration[2][0], 0.3, 0);
  EXPECT_EQ(sc.goal.kind, Goal::Kind::kFrames);
  EXPECT_NEAR(sc.options.epsilon, 0.02, 0);
  EXPECT_NEAR(sc.options.time_limit_s, 600.0, 0);  // default
  EXPECT_TRUE(loaded.notes.empty());
}

TEST(ScenarioLoader, GivenPlacementInOtherOrderIsSwapped) {
  const std::string text =
      Edit("start_stance { surface1: \"block/bottom\" surface2: \"floor/top\" }",
           "start_stance { surface1: \"floor/top\" surface2: \"block/bottom\" x: 0.2 y: 0.1 "
           "theta: 0.5 }");
  const Scenario sc = LoadText(text).scenario;
  const Placement p = sc.start_stance.contacts()[0].placement;
  const Placement expected = SwappedPlacement({0.2, 0.1, 0.5});
  EXPECT_NEAR(p.x, expected.x, 1e-12);
  EXPECT_NEAR(p.y, expected.y, 1e-12);
  EXPECT_NEAR(p.theta, 0.5, 1e-12);
}

TEST(ScenarioLoader, SyntaxTypoGivesFileLineColumn) {
  const std::string text = Edit("friction: 0.8", "frction: 0.8");
  const std::string e = ErrorOf(text);
  ExpectLocated(e, LineOf(text, "frction"), "no field named \"frction\"");
}

TEST(ScenarioLoader, EveryNonFiniteNumberIsRefusedWithItsLineAndField) {
  // Text format reads nan, inf and out-of-range literals as doubles; each one, wherever it
  // stands, is named with its position and field path before anything uses it.
  struct Case {
    const char* from;
    const char* to;
    const char* field;
    const char* value;
  };
  const Case cases[] = {
      {"position { x: 0.5 }", "position { x: nan }", "robot[2].base_placement.position.x", "nan"},
      {"vertex { x: 2 y: 2 }", "vertex { x: 2 y: inf }", "surface[0].vertex[2].y", "inf"},
      {"friction: 0.8", "friction: 1e309", "surface[1].friction", "inf"},
      {"y: 0.1 z: -0.1 }", "y: 0.1 z: -inf }", "surface[1].point[1].z", "-inf"},
      {"position { z: 0.1 }", "position { z: -nan }", "start_configuration[0].base.position.z",
       "nan"},
      {"value: 0.3", "value: NaN", "start_configuration[1].joint[0].value", "nan"},
      {"position { x: 1 z: 0.1 }", "position { x: inf z: 0.1 }", "goal.frames.target[0].position.x",
       "inf"},
      {"epsilon: 0.02", "epsilon: nan", "planner.epsilon", "nan"},
  };
  for (const Case& c : cases) {
    const std::string text = Edit(c.from, c.to);
    const std::string e = ErrorOf(text);
    ExpectLocated(e, LineOf(text, c.to),
                  std::string(c.field) + ": " + c.value + " is not a finite number");
  }
}

TEST(ScenarioLoader, SizesAndNamesAreBounded) {
  std::string many;  // with the surface's other three vertices, 257
  for (int i = 0; i < 254; ++i) many += "vertex { x: " + std::to_string(i) + " y: 0 } ";
  const std::string vertices = Edit("vertex { x: -2 y: -2 }", many);
  ExpectLocated(ErrorOf(vertices), LineOf(vertices, "vertex { x: 0 y: 0 }"),
                "surface[0].vertex[256]: 257 given, at most 256 are accepted");
  const std::string long_name = Edit("name: \"top\"", "name: \"" + std::string(129, 't') + "\"");
  ExpectLocated(ErrorOf(long_name), LineOf(long_name, "ttt"),
                "surface[0].name: a name of 129 characters; at most 128 are accepted");
  const std::string control = Edit("name: \"arm\"", "name: \"a\\033[2Jrm\"");
  ExpectLocated(ErrorOf(control), LineOf(control, "a\\033"),
                "robot[2].name: a name may not hold control characters");
}

TEST(ScenarioLoader, UnknownRobotNamesField) {
  const std::string text = Edit("robot: \"block\"\n  body", "robot: \"blok\"\n  body");
  ExpectLocated(ErrorOf(text), LineOf(text, "\"blok\""), "surface[1].robot: unknown robot 'blok'");
}

TEST(ScenarioLoader, MovingRobotWithoutCollisionGeometryNeedsToSaySo) {
  const std::string bare = Edit("urdf: \"block.urdf\"", "urdf: \"bare_block.urdf\"");
  ExpectLocated(ErrorOf(bare), LineOf(bare, "bare_block.urdf"),
                "robot[1].urdf: robot 'block' has no collision geometry in bare_block.urdf");
  const std::string on_purpose =
      Edit("urdf: \"block.urdf\"", "urdf: \"bare_block.urdf\" no_collision_geometry: true");
  EXPECT_NO_THROW(LoadText(on_purpose));
}

TEST(ScenarioLoader, ContactSurfaceOnABodyWithoutGeometryNeedsToSaySo) {
  // bare_pad.urdf's "pad" has no geometry and is linked to "base" by a moving joint.
  std::string text = Edit("urdf: \"two_link.urdf\"", "urdf: \"bare_pad.urdf\"");
  text.replace(text.find("body: \"tool\""), 12, "body: \"pad\"");
  ExpectLocated(ErrorOf(text), LineOf(text, "body: \"pad\""),
                "body 'pad' of robot 'arm' has no collision geometry");
  std::string said = text;
  said.replace(said.find("urdf: \"bare_pad.urdf\""), 21,
               "urdf: \"bare_pad.urdf\" no_collision_geometry: true");
  EXPECT_NO_THROW(LoadText(said));
  // two_link.urdf's "tool" has none of its own but is fixed to "slider", which has: accepted.
  EXPECT_NO_THROW(LoadText(SmallText()));
}

TEST(ScenarioLoader, CollisionRulesAndSrdfBecomeBodyPairs) {
  const std::string text =
      Edit("kind: FIXED_BASE",
           "kind: FIXED_BASE collision { ignore { a: \"arm\" b: \"block/block\" } "
           "check { a: \"base\" b: \"arm\" } srdf: \"two_link.srdf\" }");
  const Scenario sc = LoadText(text).scenario;
  const RobotSystem& sys = sc.system;
  const int arm = *sys.FindRobot("arm");
  const int block = *sys.FindRobot("block");
  auto body = [&](int r, const std::string& name) {
    return BodyRef{r, *sys.robot(r).FindBody(name)};
  };
  const CollisionRules& rules = sys.collision_rules();
  ASSERT_EQ(rules.ignore.size(), 2u);
  EXPECT_TRUE(SameBodies(rules.ignore[0], {body(arm, "arm"), body(block, "block")}));
  // From the SRDF's <disable_collisions link1="base" link2="slider">.
  EXPECT_TRUE(SameBodies(rules.ignore[1], {body(arm, "base"), body(arm, "slider")}));
  ASSERT_EQ(rules.check.size(), 1u);
  EXPECT_TRUE(SameBodies(rules.check[0], {body(arm, "base"), body(arm, "arm")}));
}

TEST(ScenarioLoader, CollisionRuleErrorsNameTheFieldAndTheSrdfLine) {
  const std::string unknown =
      Edit("kind: FIXED_BASE", "kind: FIXED_BASE collision { ignore { a: \"arm\" b: \"elbow\" } }");
  ExpectLocated(ErrorOf(unknown), LineOf(unknown, "collision"),
                "robot[2].collision.ignore[0].b: no link 'elbow' in robot 'arm'");
  const std::string other = Edit(
      "kind: FIXED_BASE", "kind: FIXED_BASE collision { check { a: \"arm\" b: \"box/box\" } }");
  EXPECT_NE(ErrorOf(other).find("check[0].b: no robot 'box'"), std::string::npos) << ErrorOf(other);
  const std::string itself =
      Edit("kind: FIXED_BASE", "kind: FIXED_BASE collision { ignore { a: \"arm\" b: \"arm\" } }");
  EXPECT_NE(ErrorOf(itself).find("never checked against itself"), std::string::npos);
  const std::string srdf =
      Edit("kind: FIXED_BASE", "kind: FIXED_BASE collision { srdf: \"bad_link.srdf\" }");
  EXPECT_NE(ErrorOf(srdf).find("collision.srdf: bad_link.srdf:4: no link 'elbow' in robot 'arm'"),
            std::string::npos)
      << ErrorOf(srdf);
  const std::string missing =
      Edit("kind: FIXED_BASE", "kind: FIXED_BASE collision { srdf: \"nowhere.srdf\" }");
  EXPECT_NE(ErrorOf(missing).find("collision.srdf: "), std::string::npos) << ErrorOf(missing);
  EXPECT_NE(ErrorOf(missing).find("nowhere.srdf"), std::string::npos) << ErrorOf(missing);
  const std::string not_xml =
      Edit("kind: FIXED_BASE", "kind: FIXED_BASE collision { srdf: \"small.pbtxt\" }");
  EXPECT_NE(ErrorOf(not_xml).find("small.pbtxt:"), std::string::npos) << ErrorOf(not_xml);
  EXPECT_NE(ErrorOf(not_xml).find("not an SRDF file"), std::string::npos) << ErrorOf(not_xml);
}

TEST(ScenarioLoader, UpAxisTurnsAPlacedModelSoItsUpIsWorldZ) {
  const std::string y_up = Edit("kind: FIXED_BASE", "kind: FIXED_BASE up_axis: Y_UP");
  const Scenario sc = LoadText(y_up).scenario;
  const RobotModel& arm = sc.system.robot(*sc.system.FindRobot("arm"));
  // Placed at x = 0.5, then the model's +y is the world's +z.
  EXPECT_LT((arm.base_placement().linear() * Vector3::UnitY() - Vector3::UnitZ()).norm(), 1e-12);
  EXPECT_LT((arm.base_placement().translation() - Vector3(0.5, 0, 0)).norm(), 1e-12);
  const std::string x_up = Edit("kind: FIXED_BASE", "kind: FIXED_BASE up_axis: X_UP");
  // Kept alive: a reference into the temporary's robots dangled (AddressSanitizer found it).
  const Scenario sc_x = LoadText(x_up).scenario;
  const RobotModel& arm_x = sc_x.system.robot(*sc_x.system.FindRobot("arm"));
  EXPECT_LT((arm_x.base_placement().linear() * Vector3::UnitX() - Vector3::UnitZ()).norm(), 1e-12);
  const std::string free = Edit("kind: RIGID_OBJECT", "kind: RIGID_OBJECT up_axis: Y_UP");
  ExpectLocated(ErrorOf(free), LineOf(free, "up_axis"),
                "robot[1].up_axis: a free-flying robot is turned by its configuration's base");
}

TEST(ScenarioLoader, UnknownBodyNamesField) {
  const std::string text = Edit("body: \"tool\"", "body: \"tol\"");
  ExpectLocated(ErrorOf(text), LineOf(text, "\"tol\""), "surface[2].body: unknown body 'tol'");
}

TEST(ScenarioLoader, NonConvexPolygon) {
  const std::string text = Edit("vertex { x: 2 y: 2 }", "vertex { x: 0 y: 0 }");
  ExpectLocated(ErrorOf(text), LineOf(text, "vertex"), "not strictly convex");
}

TEST(ScenarioLoader, NonPlanarPolygon) {
  const std::string text =
      Edit("point { x: 0.1 y: 0.1 z: -0.1 }", "point { x: 0.1 y: 0.1 z: -0.05 }");
  ExpectLocated(ErrorOf(text), LineOf(text, "point"), "not planar");
}

TEST(ScenarioLoader, NegativeFriction) {
  const std::string text = Edit("friction: 0.8", "friction: -0.8");
  ExpectLocated(ErrorOf(text), LineOf(text, "friction"),
                "surface[1].friction: friction coefficient mu must be >= 0");
}

TEST(ScenarioLoader, DuplicateSurfacePair) {
  const std::string dup =
      "start_stance { surface1: \"block/bottom\" surface2: \"floor/top\" }\n"
      "start_stance { surface1: \"floor/top\" surface2: \"block/bottom\" }";
  const std::string text =
      Edit("start_stance { surface1: \"block/bottom\" surface2: \"floor/top\" }", dup);
  ExpectLocated(ErrorOf(text), LineOf(text, "start_stance") + 1,
                "start_stance[1]: duplicate surface pair");
}

TEST(ScenarioLoader, UnknownSurfaceInContact) {
  const std::string text = Edit("surface2: \"floor/top\"", "surface2: \"floor/tpo\"");
  ExpectLocated(ErrorOf(text), LineOf(text, "floor/tpo"), "unknown surface 'floor/tpo'");
}

TEST(ScenarioLoader, UnknownJointInConfiguration) {
  const std::string text = Edit("name: \"shoulder\"", "name: \"shoulda\"");
  ExpectLocated(ErrorOf(text), LineOf(text, "shoulda"), "no moving joint 'shoulda'");
}

TEST(ScenarioLoader, MissingGoal) {
  std::string text = SmallText();
  text = text.substr(0, text.find("goal {"));
  EXPECT_NE(ErrorOf(text).find("needs a goal"), std::string::npos);
}

TEST(ScenarioLoader, BadUrdfNamesScenarioFieldAndUrdf) {
  const std::string text = Edit("urdf: \"two_link.urdf\"", "urdf: \"no_limit.urdf\"");
  const std::string e = ErrorOf(text);
  ExpectLocated(e, LineOf(text, "no_limit.urdf"), "robot[2].urdf");
  EXPECT_NE(e.find("no_limit.urdf:"), std::string::npos) << e;
  EXPECT_NE(e.find("shoulder"), std::string::npos) << e;
}

TEST(ScenarioLoader, EnvironmentEnvironmentContactRejected) {
  const std::string text = Edit("surface1: \"block/bottom\"", "surface1: \"floor/top\"");
  EXPECT_NE(ErrorOf(text).find("cannot form a contact"), std::string::npos);
}

TEST(ScenarioLoader, BadPlannerOption) {
  const std::string text = Edit("epsilon: 0.02", "epsilon: -1");
  ExpectLocated(ErrorOf(text), LineOf(text, "epsilon"),
                "planner.epsilon: must be a positive number");
}

TEST(ScenarioLoader, NegativeStallIterationsRejected) {
  const std::string text = Edit("epsilon: 0.02", "epsilon: 0.02\n  posture_stall_iterations: -5");
  ExpectLocated(ErrorOf(text), LineOf(text, "posture_stall_iterations"),
                "planner.posture_stall_iterations: must be >= 0, got -5");
  EXPECT_EQ(LoadText(Edit("epsilon: 0.02", "posture_stall_iterations: 12 epsilon: 0.02"))
                .scenario.options.posture_stall_iterations,
            12);
  EXPECT_EQ(LoadText(SmallText()).scenario.options.posture_stall_iterations, 0) << "off unless set";
}

TEST(ScenarioLoader, NonPositiveMaxIterationsRejected) {
  const std::string text = Edit("epsilon: 0.02", "epsilon: 0.02\n  posture_max_iterations: 0");
  ExpectLocated(ErrorOf(text), LineOf(text, "posture_max_iterations"),
                "planner.posture_max_iterations: must be > 0, got 0");
  const Scenario sc =
      LoadText(Edit("epsilon: 0.02", "posture_max_iterations: 120 epsilon: 0.02")).scenario;
  EXPECT_EQ(SolverOptionsFor(sc.options).max_iterations, 120);
  EXPECT_EQ(SolverOptionsFor(LoadText(SmallText()).scenario.options).max_iterations,
            SolverOptions().max_iterations);
}

// A planner enum option: its default, the other value as read, and an unknown value refused on
// its line.
template <class T>
void ExpectEnumOption(const std::string& field, const std::string& other,
                      T (*read)(const Scenario&), T default_value, T other_value) {
  SCOPED_TRACE(field);
  EXPECT_EQ(read(LoadText(SmallText()).scenario), default_value);
  EXPECT_EQ(read(LoadText(Edit("epsilon: 0.02", field + ": " + other + " epsilon: 0.02")).scenario),
            other_value);
  const std::string text = Edit("epsilon: 0.02", "epsilon: 0.02\n  " + field + ": NO_SUCH_VALUE");
  ExpectLocated(ErrorOf(text), LineOf(text, field), "NO_SUCH_VALUE");
}

TEST(ScenarioLoader, LbfgsSystemIsReadAndAnUnknownOneNamesItsLine) {
  ExpectEnumOption<LbfgsSystem>(
      "posture_lbfgs_system", "LBFGS_EXTENDED",
      [](const Scenario& sc) { return SolverOptionsFor(sc.options).lbfgs_system; },
      LbfgsSystem::kLowRankUpdate, LbfgsSystem::kExtended);
}

TEST(ScenarioLoader, PostureHessianIsReadAndAnUnknownOneNamesItsLine) {
  ExpectEnumOption<HessianSource>(
      "posture_hessian", "HESSIAN_DIFFERENCES",
      [](const Scenario& sc) { return SolverOptionsFor(sc.options).hessian; },
      HessianSource::kLimitedMemory, HessianSource::kDifferences);
}

TEST(ScenarioLoader, GuideStageErrorsNameTheStage) {
  const std::string empty = Edit("goal {", "goal {\n  guide { }");
  EXPECT_NE(ErrorOf(empty).find("goal.guide[0]"), std::string::npos) << ErrorOf(empty);
  EXPECT_NE(ErrorOf(empty).find("guide stage lists no target"), std::string::npos);
  const std::string unknown =
      Edit("goal {", "goal {\n  guide { target { robot: \"nobody\" position { x: 1 } } }");
  EXPECT_NE(ErrorOf(unknown).find("unknown robot 'nobody'"), std::string::npos) << ErrorOf(unknown);
}

}  // namespace
}  // namespace mcsp

namespace mcsp {
namespace {

// Defaults live in three places: idl/scenario.proto (what a file that says nothing gets),
// core/scenario.h (PlannerOptions{}, what code that builds a scenario gets) and
// solver/solver_options.h (SolverOptions{}, a solve without a scenario). Reflection over the
// proto's fields makes a field added there without an entry here fail.
TEST(Defaults, ProtoCoreAndSolverAgree) {
  const std::string text = Edit("planner { epsilon: 0.02 delta: 0.04 }", "");
  const PlannerOptions loaded = LoadText(text).scenario.options;
  const PlannerOptions core;
  const std::map<std::string, std::pair<double, double>> planner = {
      {"epsilon", {loaded.epsilon, core.epsilon}},
      {"delta", {loaded.delta, core.delta}},
      {"rotation_scale", {loaded.rotation_scale, core.rotation_scale}},
      {"time_limit_s", {loaded.time_limit_s, core.time_limit_s}},
      {"max_expansions", {loaded.max_expansions, core.max_expansions}},
      {"discrete_grid_step", {loaded.discrete_grid_step, core.discrete_grid_step}},
      {"discrete_cost_increment", {loaded.discrete_cost_increment, core.discrete_cost_increment}},
      {"posture_stall_iterations",
       {loaded.posture_stall_iterations, core.posture_stall_iterations}},
      {"posture_max_iterations", {loaded.posture_max_iterations, core.posture_max_iterations}},
      {"posture_lbfgs_system",
       {static_cast<double>(loaded.posture_lbfgs_system),
        static_cast<double>(core.posture_lbfgs_system)}},
      {"posture_hessian",
       {static_cast<double>(loaded.posture_hessian), static_cast<double>(core.posture_hessian)}},
      {"support_margin", {loaded.support_margin, core.support_margin}},
      {"friction_margin", {loaded.friction_margin, core.friction_margin}},
  };
  const std::map<std::string, std::pair<double, double>> weights = {
      {"joint", {loaded.weights.joint, core.weights.joint}},
      {"base_position", {loaded.weights.base_position, core.weights.base_position}},
      {"base_orientation", {loaded.weights.base_orientation, core.weights.base_orientation}},
      {"surface_position", {loaded.weights.surface_position, core.weights.surface_position}},
      {"surface_pull_limit", {loaded.weights.surface_pull_limit, core.weights.surface_pull_limit}},
      {"surface_pull_reach", {loaded.weights.surface_pull_reach, core.weights.surface_pull_reach}},
  };
  const auto agree = [](const google::protobuf::Descriptor* d,
                        const std::map<std::string, std::pair<double, double>>& values) {
    for (int i = 0; i < d->field_count(); ++i) {
      const google::protobuf::FieldDescriptor* f = d->field(i);
      if (f->type() == google::protobuf::FieldDescriptor::TYPE_MESSAGE) continue;
      const auto it = values.find(f->name());
      ASSERT_NE(it, values.end()) << d->name() << "." << f->name() << " has no C++ default here";
      double proto = 0.0;
      switch (f->cpp_type()) {
        case google::protobuf::FieldDescriptor::CPPTYPE_DOUBLE:
          proto = f->default_value_double();
          break;
        case google::protobuf::FieldDescriptor::CPPTYPE_INT32:
          proto = f->default_value_int32();
          break;
        case google::protobuf::FieldDescriptor::CPPTYPE_ENUM:
          // The enums' values are listed in the same order as LbfgsSystem's and HessianSource's.
          proto = f->default_value_enum()->index();
          break;
        default:
          ADD_FAILURE() << f->name() << ": a type this test does not compare";
      }
      EXPECT_EQ(it->second.first, proto) << d->name() << "." << f->name() << " as loaded";
      EXPECT_EQ(it->second.second, proto) << d->name() << "." << f->name() << " in core";
    }
    EXPECT_EQ(static_cast<size_t>(d->field_count()) - (d->name() == "PlannerOptions" ? 1 : 0),
              values.size())
        << "an entry here names no field of " << d->name();
  };
  agree(proto::PlannerOptions::descriptor(), planner);
  agree(proto::CostWeights::descriptor(), weights);

  // The solver's defaults are the paper's; a scenario's plan runs with SolverOptionsFor. They
  // agree but for the support margin, which the paper does not have (0 in the solver, 0.15 for
  // scenarios, whose searches were tuned with it).
  const SolverOptions solver;
  const SolverOptions planned = SolverOptionsFor(core);
  EXPECT_EQ(planned.max_iterations, solver.max_iterations);
  EXPECT_EQ(planned.stall_iterations, solver.stall_iterations);
  EXPECT_EQ(planned.lbfgs_system, solver.lbfgs_system);
  EXPECT_EQ(planned.hessian, solver.hessian);
  EXPECT_EQ(planned.friction_margin, solver.friction_margin);
  EXPECT_EQ(solver.support_margin, 0.0);
  EXPECT_EQ(planned.support_margin, 0.15);
}

}  // namespace
}  // namespace mcsp

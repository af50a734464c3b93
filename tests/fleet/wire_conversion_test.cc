// Wire <-> domain conversion: every message survives a round trip exactly, and malformed wire
// samples are refused with a reason. Shape checks against a robot system catch what the wire
// format cannot (sizes, indices).
#include "transport/wire_conversion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/contact_patch.h"
#include "io/scenario_loader.h"
#include "transport/dds_configuration.h"
#include "transport/fleet_participant.h"
#include "transport/message_checks.h"

namespace mcsp::transport {
namespace {

Stance SomeStance() {
  return Stance({{{2, 5, 0, 0}, {0.125, -0.25, 0.5}}, {{2, 6, 0, 1}, {1.0 / 3.0, 2.0, -3.0}}});
}

SystemConfiguration SomeConfiguration() {
  Eigen::VectorXd a(3), b(2);
  a << 0.1, -1e-300, 3.14159265358979;
  b << 7.0, 1.0 / 7.0;
  return {Eigen::VectorXd(), a, b};
}

template <class M, class W>
M RoundTrip(const M& m, const dds_topic_descriptor_t* desc) {
  WireSample<W> w(desc);
  ToWire(m, w.get());
  return FromWire(*w);
}

void ExpectSameStance(const Stance& a, const Stance& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.contacts()[i].pair, b.contacts()[i].pair);
    EXPECT_EQ(a.contacts()[i].placement.x, b.contacts()[i].placement.x);
    EXPECT_EQ(a.contacts()[i].placement.y, b.contacts()[i].placement.y);
    EXPECT_EQ(a.contacts()[i].placement.theta, b.contacts()[i].placement.theta);
  }
}

void ExpectSameConfiguration(const SystemConfiguration& a, const SystemConfiguration& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t r = 0; r < a.size(); ++r) {
    ASSERT_EQ(a[r].size(), b[r].size());
    for (Eigen::Index i = 0; i < a[r].size(); ++i) EXPECT_EQ(a[r][i], b[r][i]);
  }
}

TEST(DomainOptions, TagsThatCouldChangeCyclonesConfigurationAreRefused) {
  using transport::CheckTag;
  using transport::ConfigurationStatus;
  EXPECT_TRUE(CheckTag("").accepted());
  EXPECT_TRUE(CheckTag("mcsp-1234-0a1b2c3d").accepted());
  EXPECT_TRUE(CheckTag("test-Works-0_x.y").accepted());
  EXPECT_TRUE(CheckTag(std::string(transport::kMaxTagLength, 'a')).accepted());
  const transport::ConfigurationCheck long_tag =
      CheckTag(std::string(transport::kMaxTagLength + 1, 'a'));
  EXPECT_EQ(long_tag.status, ConfigurationStatus::kTagTooLong);
  EXPECT_EQ(long_tag.message, "a tag of 129 characters; at most 128 are accepted");
  for (const char* bad : {"a<b", "a&amp;", "x</Tag><Foo>", "a b", "a/b", "\xc3\xa9"}) {
    EXPECT_EQ(CheckTag(bad).status, ConfigurationStatus::kTagCharacter) << bad;
  }
  EXPECT_NE(CheckTag("a<b").message.find("not '<'"), std::string::npos);
  transport::DomainOptions domain;
  domain.tag = "a b";
  const transport::ConfigurationCheck flagged = transport::CheckDomain(domain);
  EXPECT_EQ(flagged.status, ConfigurationStatus::kTagCharacter);
  EXPECT_EQ(flagged.message.rfind("--tag: a tag may hold only", 0), 0u) << flagged.message;
}

TEST(DdsConfiguration, ALongTagOrAnUnreadableFileIsRefusedBeforeCycloneSeesIt) {
  using transport::CheckDdsConfiguration;
  using transport::ConfigurationStatus;
  EXPECT_TRUE(CheckDdsConfiguration("").accepted());
  EXPECT_TRUE(CheckDdsConfiguration("<Discovery><Tag>abc</Tag></Discovery>").accepted());
  // A comma inside inline XML is not a file name.
  EXPECT_TRUE(
      CheckDdsConfiguration("<General><Interfaces>lo,eth0</Interfaces></General>,<Discovery/>")
          .accepted());
  const std::string long_tag = "<Discovery><tag>" + std::string(70000, 'x') + "</tag></Discovery>";
  const transport::ConfigurationCheck tag = CheckDdsConfiguration(long_tag);
  EXPECT_EQ(tag.status, ConfigurationStatus::kConfiguredTagTooLong);
  EXPECT_EQ(tag.message,
            "CYCLONEDDS_URI: a Discovery/Tag of 70000 characters; at most 128 are accepted");
  const transport::ConfigurationCheck device = CheckDdsConfiguration("<Domain/>,file:///dev/zero");
  EXPECT_EQ(device.status, ConfigurationStatus::kRefusedFile);
  EXPECT_NE(device.message.find("/dev/zero"), std::string::npos) << device.message;
  const transport::ConfigurationCheck missing = CheckDdsConfiguration("/nonexistent/cyclone.xml");
  EXPECT_EQ(missing.status, ConfigurationStatus::kRefusedFile);
  EXPECT_NE(missing.message.find("cannot open"), std::string::npos) << missing.message;
  EXPECT_TRUE(CheckDdsConfiguration("file://${HOME}/cyclone.xml").accepted())
      << "expansions are Cyclone's to follow";
  EXPECT_EQ(CheckDdsConfiguration(std::string(2 << 20, ' ')).status,
            ConfigurationStatus::kTooLarge);
  for (const char* profile : {"loopback.xml", "lan-multicast.xml", "unicast-peers.xml"}) {
    const std::string path = std::string(MCSP_SOURCE_DIR) + "/deploy/cyclonedds/" + profile;
    const transport::ConfigurationCheck check = CheckDdsConfiguration("file://" + path);
    EXPECT_TRUE(check.accepted()) << profile << ": " << check.message;
  }
}

TEST(WireConversion, ScenarioRoundTrip) {
  ScenarioMessage m{"plan-1", "a.pbtxt", "name: \"a\"", {{"m/x.urdf", "<robot/>"}, {"y", ""}}, {}};
  MeshHullText hull;
  hull.urdf = "m/x.urdf";
  hull.filename = "package://p/foot.stl";
  hull.scale = Vector3(0.001, 0.002, 0.003);
  hull.hull.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  hull.hull.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  m.mesh_hulls.push_back(hull);
  const ScenarioMessage b =
      RoundTrip<ScenarioMessage, mcsp_wire_Scenario>(m, &mcsp_wire_Scenario_desc);
  EXPECT_EQ(b.plan_id, m.plan_id);
  EXPECT_EQ(b.source, m.source);
  EXPECT_EQ(b.text, m.text);
  ASSERT_EQ(b.urdfs.size(), 2u);
  EXPECT_EQ(b.urdfs[0].path, "m/x.urdf");
  EXPECT_EQ(b.urdfs[0].text, "<robot/>");
  ASSERT_EQ(b.mesh_hulls.size(), 1u);
  EXPECT_EQ(b.mesh_hulls[0].urdf, hull.urdf);
  EXPECT_EQ(b.mesh_hulls[0].filename, hull.filename);
  EXPECT_EQ(b.mesh_hulls[0].scale, hull.scale);
  EXPECT_EQ(b.mesh_hulls[0].hull.vertices, hull.hull.vertices);
  EXPECT_EQ(b.mesh_hulls[0].hull.triangles, hull.hull.triangles);
  EXPECT_NO_THROW(CheckConvexHull(b.mesh_hulls[0].hull, "round trip"));
}

TEST(WireConversion, AScenarioSampleCarriesNoMoreTextThanAFileMay) {
  ScenarioMessage many{"plan-1", "a.pbtxt", "", {}, {}};
  for (uint32_t i = 0; i <= transport::kMaxScenarioTexts; ++i)
    many.urdfs.push_back({"m" + std::to_string(i) + ".urdf", "<robot/>"});
  WireSample<mcsp_wire_Scenario> w(&mcsp_wire_Scenario_desc);
  ToWire(many, w.get());
  EXPECT_THROW(FromWire(*w), WireError);
  ScenarioMessage big{"plan-1", "a.pbtxt", "", {}, {}};
  const std::string half(transport::kMaxScenarioTextBytes / 2, 'x');
  for (int i = 0; i < 3; ++i) big.urdfs.push_back({"m.urdf", half});
  WireSample<mcsp_wire_Scenario> b(&mcsp_wire_Scenario_desc);
  ToWire(big, b.get());
  try {
    FromWire(*b);
    ADD_FAILURE() << "192 MiB of URDF text accepted";
  } catch (const WireError& e) {
    EXPECT_NE(std::string(e.what()).find("bytes of scenario and URDF text"), std::string::npos)
        << e.what();
  }
}

TEST(WireConversion, MalformedMeshHullsAreRejected) {
  ScenarioMessage m{"plan-1", "a.pbtxt", "", {}, {}};
  MeshHullText hull;
  hull.hull.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  hull.hull.triangles = {{0, 2, 1}};
  m.mesh_hulls.push_back(hull);
  WireSample<mcsp_wire_Scenario> w(&mcsp_wire_Scenario_desc);
  ToWire(m, w.get());
  w.get()->mesh_hulls._buffer[0].vertices._length = 11;  // not triples
  EXPECT_THROW(FromWire(*w), WireError);
  w.get()->mesh_hulls._buffer[0].vertices._length = 12;
  w.get()->mesh_hulls._buffer[0].vertices._buffer[4] = std::nan("");
  EXPECT_THROW(FromWire(*w), WireError);
}

TEST(WireConversion, RequestRoundTrip) {
  SolveRequestMessage m;
  m.plan_id = "p";
  m.request_id = 1ULL << 40;
  m.attempt = 3;
  m.worker_id = "agent-hrp2";
  m.query.type = QueryType::kType3;
  m.query.stance = SomeStance();
  m.query.removed = {2, 5, 0, 0};
  m.query.added = {2, 7, 1, 2};
  m.query.persistent = {{2, 6, 0, 1}};
  m.query.component = {1, 2};
  m.query.warm_start = SomeConfiguration();
  m.query.goal = SomeConfiguration();
  m.query.weights = {1.5, 0.25, 0.125, 10.0, 0.375, 0.3125};
  const SolveRequestMessage b =
      RoundTrip<SolveRequestMessage, mcsp_wire_SolveRequest>(m, &mcsp_wire_SolveRequest_desc);
  EXPECT_EQ(b.plan_id, "p");
  EXPECT_EQ(b.request_id, m.request_id);
  EXPECT_EQ(b.attempt, 3u);
  EXPECT_EQ(b.worker_id, "agent-hrp2");
  EXPECT_EQ(b.query.type, QueryType::kType3);
  ExpectSameStance(b.query.stance, m.query.stance);
  EXPECT_EQ(b.query.removed, m.query.removed);
  EXPECT_EQ(b.query.added, m.query.added);
  ASSERT_EQ(b.query.persistent.size(), 1u);
  EXPECT_EQ(b.query.persistent[0], m.query.persistent[0]);
  EXPECT_EQ(b.query.component, m.query.component);
  ExpectSameConfiguration(b.query.warm_start, m.query.warm_start);
  ExpectSameConfiguration(b.query.goal, m.query.goal);
  EXPECT_EQ(b.query.weights.base_orientation, 0.125);
  EXPECT_EQ(b.query.weights.surface_pull_limit, 0.375);
  EXPECT_EQ(b.query.weights.surface_pull_reach, 0.3125);
  EXPECT_FALSE(b.query.clearance.has_value());
  // A motion sample's query: the moving pair held at a gap.
  m.query.type = QueryType::kType1;
  m.query.clearance = ContactClearance{{2, 7, 1, 2}, {0.125, -0.25, 0.5}, 0.03};
  m.query.surface_targets = {SurfaceTarget{7, Vector3(0.5, -1.5, 2.25)}};
  m.query.to_convergence = true;
  const SolveRequestMessage c =
      RoundTrip<SolveRequestMessage, mcsp_wire_SolveRequest>(m, &mcsp_wire_SolveRequest_desc);
  ASSERT_TRUE(c.query.clearance.has_value());
  EXPECT_EQ(c.query.clearance->pair, m.query.clearance->pair);
  EXPECT_EQ(c.query.clearance->placement.x, 0.125);
  EXPECT_EQ(c.query.clearance->placement.y, -0.25);
  EXPECT_EQ(c.query.clearance->placement.theta, 0.5);
  EXPECT_EQ(c.query.clearance->gap, 0.03);
  EXPECT_TRUE(c.query.to_convergence);
  EXPECT_FALSE(b.query.to_convergence);
  ASSERT_EQ(c.query.surface_targets.size(), 1u);
  EXPECT_EQ(c.query.surface_targets[0].surface, 7);
  EXPECT_EQ(c.query.surface_targets[0].point_W, Vector3(0.5, -1.5, 2.25));
}

TEST(WireConversion, ResultRoundTrip) {
  SolveResultMessage m;
  m.plan_id = "p";
  m.request_id = 9;
  m.attempt = 2;
  m.worker_id = "solver-1";
  m.incarnation = 0xfedcba9876543210ULL;
  InverseStanceResult& r = m.result;
  r.status = InverseStanceStatus::kSolved;
  r.q = SomeConfiguration();
  r.geometry = SomeStance();
  r.force_stance = Stance({SomeStance().contacts()[0]});
  ContactForce f;
  f.vertex_forces = {{1, 2, 3}, {4, 5, 6.5}};
  f.wrench << 1, 2, 3, 4, 5, 6;
  r.forces = {f};
  r.added_placement = {0.5, 0.25, -1.0};
  r.cost = 0.75;
  r.iterations = 27;
  r.ipopt_status = 1;
  r.solve_time_s = 0.08;
  r.message = "ok";
  const SolveResultMessage b =
      RoundTrip<SolveResultMessage, mcsp_wire_SolveResult>(m, &mcsp_wire_SolveResult_desc);
  EXPECT_EQ(b.incarnation, m.incarnation);
  EXPECT_EQ(b.attempt, 2u);
  EXPECT_EQ(b.result.status, InverseStanceStatus::kSolved);
  ExpectSameConfiguration(b.result.q, r.q);
  ExpectSameStance(b.result.geometry, r.geometry);
  ExpectSameStance(b.result.force_stance, r.force_stance);
  ASSERT_EQ(b.result.forces.size(), 1u);
  ASSERT_EQ(b.result.forces[0].vertex_forces.size(), 2u);
  EXPECT_EQ(b.result.forces[0].vertex_forces[1], Vector3(4, 5, 6.5));
  EXPECT_EQ(b.result.forces[0].wrench, f.wrench);
  EXPECT_EQ(b.result.added_placement.theta, -1.0);
  EXPECT_EQ(b.result.cost, 0.75);
  EXPECT_EQ(b.result.iterations, 27);
  EXPECT_EQ(b.result.message, "ok");
}

TEST(WireConversion, StatusProgressAndPlanRoundTrip) {
  WorkerStatusMessage s{"agent-a", WorkerRole::kAgent, "a", 1, 1, 42, "host", 123, 7};
  const WorkerStatusMessage s2 =
      RoundTrip<WorkerStatusMessage, mcsp_wire_WorkerStatus>(s, &mcsp_wire_WorkerStatus_desc);
  EXPECT_EQ(s2.role, WorkerRole::kAgent);
  EXPECT_EQ(s2.robot, "a");
  EXPECT_EQ(s2.incarnation, 42u);
  EXPECT_EQ(s2.pid, 123);
  EXPECT_EQ(s2.solved, 7u);

  PlanProgressMessage p{"p", 3, 10, 4, 0.5, 20, 1.25};
  const PlanProgressMessage p2 =
      RoundTrip<PlanProgressMessage, mcsp_wire_PlanProgress>(p, &mcsp_wire_PlanProgress_desc);
  EXPECT_EQ(p2.tree_size, 10);
  EXPECT_EQ(p2.elapsed_s, 1.25);

  PlanMessage pm;
  pm.plan_id = "p";
  pm.plan.status = PlanStatus::kSolved;
  pm.plan.planner = "continuous";
  PlanStep step;
  step.change = "add x";
  step.stance = SomeStance();
  step.q = SomeConfiguration();
  pm.plan.steps = {step, step};
  pm.plan.stats.tree_size = 12;
  const PlanMessage pm2 = RoundTrip<PlanMessage, mcsp_wire_Plan>(pm, &mcsp_wire_Plan_desc);
  EXPECT_EQ(pm2.plan.status, PlanStatus::kSolved);
  ASSERT_EQ(pm2.plan.steps.size(), 2u);
  EXPECT_EQ(pm2.plan.steps[1].change, "add x");
  ExpectSameStance(pm2.plan.steps[1].stance, step.stance);
  ExpectSameConfiguration(pm2.plan.steps[1].q, step.q);
  EXPECT_EQ(pm2.plan.stats.tree_size, 12);
}

TEST(WireConversion, MalformedSamplesAreRefusedWithAReason) {
  SolveRequestMessage m;
  m.plan_id = "p";
  m.query.stance = SomeStance();
  m.query.warm_start = SomeConfiguration();
  {
    WireSample<mcsp_wire_SolveRequest> w(&mcsp_wire_SolveRequest_desc);
    ToWire(m, w.get());
    w.get()->query_type = 9;
    EXPECT_THROW(FromWire(*w), WireError);
  }
  {
    m.query.warm_start[1][0] = std::numeric_limits<double>::quiet_NaN();
    WireSample<mcsp_wire_SolveRequest> w(&mcsp_wire_SolveRequest_desc);
    ToWire(m, w.get());
    try {
      FromWire(*w);
      FAIL() << "NaN accepted";
    } catch (const WireError& e) {
      EXPECT_NE(std::string(e.what()).find("warm_start"), std::string::npos) << e.what();
    }
  }
  {
    SolveResultMessage r;
    r.result.status = InverseStanceStatus::kSolved;
    ContactForce f;
    f.vertex_forces = {{1, 2, 3}};
    r.result.forces = {f};
    WireSample<mcsp_wire_SolveResult> w(&mcsp_wire_SolveResult_desc);
    ToWire(r, w.get());
    w.get()->forces._buffer[0].vertex_forces._length = 2;  // not a list of 3-vectors
    EXPECT_THROW(FromWire(*w), WireError);
    w.get()->forces._buffer[0].vertex_forces._length = 3;
    w.get()->status = 200;
    EXPECT_THROW(FromWire(*w), WireError);
  }
  {
    // The same surface pair twice is not a stance.
    SolveRequestMessage d = m;
    d.query.warm_start = SomeConfiguration();
    WireSample<mcsp_wire_SolveRequest> w(&mcsp_wire_SolveRequest_desc);
    ToWire(d, w.get());
    w.get()->stance._buffer[1].pair = w.get()->stance._buffer[0].pair;
    EXPECT_THROW(FromWire(*w), WireError);
  }
  {
    // A clearance with a NaN gap, and two clearances.
    SolveRequestMessage d = m;
    d.query.warm_start = SomeConfiguration();
    d.query.clearance = ContactClearance{{2, 7, 1, 2}, {0.0, 0.0, 0.0}, 0.03};
    WireSample<mcsp_wire_SolveRequest> w(&mcsp_wire_SolveRequest_desc);
    ToWire(d, w.get());
    w.get()->clearance._buffer[0].gap = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(FromWire(*w), WireError);
    w.get()->clearance._buffer[0].gap = 0.03;
    EXPECT_NO_THROW(FromWire(*w));
    w.get()->clearance._length = 2;  // the buffer holds one: the length is what is checked
    EXPECT_THROW(FromWire(*w), WireError);
    w.get()->clearance._length = 1;
  }
}

TEST(MessageChecks, SizesAndIndicesAgainstTheSystem) {
  const Scenario sc =
      LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/biped_flat.pbtxt").scenario;
  const RobotSystem& system = sc.system;
  InverseStanceQuery q;
  q.type = QueryType::kType1;
  q.stance = sc.start_stance;
  q.component = {1};
  q.warm_start = sc.start_configuration;
  EXPECT_TRUE(CheckQueryShape(system, q).fits()) << CheckQueryShape(system, q).message;
  InverseStanceQuery bad = q;
  bad.warm_start.pop_back();
  EXPECT_EQ(CheckQueryShape(system, bad).status, ShapeStatus::kConfiguration);
  EXPECT_EQ(CheckQueryShape(system, bad).message.rfind("warm_start: ", 0), 0u);
  bad = q;
  bad.warm_start.back().conservativeResize(3);
  EXPECT_EQ(CheckQueryShape(system, bad).status, ShapeStatus::kConfiguration);
  EXPECT_NE(CheckQueryShape(system, bad).message.find("coordinates"), std::string::npos);
  bad = q;
  bad.component = {99};
  EXPECT_EQ(CheckQueryShape(system, bad).status, ShapeStatus::kRobotIndex);
  bad = q;
  bad.stance = Stance(std::vector<Contact>{Contact{{1, 999, 0, 0}, {}}});
  EXPECT_EQ(CheckQueryShape(system, bad).status, ShapeStatus::kSurfaceIndex);
  bad = q;
  bad.component.clear();
  EXPECT_EQ(CheckQueryShape(system, bad).status, ShapeStatus::kEmptyComponent);
  bad = q;
  bad.stance = Stance(std::vector<Contact>{Contact{{1, 0, 0, 0}, {}}});  // surface 0: ground's
  EXPECT_EQ(CheckQueryShape(system, bad).status, ShapeStatus::kSurfaceOwner);

  InverseStanceResult r;
  r.status = InverseStanceStatus::kSolved;
  r.q = sc.start_configuration;
  r.geometry = q.stance;
  r.force_stance = q.stance;
  r.forces.resize(q.stance.size());
  for (size_t k = 0; k < q.stance.size(); ++k) {
    const ContactPatch patch = MakeContactPatch(system, q.stance.contacts()[k]);
    if (patch.type != ContactType::kBilateral)
      r.forces[k].vertex_forces.assign(patch.p_bearer.size(), Vector3::Zero());
  }
  EXPECT_TRUE(CheckResultShape(system, q, r).fits()) << CheckResultShape(system, q, r).message;
  InverseStanceResult short_forces = r;
  short_forces.forces.front().vertex_forces.pop_back();
  EXPECT_EQ(CheckResultShape(system, q, short_forces).status, ShapeStatus::kVertexForceCount);
  InverseStanceQuery add = q;
  add.type = QueryType::kType3;
  add.added = {1, 0, 0, 0};
  EXPECT_EQ(CheckResultShape(system, add, r).status, ShapeStatus::kMissingContact);
  r.forces.pop_back();
  EXPECT_EQ(CheckResultShape(system, q, r).status, ShapeStatus::kForceCount);
  r.status = InverseStanceStatus::kInfeasible;
  EXPECT_TRUE(CheckResultShape(system, q, r).fits()) << "a failure carries nothing to check";
}

}  // namespace
}  // namespace mcsp::transport

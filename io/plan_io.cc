#include "io/plan_io.h"

#include <google/protobuf/text_format.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "core/input_file.h"
#include "core/kinematics.h"
#include "core/quasi_static_motion.h"
#include "io/protobuf_input.h"
#include "io/scenario_loader.h"
#include "io/urdf_loader.h"
#include "plan.pb.h"

namespace mcsp {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

proto::PlanStatus ToProtoStatus(PlanStatus s) {
  switch (s) {
    case PlanStatus::kSolved:
      return proto::PLAN_SOLVED;
    case PlanStatus::kTimeLimit:
      return proto::PLAN_TIMEOUT;
    case PlanStatus::kExpansionLimit:
      return proto::PLAN_EXPANSION_LIMIT;
    case PlanStatus::kExhausted:
      return proto::PLAN_EXHAUSTED;
    case PlanStatus::kStartInfeasible:
      return proto::PLAN_START_INFEASIBLE;
    case PlanStatus::kInvalid:
      return proto::PLAN_INVALID;
  }
  return proto::PLAN_UNKNOWN;
}

PlanStatus FromProtoStatus(proto::PlanStatus s) {
  switch (s) {
    case proto::PLAN_SOLVED:
      return PlanStatus::kSolved;
    case proto::PLAN_TIMEOUT:
      return PlanStatus::kTimeLimit;
    case proto::PLAN_EXPANSION_LIMIT:
      return PlanStatus::kExpansionLimit;
    case proto::PLAN_EXHAUSTED:
      return PlanStatus::kExhausted;
    case proto::PLAN_START_INFEASIBLE:
      return PlanStatus::kStartInfeasible;
    default:
      return PlanStatus::kInvalid;
  }
}

void SetVec(const Vector3& v, proto::Vec3* out) {
  out->set_x(v.x());
  out->set_y(v.y());
  out->set_z(v.z());
}

Vector3 GetVec(const proto::Vec3& v) { return Vector3(v.x(), v.y(), v.z()); }

void FillContact(const RobotSystem& sys, const Contact& c, proto::Contact* out) {
  out->set_surface1(sys.SurfaceName(c.pair.s1));
  out->set_surface2(sys.SurfaceName(c.pair.s2));
  out->set_x(c.placement.x);
  out->set_y(c.placement.y);
  out->set_theta(c.placement.theta);
}

void FillConfiguration(const RobotSystem& sys, const SystemConfiguration& q,
                       google::protobuf::RepeatedPtrField<proto::RobotConfiguration>* out) {
  for (int r = 0; r < sys.num_robots(); ++r) {
    const RobotModel& m = sys.robot(r);
    if (m.nq() == 0) continue;
    proto::RobotConfiguration* rc = out->Add();
    rc->set_robot(m.name());
    const Eigen::VectorXd& qr = q[static_cast<size_t>(r)];
    if (HasFreeFlyer(m.kind())) {
      SetVec(qr.head<3>(), rc->mutable_base()->mutable_position());
      proto::Quaternion* quat = rc->mutable_base()->mutable_quaternion();
      quat->set_x(qr[3]);
      quat->set_y(qr[4]);
      quat->set_z(qr[5]);
      quat->set_w(qr[6]);
    }
    for (int b : m.moving_joint_bodies()) {
      proto::JointValue* j = rc->add_joint();
      j->set_name(m.body(b).joint.name);
      j->set_value(qr[m.body(b).joint.q_index]);
    }
  }
}

// Body poses of every robot at q, computed once per step: contacts, forces and centres of mass
// of one step all read them.
std::vector<RobotData> PosesAt(const RobotSystem& sys, const SystemConfiguration& q) {
  std::vector<RobotData> out;
  for (int r = 0; r < sys.num_robots(); ++r) {
    const RobotModel& m = sys.robot(r);
    out.push_back(m.MakeData());
    ForwardKinematics(m, q[static_cast<size_t>(r)], &out.back());
  }
  return out;
}

const Isometry3& BodyPose(const RobotSystem& sys, const std::vector<RobotData>& poses, int s) {
  const Surface& surf = sys.surface(s);
  return poses[static_cast<size_t>(surf.robot)].X_WB[static_cast<size_t>(surf.body)];
}

// World points of a contact's bearer vertices.
std::vector<Vector3> VertexPoints(const RobotSystem& sys, const ContactPatch& patch,
                                  const std::vector<RobotData>& poses) {
  const Isometry3& X_WB = BodyPose(sys, poses, patch.bearer);
  std::vector<Vector3> out;
  for (const Vector3& p : patch.p_bearer) out.push_back(X_WB * p);
  return out;
}

std::vector<Vector3> VertexPoints(const RobotSystem& sys, const Contact& c,
                                  const SystemConfiguration& q) {
  return VertexPoints(sys, MakeContactPatch(sys, c), PosesAt(sys, q));
}

void FillForces(const RobotSystem& sys, const Stance& force_stance,
                const std::vector<ContactForce>& forces, const SystemConfiguration& q,
                google::protobuf::RepeatedPtrField<proto::ContactForces>* out) {
  for (size_t k = 0; k < force_stance.size(); ++k) {
    const Contact& c = force_stance.contacts()[k];
    const ContactForce& f = forces[k];
    proto::ContactForces* cf = out->Add();
    cf->set_surface1(sys.SurfaceName(c.pair.s1));
    cf->set_surface2(sys.SurfaceName(c.pair.s2));
    if (f.vertex_forces.empty()) {
      SetVec(f.wrench.head<3>(), cf->mutable_wrench_force());
      SetVec(f.wrench.tail<3>(), cf->mutable_wrench_torque());
    } else {
      const std::vector<Vector3> pts = VertexPoints(sys, c, q);
      for (size_t v = 0; v < f.vertex_forces.size(); ++v) {
        proto::PointForce* pf = cf->add_point_force();
        SetVec(pts[v], pf->mutable_point());
        SetVec(f.vertex_forces[v], pf->mutable_force());
      }
    }
  }
}

proto::Plan ToProto(const Scenario& sc, const Plan& plan) {
  const RobotSystem& sys = sc.system;
  proto::Plan out;
  out.set_scenario(sc.name);
  out.set_status(ToProtoStatus(plan.status));
  out.set_planner(plan.planner);
  for (const PlanStep& step : plan.steps) {
    proto::PlanStep* ps = out.add_step();
    for (const Contact& c : step.stance.contacts()) FillContact(sys, c, ps->add_contact());
    FillConfiguration(sys, step.q, ps->mutable_configuration());
    FillForces(sys, step.force_stance, step.forces, step.q, ps->mutable_force());
    ps->set_change(step.change);
  }
  if (!plan.motion.empty()) {
    const MotionOptions& o = plan.motion_options;
    proto::Motion* po = out.mutable_motion_options();
    po->set_clearance(o.clearance);
    po->set_max_joint_step(o.max_joint_step);
    po->set_max_body_step(o.max_body_step);
    po->set_max_samples(o.max_samples);
    po->set_joint_speed(o.joint_speed);
    po->set_base_speed(o.base_speed);
    po->set_base_turn(o.base_turn);
    po->set_swing_rise(o.swing_rise);
  }
  for (const TransitionMotion& m : plan.motion) {
    proto::TransitionMotion* pm = out.add_motion();
    pm->set_from_step(m.from_step);
    pm->set_to_step(m.to_step);
    pm->set_status(ToString(m.status));
    if (!m.message.empty()) pm->set_message(m.message);
    pm->set_solves(m.solves);
    pm->set_solve_time_s(m.solve_time_s);
    for (const MotionSample& sample : m.samples) {
      proto::MotionSample* ps = pm->add_sample();
      ps->set_phase(ToString(sample.phase));
      ps->set_time_s(sample.time_s);
      FillConfiguration(sys, sample.q, ps->mutable_configuration());
      FillForces(sys, sample.force_stance, sample.forces, sample.q, ps->mutable_force());
      if (sample.clearance) {
        const ContactClearance& h = *sample.clearance;
        proto::Clearance* pc = ps->mutable_clearance();
        pc->set_surface1(sys.SurfaceName(h.pair.s1));
        pc->set_surface2(sys.SurfaceName(h.pair.s2));
        pc->set_x(h.placement.x);
        pc->set_y(h.placement.y);
        pc->set_theta(h.placement.theta);
        pc->set_gap(h.gap);
      }
    }
  }
  proto::PlanStatistics* st = out.mutable_stats();
  st->set_steps(plan.stats.steps);
  st->set_tree_size(plan.stats.tree_size);
  st->set_expansions(plan.stats.expansions);
  st->set_solves_type1(plan.stats.solves_type1);
  st->set_solves_type2(plan.stats.solves_type2);
  st->set_solves_type3(plan.stats.solves_type3);
  st->set_screened_candidates(plan.stats.screened);
  st->set_solve_time_s(plan.stats.solve_time_s);
  st->set_wall_time_s(plan.stats.wall_time_s);
  return out;
}

}  // namespace

void WriteTextFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  MCSP_THROW_UNLESS(out.good(), path + ": cannot write file");
  out << text;
  out.close();
  MCSP_THROW_UNLESS(out.good(), path + ": write failed");
}

void WritePlanFile(const std::string& path, const Scenario& sc, const Plan& plan) {
  const proto::Plan msg = ToProto(sc, plan);
  std::string bytes;
  if (EndsWith(path, ".pbtxt")) {
    MCSP_THROW_UNLESS(google::protobuf::TextFormat::PrintToString(msg, &bytes),
                      path + ": cannot format plan");
  } else if (EndsWith(path, ".pb")) {
    MCSP_THROW_UNLESS(msg.SerializeToString(&bytes), path + ": cannot serialise plan");
  } else {
    throw InputError(path + ": plan files end in .pb (binary) or .pbtxt (text)");
  }
  WriteTextFile(path, bytes);
}

void WriteRunStatistics(const std::string& path, const Scenario& sc, const Plan& plan) {
  Plan summary;
  summary.status = plan.status;
  summary.planner = plan.planner;
  summary.stats = plan.stats;
  proto::Plan msg = ToProto(sc, summary);
  if (const std::optional<FleetStatistics>& f = plan.stats.fleet) {
    proto::FleetStatistics* out = msg.mutable_stats()->mutable_fleet();
    out->set_requests(f->requests);
    out->set_reassigned(f->reassigned);
    out->set_timed_out(f->timed_out);
    out->set_rejected(f->rejected);
    out->set_duplicates(f->duplicates);
    out->set_look_ahead(f->speculative);
    out->set_look_ahead_used(f->speculative_hits);
  }
  std::string text;
  MCSP_THROW_UNLESS(google::protobuf::TextFormat::PrintToString(msg, &text),
                    path + ": cannot format the run statistics");
  WriteTextFile(path, text);
}

Plan ReadRunStatistics(const std::string& path) {
  proto::Plan msg;
  ParseTextInput(ReadInputFile(path, kMaxTextFileBytes, "run statistics"), path, &msg);
  MCSP_THROW_UNLESS(msg.has_status() && msg.has_stats(),
                    path + ": run statistics need a status and stats");
  Plan plan;
  plan.status = FromProtoStatus(msg.status());
  plan.planner = msg.planner();
  const proto::PlanStatistics& st = msg.stats();
  plan.stats.steps = st.steps();
  plan.stats.tree_size = st.tree_size();
  plan.stats.expansions = st.expansions();
  plan.stats.solves_type1 = st.solves_type1();
  plan.stats.solves_type2 = st.solves_type2();
  plan.stats.solves_type3 = st.solves_type3();
  plan.stats.screened = st.screened_candidates();
  plan.stats.solve_time_s = st.solve_time_s();
  plan.stats.wall_time_s = st.wall_time_s();
  if (st.has_fleet()) {
    const proto::FleetStatistics& f = st.fleet();
    plan.stats.fleet =
        FleetStatistics{f.requests(),   f.reassigned(), f.timed_out(),      f.rejected(),
                        f.duplicates(), f.look_ahead(), f.look_ahead_used()};
  }
  return plan;
}

namespace {

SystemConfiguration ReadConfiguration(
    const RobotSystem& sys, const google::protobuf::RepeatedPtrField<proto::RobotConfiguration>& in,
    const SystemConfiguration& base, const std::string& path, const std::string& where) {
  SystemConfiguration out = base;
  for (const proto::RobotConfiguration& rc : in) {
    const auto r = sys.FindRobot(rc.robot());
    MCSP_THROW_UNLESS(r.has_value(), path + ": " + where + ": unknown robot '" + rc.robot() + "'");
    const RobotModel& m = sys.robot(*r);
    Eigen::VectorXd& q = out[static_cast<size_t>(*r)];
    if (rc.has_base()) {
      MCSP_THROW_UNLESS(HasFreeFlyer(m.kind()),
                        path + ": " + where + ": robot '" + rc.robot() + "' has no free base");
      q.head<3>() = GetVec(rc.base().position());
      q[3] = rc.base().quaternion().x();
      q[4] = rc.base().quaternion().y();
      q[5] = rc.base().quaternion().z();
      q[6] = rc.base().quaternion().w();
    }
    for (const proto::JointValue& j : rc.joint()) {
      const auto b = m.FindJoint(j.name());
      MCSP_THROW_UNLESS(
          b.has_value() && m.body(*b).joint.q_index >= 0,
          path + ": " + where + ": robot '" + rc.robot() + "' has no joint '" + j.name() + "'");
      q[m.body(*b).joint.q_index] = j.value();
    }
  }
  return out;
}

SurfacePair ReadPair(const RobotSystem& sys, const std::string& s1, const std::string& s2,
                     const std::string& path, const std::string& where, bool* swapped) {
  auto surface = [&](const std::string& name) {
    const auto s = sys.FindSurface(name);
    MCSP_THROW_UNLESS(s.has_value(), path + ": " + where + ": unknown surface '" + name + "'");
    return *s;
  };
  return sys.MakePair(surface(s1), surface(s2), swapped);
}

// The force-bearing stance of a posture, contact by contact with the placements of the closed
// contacts `geometry`, and its forces in stance order.
void ReadForces(const RobotSystem& sys,
                const google::protobuf::RepeatedPtrField<proto::ContactForces>& in,
                const Stance& geometry, const std::string& path, const std::string& where,
                Stance* force_stance, std::vector<ContactForce>* forces) {
  std::vector<std::pair<SurfacePair, ContactForce>> read;
  for (const proto::ContactForces& cf : in) {
    bool swapped = false;
    const SurfacePair p = ReadPair(sys, cf.surface1(), cf.surface2(), path, where, &swapped);
    ContactForce f;
    for (const proto::PointForce& pf : cf.point_force())
      f.vertex_forces.push_back(GetVec(pf.force()));
    if (cf.point_force_size() == 0)
      f.wrench << GetVec(cf.wrench_force()), GetVec(cf.wrench_torque());
    const Contact* closed = geometry.Find(p);
    *force_stance = force_stance->With(Contact{p, closed ? closed->placement : Placement{}});
    read.emplace_back(p, f);
  }
  // Read in file order; the stance keeps its own order.
  forces->assign(force_stance->size(), ContactForce());
  for (size_t k = 0; k < force_stance->size(); ++k) {
    for (const auto& [p, f] : read) {
      if (p == force_stance->contacts()[k].pair) (*forces)[k] = f;
    }
  }
}

InverseStanceStatus ReadSolveStatus(const std::string& name, const std::string& path,
                                    const std::string& where) {
  for (InverseStanceStatus s :
       {InverseStanceStatus::kSolved, InverseStanceStatus::kInfeasible,
        InverseStanceStatus::kIterationLimit, InverseStanceStatus::kTimeLimit,
        InverseStanceStatus::kNumericalTrouble, InverseStanceStatus::kInvalid,
        InverseStanceStatus::kScreened, InverseStanceStatus::kRejected}) {
    if (name == ToString(s)) return s;
  }
  throw InputError(path + ": " + where + ": status: unknown status '" + name + "'");
}

MotionPhase ReadPhase(const std::string& name, const std::string& path, const std::string& where) {
  for (MotionPhase p : {MotionPhase::kStep, MotionPhase::kLiftOff, MotionPhase::kTransfer,
                        MotionPhase::kApproach}) {
    if (name == ToString(p)) return p;
  }
  throw InputError(path + ": " + where + ": phase: unknown phase '" + name + "'");
}

// The motion of a plan whose steps are read: each sample's closed contacts are its
// transition's stance (a step sample: the step's own), as the planner wrote them.
std::vector<TransitionMotion> ReadMotion(
    const RobotSystem& sys, const google::protobuf::RepeatedPtrField<proto::TransitionMotion>& in,
    const std::vector<PlanStep>& steps, const std::string& path) {
  std::vector<TransitionMotion> out;
  for (int i = 0; i < in.size(); ++i) {
    const proto::TransitionMotion& pm = in.Get(i);
    const std::string where = "motion[" + std::to_string(i) + "]";
    const int from = pm.from_step();
    MCSP_THROW_UNLESS(
        from >= 0 && static_cast<size_t>(from) + 1 < steps.size() && pm.to_step() == from + 1,
        path + ": " + where + ": from_step/to_step: not two consecutive steps of " + "the plan (" +
            std::to_string(from) + ", " + std::to_string(pm.to_step()) + ")");
    TransitionMotion m;
    m.from_step = from;
    m.to_step = from + 1;
    m.status = ReadSolveStatus(pm.status(), path, where);
    m.message = pm.message();
    m.solves = pm.solves();
    m.solve_time_s = pm.solve_time_s();
    const PlanStep& a = steps[static_cast<size_t>(from)];
    const PlanStep& b = steps[static_cast<size_t>(from) + 1];
    for (int k = 0; k < pm.sample_size(); ++k) {
      const proto::MotionSample& ps = pm.sample(k);
      const std::string at = where + ".sample[" + std::to_string(k) + "]";
      MotionSample sample;
      sample.phase = ReadPhase(ps.phase(), path, at);
      sample.time_s = ps.time_s();
      sample.q = ReadConfiguration(sys, ps.configuration(), a.q, path, at);
      const bool last = k + 1 == pm.sample_size();
      sample.geometry = sample.phase != MotionPhase::kStep ? a.stance
                        : last                             ? b.geometry
                                                           : a.geometry;
      ReadForces(sys, ps.force(), sample.geometry, path, at, &sample.force_stance, &sample.forces);
      if (ps.has_clearance()) {
        const proto::Clearance& pc = ps.clearance();
        bool swapped = false;
        ContactClearance h;
        h.pair = ReadPair(sys, pc.surface1(), pc.surface2(), path, at + ".clearance", &swapped);
        const Placement pl{pc.x(), pc.y(), pc.theta()};
        h.placement = swapped ? SwappedPlacement(pl) : pl;
        h.gap = pc.gap();
        sample.clearance = h;
      }
      m.samples.push_back(std::move(sample));
    }
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace

Plan ReadPlanFile(const std::string& path, const Scenario& sc) {
  return ParsePlan(ReadInputFile(path, kMaxTextFileBytes, "plan"), path, sc);
}

Plan ParsePlan(const std::string& bytes, const std::string& path, const Scenario& sc) {
  const RobotSystem& sys = sc.system;
  proto::Plan msg;
  if (EndsWith(path, ".pbtxt")) {
    ParseTextInput(bytes, path, &msg);
  } else {
    ParseBinaryInput(bytes, path, &msg);
  }
  Plan plan;
  plan.planner = msg.planner();
  plan.status = msg.status() == proto::PLAN_SOLVED ? PlanStatus::kSolved : PlanStatus::kInvalid;
  for (int i = 0; i < msg.step_size(); ++i) {
    const proto::PlanStep& ps = msg.step(i);
    const std::string where = "step[" + std::to_string(i) + "]";
    PlanStep step;
    std::vector<Contact> contacts;
    for (const proto::Contact& c : ps.contact()) {
      bool swapped = false;
      const SurfacePair p = ReadPair(sys, c.surface1(), c.surface2(), path, where, &swapped);
      const Placement pl{c.x(), c.y(), c.theta()};
      contacts.push_back(Contact{p, swapped ? SwappedPlacement(pl) : pl});
    }
    step.stance = Stance(contacts);
    step.q = ReadConfiguration(sys, ps.configuration(), sc.start_configuration, path, where);
    ReadForces(sys, ps.force(), step.stance, path, where, &step.force_stance, &step.forces);
    step.change = ps.change();
    plan.steps.push_back(step);
  }
  // The geometry of a transition is sigma_{i-1} ∪ sigma_i.
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    PlanStep& s = plan.steps[i];
    s.geometry = s.stance;
    if (i > 0) {
      for (const Contact& c : plan.steps[i - 1].stance.contacts()) {
        if (!s.geometry.Contains(c.pair)) s.geometry = s.geometry.With(c);
      }
    }
  }
  plan.motion = ReadMotion(sys, msg.motion(), plan.steps, path);
  if (msg.has_motion_options()) {
    const proto::Motion& po = msg.motion_options();
    MotionOptions& o = plan.motion_options;
    o.clearance = po.clearance();
    o.max_joint_step = po.max_joint_step();
    o.max_body_step = po.max_body_step();
    o.max_samples = po.max_samples();
    o.joint_speed = po.joint_speed();
    o.base_speed = po.base_speed();
    o.base_turn = po.base_turn();
    o.swing_rise = po.swing_rise();
    try {
      CheckMotionOptions(o, 0.0);
    } catch (const InputError& e) {
      throw InputError(path + ": motion_options: " + e.what());
    }
  }
  return plan;
}

namespace {

const char* ContactTypeName(ContactType t) {
  return t == ContactType::kBilateral ? "bilateral" : "unilateral";
}

using Json = nlohmann::ordered_json;  // keys in the order written: the file reads top-down

Json Vec(const Vector3& v) { return Json::array({Json(v.x()), Json(v.y()), Json(v.z())}); }

// A pose as {"position": [x, y, z], "quaternion": [x, y, z, w]}, the order of the plan's
// free-flyer bases (and of three.js).
Json Pose(const Isometry3& X) {
  const Eigen::Quaterniond q(X.linear());
  return Json{{"position", Vec(X.translation())},
              {"quaternion", Json::array({Json(q.x()), Json(q.y()), Json(q.z()), Json(q.w())})}};
}

// One contact of a step: the pair by name, the placement, and where its patch lies in world at
// the step's configuration (the bearer's vertices, where its forces act).
Json ContactJson(const RobotSystem& sys, const Contact& c, const std::vector<RobotData>& poses) {
  const ContactPatch patch = MakeContactPatch(sys, c);
  Json points = Json::array();
  for (const Vector3& p : VertexPoints(sys, patch, poses)) points.push_back(Vec(p));
  return Json{{"robot1", sys.robot(c.pair.r1).name()},
              {"surface1", sys.surface(c.pair.s1).name},
              {"robot2", sys.robot(c.pair.r2).name()},
              {"surface2", sys.surface(c.pair.s2).name},
              {"x", Json(c.placement.x)},
              {"y", Json(c.placement.y)},
              {"theta", Json(c.placement.theta)},
              {"type", ContactTypeName(patch.type)},
              {"friction", Json(patch.friction)},
              {"bearer", sys.SurfaceName(patch.bearer)},
              {"points", points}};
}

// What the viewer needs to draw the system without the scenario's folder: each robot with its
// URDF text and where fixed roots sit, and every surface in its body frame.
void SystemJson(const Scenario& sc, Json* j) {
  const RobotSystem& sys = sc.system;
  Json robots = Json::array();
  for (int r = 0; r < sys.num_robots(); ++r) {
    const RobotModel& m = sys.robot(r);
    Json robot{{"name", m.name()},
               {"kind", ToString(m.kind())},
               {"root_body", m.body(0).name},
               {"mass", Json(m.total_mass())}};
    if (!HasFreeFlyer(m.kind())) robot["base_placement"] = Pose(m.base_placement());
    const bool has_source = static_cast<size_t>(r) < sc.robot_sources.size();
    const RobotSource* source = has_source ? &sc.robot_sources[static_cast<size_t>(r)] : nullptr;
    robot["urdf"] = source ? Json(source->urdf) : Json(nullptr);
    robot["urdf_text"] = source ? Json(source->urdf_text) : Json(nullptr);
    // Where the URDF's meshes are on this host, so that mcsp-view can serve them.
    Json meshes = Json::object();
    if (source) {
      for (const auto& [name, path] : source->mesh_files) meshes[name] = path;
    }
    robot["mesh_files"] = meshes;
    robots.push_back(robot);
  }
  (*j)["robots"] = robots;
  Json surfaces = Json::array();
  for (int k = 0; k < sys.num_surfaces(); ++k) {
    const Surface& s = sys.surface(k);
    const RobotModel& m = sys.robot(s.robot);
    Json surface{{"robot", m.name()},
                 {"name", s.name},
                 {"body", m.body(s.body).name},
                 {"type", ContactTypeName(s.type)},
                 {"friction", Json(s.friction)}};
    if (s.sphere_radius > 0) surface["sphere_radius"] = Json(s.sphere_radius);
    surface["frame"] = Pose(s.X_BS);
    Json polygon = Json::array();
    for (const Eigen::Vector2d& v : s.polygon) polygon.push_back({Json(v.x()), Json(v.y())});
    surface["polygon"] = polygon;
    surfaces.push_back(surface);
  }
  (*j)["surfaces"] = surfaces;
}

Json ForceJson(const RobotSystem& sys, const Contact& c, const ContactForce& f,
               const std::vector<RobotData>& poses, size_t step) {
  const ContactPatch patch = MakeContactPatch(sys, c);
  // Forces act on the bearer's body; the other body gets the opposite.
  Json out{{"robot1", sys.robot(c.pair.r1).name()}, {"surface1", sys.surface(c.pair.s1).name},
           {"robot2", sys.robot(c.pair.r2).name()}, {"surface2", sys.surface(c.pair.s2).name},
           {"type", ContactTypeName(patch.type)},   {"bearer", sys.SurfaceName(patch.bearer)}};
  if (f.vertex_forces.empty()) {
    out["wrench"] = Json{{"force", Vec(f.wrench.head<3>())},
                         {"torque", Vec(f.wrench.tail<3>())},
                         {"origin", Vec(BodyPose(sys, poses, patch.bearer) * patch.origin_bearer)}};
    return out;
  }
  const std::vector<Vector3> pts = VertexPoints(sys, patch, poses);
  MCSP_THROW_UNLESS(pts.size() == f.vertex_forces.size(),
                    "plan JSON: step " + std::to_string(step) + ": " +
                        std::to_string(f.vertex_forces.size()) + " vertex forces for " +
                        std::to_string(pts.size()) + " patch vertices");
  Json points = Json::array();
  for (size_t v = 0; v < pts.size(); ++v) {
    points.push_back(Json{{"point", Vec(pts[v])}, {"force", Vec(f.vertex_forces[v])}});
  }
  out["points"] = points;
  return out;
}

// Joint values by robot, free-flyer poses, and world centres of mass (which the viewer
// projects onto the support polygon) of one posture.
Json PostureJson(const RobotSystem& sys, const SystemConfiguration& q_all,
                 const std::vector<RobotData>& poses) {
  Json configuration = Json::object();
  Json base = Json::object();
  // Centres of mass in world of every robot with mass: the viewer projects them onto the
  // support polygon.
  Json com = Json::object();
  for (int r = 0; r < sys.num_robots(); ++r) {
    const RobotModel& m = sys.robot(r);
    const Eigen::VectorXd& q = q_all[static_cast<size_t>(r)];
    if (m.num_joint_dofs() > 0) {
      Json joints = Json::object();
      for (int b : m.moving_joint_bodies()) {
        const Joint& jt = m.body(b).joint;
        joints[jt.name] = Json(q[jt.q_index]);
      }
      configuration[m.name()] = joints;
    }
    if (HasFreeFlyer(m.kind())) {
      base[m.name()] =
          Json{{"position", Vec(q.head<3>())},
               {"quaternion", Json::array({Json(q[3]), Json(q[4]), Json(q[5]), Json(q[6])})}};
    }
    if (m.kind() != RobotKind::kEnvironment && m.total_mass() > 0) {
      com[m.name()] = Vec(CenterOfMass(m, poses[static_cast<size_t>(r)]));
    }
  }
  return Json{{"configuration", configuration}, {"base", base}, {"com", com}};
}

Json StepJson(const RobotSystem& sys, const PlanStep& s, size_t index) {
  const std::vector<RobotData> poses = PosesAt(sys, s.q);
  Json contacts = Json::array();
  for (const Contact& c : s.stance.contacts()) contacts.push_back(ContactJson(sys, c, poses));
  // Contacts still closed at the transition configuration but gone from sigma_i: the one a
  // "remove" step lifts (sigma_{i-1} ∪ sigma_i minus sigma_i).
  Json released = Json::array();
  for (const Contact& c : s.geometry.contacts()) {
    if (!s.stance.Contains(c.pair)) released.push_back(ContactJson(sys, c, poses));
  }
  Json posture = PostureJson(sys, s.q, poses);
  Json forces = Json::array();
  for (size_t k = 0; k < s.force_stance.size(); ++k) {
    forces.push_back(ForceJson(sys, s.force_stance.contacts()[k], s.forces[k], poses, index));
  }
  return Json{{"change", s.change},      {"contacts", contacts},
              {"released", released},    {"configuration", posture["configuration"]},
              {"base", posture["base"]}, {"com", posture["com"]},
              {"forces", forces}};
}

// One motion sample: its time and phase, the posture as a step has it, the forces, and the
// moving pair's clearance.
Json SampleJson(const RobotSystem& sys, const MotionSample& m, size_t transition) {
  const std::vector<RobotData> poses = PosesAt(sys, m.q);
  Json posture = PostureJson(sys, m.q, poses);
  Json forces = Json::array();
  for (size_t k = 0; k < m.force_stance.size(); ++k) {
    forces.push_back(ForceJson(sys, m.force_stance.contacts()[k], m.forces[k], poses, transition));
  }
  Json out{{"time", Json(m.time_s)},
           {"phase", ToString(m.phase)},
           {"configuration", posture["configuration"]},
           {"base", posture["base"]},
           {"com", posture["com"]},
           {"forces", forces}};
  if (m.clearance) {
    out["clearance"] = Json{{"surface1", sys.SurfaceName(m.clearance->pair.s1)},
                            {"surface2", sys.SurfaceName(m.clearance->pair.s2)},
                            {"gap", Json(m.clearance->gap)}};
  }
  return out;
}

}  // namespace

std::string PlanToJson(const Scenario& sc, const Plan& plan) {
  // version 2 added robots, surfaces, contact patches in world, released contacts and CoMs.
  Json j{{"version", 2},
         {"scenario", sc.name},
         {"status", ToString(plan.status)},
         {"planner", plan.planner}};
  if (!plan.message.empty()) j["message"] = plan.message;
  const PlanStatistics& st = plan.stats;
  j["stats"] = Json{{"steps", st.steps},
                    {"tree_size", st.tree_size},
                    {"expansions", st.expansions},
                    {"solves", st.solves()},
                    {"solves_type1", st.solves_type1},
                    {"solves_type2", st.solves_type2},
                    {"solves_type3", st.solves_type3},
                    {"screened", st.screened},
                    {"solve_time_s", Json(st.solve_time_s)},
                    {"wall_time_s", Json(st.wall_time_s)}};
  SystemJson(sc, &j);
  Json steps = Json::array();
  for (size_t i = 0; i < plan.steps.size(); ++i)
    steps.push_back(StepJson(sc.system, plan.steps[i], i));
  j["steps"] = steps;
  if (!plan.motion.empty()) {
    Json motion = Json::array();
    for (size_t i = 0; i < plan.motion.size(); ++i) {
      const TransitionMotion& m = plan.motion[i];
      Json samples = Json::array();
      for (const MotionSample& sample : m.samples)
        samples.push_back(SampleJson(sc.system, sample, i));
      Json t{{"from_step", m.from_step}, {"to_step", m.to_step}, {"status", ToString(m.status)}};
      if (!m.message.empty()) t["message"] = m.message;
      t["solves"] = m.solves;
      t["samples"] = samples;
      motion.push_back(t);
    }
    j["motion"] = motion;
  }
  // Indented by one space (the viewer and scripts read it; people grep it); bytes that are not
  // UTF-8 in a name or URDF become U+FFFD rather than an exception; non-finite numbers (a failed
  // step's residue) are written as null, as JavaScript's JSON.stringify writes them.
  return j.dump(1, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace mcsp

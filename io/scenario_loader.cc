#include "io/scenario_loader.h"

#include <google/protobuf/text_format.h>

#include <climits>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

#include "core/configuration.h"
#include "core/contact_equations.h"
#include "core/error.h"
#include "core/input_file.h"
#include "io/protobuf_input.h"
#include "io/srdf_file.h"
#include "io/urdf_loader.h"
#include "scenario.pb.h"

namespace mcsp {
namespace {

namespace pb = google::protobuf;
using Tree = pb::TextFormat::ParseInfoTree;

// A message inside the parsed file: where it is, and how to name its fields in errors, e.g.
// "biped.pbtxt:12:5: surface[2].body: unknown body 'LLEG_LNK5' of robot 'hrp2'".
class Site {
 public:
  Site(const std::string* file, const Tree* tree, const pb::Descriptor* type, std::string path,
       pb::TextFormat::ParseLocation loc)
      : file_(file), tree_(tree), type_(type), path_(std::move(path)), loc_(loc) {}

  Site Nested(const std::string& field, int index = -1) const {
    const pb::FieldDescriptor* f = Field(field);
    const Tree* sub = tree_ ? tree_->GetTreeForNested(f, TreeIndex(f, index)) : nullptr;
    return Site(file_, sub, f->message_type(), Name(field, index), Location(f, index));
  }

  // Error about one field (or about this message if field is empty).
  InputError Error(const std::string& field, int index, const std::string& msg) const {
    pb::TextFormat::ParseLocation loc = loc_;
    std::string name = path_;
    if (!field.empty()) {
      const pb::TextFormat::ParseLocation l = Location(Field(field), index);
      if (l.line >= 0) loc = l;
      name = Name(field, index);
    }
    std::ostringstream s;
    s << *file_;
    if (loc.line >= 0) s << ":" << loc.line + 1 << ":" << loc.column + 1;
    s << ": " << (name.empty() ? "" : name + ": ") << msg;
    return InputError(s.str());
  }
  InputError Error(const std::string& msg) const { return Error("", -1, msg); }

 private:
  const pb::FieldDescriptor* Field(const std::string& name) const {
    const pb::FieldDescriptor* f = type_->FindFieldByName(name);
    if (f == nullptr) throw std::logic_error("no field " + name + " in " + type_->name());
    return f;
  }
  pb::TextFormat::ParseLocation Location(const pb::FieldDescriptor* f, int index) const {
    if (tree_ == nullptr) return loc_;
    const pb::TextFormat::ParseLocation l = tree_->GetLocation(f, TreeIndex(f, index));
    return l.line >= 0 ? l : loc_;
  }
  // The parse tree wants -1 for singular fields and a valid index for repeated ones; an error
  // about a repeated field as a whole points at its first element.
  static int TreeIndex(const pb::FieldDescriptor* f, int index) {
    return f->is_repeated() ? std::max(index, 0) : -1;
  }
  std::string Name(const std::string& field, int index) const {
    std::string n = path_.empty() ? field : path_ + "." + field;
    if (index >= 0) n += "[" + std::to_string(index) + "]";
    return n;
  }

  const std::string* file_;
  const Tree* tree_;
  const pb::Descriptor* type_;
  std::string path_;
  pb::TextFormat::ParseLocation loc_;
};

Vector3 ToVector(const proto::Vec3& v) { return Vector3(v.x(), v.y(), v.z()); }

Matrix3 ToRotation(const proto::Quaternion& q, const Site& site, const std::string& field) {
  const Eigen::Quaterniond e(q.w(), q.x(), q.y(), q.z());
  if (e.norm() < 1e-9) throw site.Error(field, -1, "quaternion is zero");
  return e.normalized().toRotationMatrix();
}

Isometry3 ToPose(const proto::Pose& p, const Site& site) {
  Matrix3 R = Matrix3::Identity();
  if (p.has_rpy()) R = RotationFromRpy(ToVector(p.rpy()));
  if (p.has_quaternion()) R = ToRotation(p.quaternion(), site, "quaternion");
  return MakeIsometry(R, ToVector(p.position()));
}

std::string Dirname(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

RobotKind ToKind(proto::RobotKind k) {
  switch (k) {
    case proto::FREE_BASE:
      return RobotKind::kFreeBase;
    case proto::FIXED_BASE:
      return RobotKind::kFixedBase;
    case proto::RIGID_OBJECT:
      return RobotKind::kRigidObject;
    case proto::ENVIRONMENT:
      return RobotKind::kEnvironment;
  }
  return RobotKind::kFreeBase;
}

// The rotation that takes the model's up axis to +z.
Isometry3 UpAxisTurn(proto::UpAxis up) {
  switch (up) {
    case proto::Y_UP:
      return MakeIsometry(RotationFromRpy(Vector3(M_PI / 2, 0, 0)), Vector3::Zero());
    case proto::X_UP:
      return MakeIsometry(RotationFromRpy(Vector3(0, -M_PI / 2, 0)), Vector3::Zero());
    case proto::Z_UP:
      break;
  }
  return Isometry3::Identity();
}

// Whether the body, or a body linked to it through fixed joints only, has collision geometry.
bool RigidGroupHasGeometry(const RobotModel& model, int body) {
  auto group_root = [&](int b) {
    while (model.body(b).parent >= 0 && model.body(b).joint.type == JointType::kFixed)
      b = model.body(b).parent;
    return b;
  };
  const int root = group_root(body);
  for (int b = 0; b < model.num_bodies(); ++b) {
    if (group_root(b) == root && !model.body(b).geometries.empty()) return true;
  }
  return false;
}

// Bounds of a scenario (Builder::CheckBounds): far above the paper's scenarios (5 robots, 33
// surfaces, 4-vertex polygons) and any user's we know of.
constexpr int kMaxScenarioRobots = 64;
constexpr int kMaxScenarioSurfaces = 4096;
constexpr int kMaxScenarioContacts = 256;
constexpr int kMaxPolygonVertices = 256;
constexpr size_t kMaxScenarioName = 128;

class Builder {
 public:
  Builder(const proto::Scenario& msg, const Site& root, const ScenarioReaders& readers)
      : msg_(msg), root_(root), readers_(readers) {}

  LoadedScenario Build(const std::string& source) {
    CheckBounds();
    LoadedScenario out;
    out.scenario.name = msg_.name();
    out.scenario.source_file = source;
    BuildRobots();
    BuildSurfaces();
    out.scenario.system = RobotSystem(std::move(robots_), std::move(surfaces_));
    out.scenario.robot_sources = std::move(sources_);
    for (size_t i = 0; i < self_contact_.size(); ++i) {
      if (self_contact_[i])
        out.scenario.system.SetSelfContact(static_cast<int>(i), SelfContact::kAllowed);
    }
    system_ = &out.scenario.system;
    out.scenario.system.SetCollisionRules(BuildCollisionRules());
    out.scenario.start_configuration =
        Configurations(msg_.start_configuration(), root_, "start_configuration");
    out.scenario.start_stance =
        Contacts(msg_.start_stance(), "start_stance", out.scenario.start_configuration);
    for (int i = 0; i < msg_.persistent_contact_size(); ++i) {
      const Site site = root_.Nested("persistent_contact", i);
      out.scenario.persistent.push_back(Pair(msg_.persistent_contact(i), site, nullptr));
    }
    CheckNoDuplicatePairs(out.scenario.persistent, "persistent_contact");
    out.scenario.goal = BuildGoal();
    out.scenario.options = Options();
    out.scenario.motion = Motion();
    out.notes = std::move(notes_);
    return out;
  }

 private:
  MeshHullOptions MeshOptions() const {
    MeshHullOptions o;
    const proto::Meshes& m = msg_.meshes();
    const Site site = root_.Nested("meshes");
    for (int i = 0; i < m.package_path_size(); ++i) {
      if (m.package_path(i).empty()) throw site.Error("package_path", i, "empty folder");
      o.search.roots.push_back(m.package_path(i));
    }
    for (int i = 0; i < m.package_size(); ++i) {
      const Site p = site.Nested("package", i);
      if (m.package(i).name().empty()) throw p.Error("name", -1, "a package needs a name");
      if (m.package(i).path().empty()) throw p.Error("path", -1, "a package needs a folder");
      o.search.packages.emplace_back(m.package(i).name(), m.package(i).path());
    }
    if (m.max_hull_vertices() < 4 || m.max_hull_vertices() > kMaxHullVertices) {
      throw site.Error("max_hull_vertices", -1,
                       "must lie in [4, " + std::to_string(kMaxHullVertices) + "]");
    }
    o.hull.max_vertices = m.max_hull_vertices();
    return o;
  }

  // Environment robots are numbered first (Definition 1 with several environment pieces).
  // What a scenario from anyone (a file, a DDS sample) may ask for, before any of it is built:
  // the candidate pairs grow with the square of the surfaces, every polygon vertex is a force
  // variable, and names end up in messages, logs and the viewer's page.
  void CheckBounds() const {
    auto at_most = [&](const char* field, int count, int max) {
      if (count > max) {
        throw root_.Error(
            field, max,
            std::to_string(count) + " given, at most " + std::to_string(max) + " are accepted");
      }
    };
    at_most("robot", msg_.robot_size(), kMaxScenarioRobots);
    at_most("surface", msg_.surface_size(), kMaxScenarioSurfaces);
    at_most("start_stance", msg_.start_stance_size(), kMaxScenarioContacts);
    at_most("persistent_contact", msg_.persistent_contact_size(), kMaxScenarioContacts);
    auto check_name = [](const Site& site, const char* field, const std::string& name) {
      if (name.size() > kMaxScenarioName) {
        throw site.Error(field, -1,
                         "a name of " + std::to_string(name.size()) + " characters; at most " +
                             std::to_string(kMaxScenarioName) + " are accepted");
      }
      for (const char c : name) {
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          throw site.Error(field, -1, "a name may not hold control characters");
        }
      }
    };
    check_name(root_, "name", msg_.name());
    for (int i = 0; i < msg_.robot_size(); ++i) {
      check_name(root_.Nested("robot", i), "name", msg_.robot(i).name());
    }
    for (int i = 0; i < msg_.surface_size(); ++i) {
      const Site site = root_.Nested("surface", i);
      const proto::Surface& s = msg_.surface(i);
      check_name(site, "name", s.name());
      for (const auto& [field, count] :
           {std::pair("vertex", s.vertex_size()), std::pair("point", s.point_size()),
            std::pair("contact_with", s.contact_with_size())}) {
        if (count > kMaxPolygonVertices) {
          throw site.Error(field, kMaxPolygonVertices,
                           std::to_string(count) + " given, at most " +
                               std::to_string(kMaxPolygonVertices) + " are accepted");
        }
      }
    }
  }

  void BuildRobots() {
    const MeshHullOptions mesh_options = MeshOptions();
    std::set<std::string> names;
    for (bool env_pass : {true, false}) {
      for (int i = 0; i < msg_.robot_size(); ++i) {
        const proto::Robot& r = msg_.robot(i);
        const Site site = root_.Nested("robot", i);
        if (!r.has_kind())
          throw site.Error("kind is missing (FREE_BASE, FIXED_BASE, RIGID_OBJECT or ENVIRONMENT)");
        if ((r.kind() == proto::ENVIRONMENT) != env_pass) continue;
        if (r.name().empty()) throw site.Error("name", -1, "robot needs a name");
        if (r.name().find('/') != std::string::npos)
          throw site.Error("name", -1, "robot names may not contain '/'");
        if (!names.insert(r.name()).second)
          throw site.Error("name", -1, "robot '" + r.name() + "' is defined twice");
        if (r.urdf().empty())
          throw site.Error("urdf", -1, "robot '" + r.name() + "' needs a urdf file");
        UrdfBodies parsed;
        std::string urdf_text;
        try {
          urdf_text = readers_.read_urdf(r.urdf());
          UrdfOptions urdf_options;
          if (readers_.mesh_hulls)
            urdf_options.read_mesh = readers_.mesh_hulls(r.urdf(), mesh_options);
          parsed = ParseUrdf(urdf_text, r.urdf(), urdf_options);
        } catch (const InputError& e) {
          throw site.Error("urdf", -1, e.what());
        }
        for (const std::string& n : parsed.notes) notes_.push_back(r.urdf() + ": " + n);
        ApplyTorqueOptions(r, site, &parsed.bodies);
        const RobotKind kind = ToKind(r.kind());
        if (r.has_base_placement() && HasFreeFlyer(kind)) {
          throw site.Error(
              "base_placement", -1,
              "a free-flying robot is placed by its configuration, not base_placement");
        }
        if (r.up_axis() != proto::Z_UP && HasFreeFlyer(kind)) {
          throw site.Error("up_axis", -1,
                           "a free-flying robot is turned by its configuration's base rotation, "
                           "not up_axis");
        }
        const Isometry3 X_WB =
            (r.has_base_placement() ? ToPose(r.base_placement(), site.Nested("base_placement"))
                                    : Isometry3::Identity()) *
            UpAxisTurn(r.up_axis());
        try {
          robots_.emplace_back(r.name(), kind, std::move(parsed.bodies), X_WB);
        } catch (const InputError& e) {
          throw site.Error("urdf", -1, e.what());
        }
        const RobotModel& built = robots_.back();
        bool has_geometry = false;
        for (const Body& b : built.bodies()) has_geometry = has_geometry || !b.geometries.empty();
        if (!has_geometry && built.kind() != RobotKind::kEnvironment &&
            !r.no_collision_geometry()) {
          throw site.Error("urdf", -1,
                           "robot '" + r.name() + "' has no collision geometry in " + r.urdf() +
                               ": collisions could not be checked (give its links <collision> "
                               "elements, or set no_collision_geometry: true)");
        }
        self_contact_.push_back(r.self_contact());
        no_geometry_.push_back(r.no_collision_geometry());
        RobotSource source{r.urdf(), std::move(urdf_text), {}};
        if (readers_.mesh_files) {
          for (const std::string& f : parsed.mesh_filenames) {
            const std::string path = readers_.mesh_files(r.urdf(), f, mesh_options);
            if (!path.empty()) source.mesh_files.emplace_back(f, path);
          }
        }
        sources_.push_back(std::move(source));
      }
    }
  }

  // Each robot's `collision` block, with its SRDF, as body pairs of the system.
  CollisionRules BuildCollisionRules() {
    CollisionRules rules;
    for (int i = 0; i < msg_.robot_size(); ++i) {
      const proto::Robot& r = msg_.robot(i);
      if (!r.has_collision()) continue;
      const Site site = root_.Nested("robot", i).Nested("collision");
      const int robot = *system_->FindRobot(r.name());
      // A link of this robot, or "robot/link" (link names may hold '/' themselves: "/wam7").
      auto body = [&](const std::string& name, const Site& at, const std::string& field) {
        int rr = robot;
        std::string link = name;
        const size_t slash = name.find('/');
        const bool own = system_->robot(robot).FindBody(name).has_value();
        if (!own && slash != std::string::npos && slash > 0) {
          const auto other = system_->FindRobot(name.substr(0, slash));
          if (!other) throw at.Error(field, -1, "no robot '" + name.substr(0, slash) + "'");
          rr = *other;
          link = name.substr(slash + 1);
        }
        const auto b = system_->robot(rr).FindBody(link);
        if (!b) {
          throw at.Error(field, -1,
                         "no link '" + link + "' in robot '" + system_->robot(rr).name() + "'");
        }
        return BodyRef{rr, *b};
      };
      auto pairs = [&](const pb::RepeatedPtrField<proto::LinkPair>& list, const char* field,
                       std::vector<BodyPair>* out) {
        for (int k = 0; k < list.size(); ++k) {
          const Site at = site.Nested(field, k);
          const BodyPair p{body(list.Get(k).a(), at, "a"), body(list.Get(k).b(), at, "b")};
          if (p.a == p.b) throw at.Error("b", -1, "a link is never checked against itself");
          if (system_->robot(p.a.robot).kind() == RobotKind::kEnvironment &&
              system_->robot(p.b.robot).kind() == RobotKind::kEnvironment) {
            throw at.Error("two environment links never move, so they are never checked");
          }
          out->push_back(p);
        }
      };
      pairs(r.collision().ignore(), "ignore", &rules.ignore);
      pairs(r.collision().check(), "check", &rules.check);
      if (r.collision().has_srdf()) {
        const std::string& path = r.collision().srdf();
        std::vector<SrdfDisabledPair> disabled;
        try {
          disabled = ParseSrdfDisabledCollisions(readers_.read_urdf(path), path);
        } catch (const InputError& e) {
          throw site.Error("srdf", -1, e.what());
        }
        const RobotModel& m = system_->robot(robot);
        for (const SrdfDisabledPair& d : disabled) {
          const auto a = m.FindBody(d.link1);
          const auto b = m.FindBody(d.link2);
          if (!a || !b) {
            throw site.Error("srdf", -1,
                             path + ":" + std::to_string(d.line) + ": no link '" +
                                 (a ? d.link2 : d.link1) + "' in robot '" + r.name() + "' (" +
                                 r.urdf() + ")");
          }
          if (*a != *b) rules.ignore.push_back({{robot, *a}, {robot, *b}});
        }
      }
    }
    return rules;
  }

  void ApplyTorqueOptions(const proto::Robot& r, const Site& site, std::vector<Body>* bodies) {
    const double inf = std::numeric_limits<double>::infinity();
    if (r.torque_limits() == proto::UNLIMITED) {
      for (Body& b : *bodies) b.joint.limits.effort = inf;
    }
    for (int k = 0; k < r.torque_free_joints_size(); ++k) {
      bool found = false;
      for (Body& b : *bodies) {
        if (b.parent >= 0 && b.joint.name == r.torque_free_joints(k)) {
          b.joint.limits.effort = inf;
          found = true;
        }
      }
      if (!found)
        throw site.Error("torque_free_joints", k,
                         "no joint '" + r.torque_free_joints(k) + "' in " + r.urdf());
    }
  }

  int RobotIndex(const std::string& name) const {
    for (size_t i = 0; i < robots_.size(); ++i) {
      if (robots_[i].name() == name) return static_cast<int>(i);
    }
    return -1;
  }

  void BuildSurfaces() {
    for (int i = 0; i < msg_.surface_size(); ++i) {
      const proto::Surface& s = msg_.surface(i);
      const Site site = root_.Nested("surface", i);
      Surface out;
      out.name = s.name();
      if (out.name.empty()) throw site.Error("name", -1, "surface needs a name");
      out.robot = RobotIndex(s.robot());
      if (out.robot < 0) throw site.Error("robot", -1, "unknown robot '" + s.robot() + "'");
      const RobotModel& model = robots_[static_cast<size_t>(out.robot)];
      const auto body = model.FindBody(s.body());
      if (!body)
        throw site.Error("body", -1,
                         "unknown body '" + s.body() + "' of robot '" + s.robot() + "'");
      out.body = *body;
      // A contact between shapes nobody modelled exempts nothing real from collision checks
      // and lets the other side sink in: the surface's rigid body must have geometry.
      if (!no_geometry_[static_cast<size_t>(out.robot)] &&
          !RigidGroupHasGeometry(model, out.body)) {
        throw site.Error("body", -1,
                         "body '" + s.body() + "' of robot '" + s.robot() +
                             "' has no collision geometry, nor does anything fixed to it (give it "
                             "<collision>, or set no_collision_geometry: true on the robot)");
      }
      for (const auto& other : surfaces_) {
        if (other.robot == out.robot && other.name == out.name) {
          throw site.Error("name", -1,
                           "surface '" + s.robot() + "/" + s.name() + "' is defined twice");
        }
      }
      if (s.point_size() > 0) {
        if (s.vertex_size() > 0 || s.has_frame())
          throw site.Error("point", 0,
                           "give either point (3-D) or frame with vertex (2-D), not both");
        std::vector<Vector3> pts;
        for (const auto& p : s.point()) pts.push_back(ToVector(p));
        const PolygonCheck check = SurfaceFromPoints(pts, 1e-6, &out.X_BS, &out.polygon);
        if (!check.ok()) throw site.Error("point", -1, check.message);
      } else {
        if (s.has_frame()) out.X_BS = ToPose(s.frame(), site.Nested("frame"));
        for (const auto& v : s.vertex()) out.polygon.emplace_back(v.x(), v.y());
        const PolygonCheck check = CheckConvexPolygon(out.polygon);
        if (!check.ok()) throw site.Error("vertex", -1, check.message);
      }
      out.type = s.type() == proto::BILATERAL ? ContactType::kBilateral : ContactType::kUnilateral;
      if (!(s.friction() >= 0.0))
        throw site.Error("friction", -1,
                         "friction coefficient mu must be >= 0, got " + Num(s.friction()));
      out.friction = s.friction();
      for (const auto& pattern : s.contact_with()) out.contact_with.push_back(pattern);
      if (s.has_sphere()) {
        if (!(s.sphere().radius() > 0.0))
          throw site.Nested("sphere").Error("radius", -1, "sphere radius must be > 0");
        out.sphere_radius = s.sphere().radius();
      }
      surfaces_.push_back(std::move(out));
    }
  }

  static std::string Num(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }

  SystemConfiguration Configurations(const pb::RepeatedPtrField<proto::RobotConfiguration>& list,
                                     const Site& parent, const std::string& field) {
    SystemConfiguration q;
    for (const RobotModel& m : system_->robots()) q.push_back(m.NeutralConfiguration());
    std::set<int> seen;
    for (int i = 0; i < list.size(); ++i) {
      const proto::RobotConfiguration& c = list.Get(i);
      const Site site = parent.Nested(field, i);
      const auto r = system_->FindRobot(c.robot());
      if (!r) throw site.Error("robot", -1, "unknown robot '" + c.robot() + "'");
      if (!seen.insert(*r).second)
        throw site.Error("robot", -1, "robot '" + c.robot() + "' is configured twice");
      const RobotModel& model = system_->robot(*r);
      Eigen::VectorXd& qr = q[static_cast<size_t>(*r)];
      if (c.has_base()) {
        if (!HasFreeFlyer(model.kind()))
          throw site.Error("base", -1, "robot '" + c.robot() + "' has no free-flying base");
        const Isometry3 X = ToPose(c.base(), site.Nested("base"));
        const Eigen::Quaterniond quat(X.linear());
        qr.head<3>() = X.translation();
        qr.segment<4>(3) << quat.x(), quat.y(), quat.z(), quat.w();
      }
      for (int k = 0; k < c.joint_size(); ++k) {
        const auto b = model.FindJoint(c.joint(k).name());
        if (!b || model.body(*b).joint.type == JointType::kFixed) {
          throw site.Nested("joint", k)
              .Error("name", -1,
                     "robot '" + c.robot() + "' has no moving joint '" + c.joint(k).name() + "'");
        }
        qr[model.body(*b).joint.q_index] = c.joint(k).value();
      }
    }
    return q;
  }

  SurfacePair Pair(const proto::Contact& c, const Site& site, bool* swapped) const {
    const auto a = system_->FindSurface(c.surface1());
    if (!a)
      throw site.Error("surface1", -1,
                       "unknown surface '" + c.surface1() + "' (write robot/surface)");
    const auto b = system_->FindSurface(c.surface2());
    if (!b)
      throw site.Error("surface2", -1,
                       "unknown surface '" + c.surface2() + "' (write robot/surface)");
    const ContactPairCheck check = system_->CheckContactPair(*a, *b);
    if (!check.possible())
      throw site.Error(
          "surface2", -1,
          c.surface1() + " and " + c.surface2() + " cannot form a contact: " + check.message);
    // MakePair numbers the surfaces canonically; *swapped says surface1 became s2.
    return system_->MakePair(*a, *b, swapped);
  }

  Stance Contacts(const pb::RepeatedPtrField<proto::Contact>& list, const std::string& field,
                  const SystemConfiguration& q) {
    std::vector<Contact> contacts;
    std::vector<SurfacePair> pairs;
    for (int i = 0; i < list.size(); ++i) {
      const proto::Contact& c = list.Get(i);
      const Site site = root_.Nested(field, i);
      bool swapped = false;
      Contact contact;
      contact.pair = Pair(c, site, &swapped);
      const int given = int(c.has_x()) + int(c.has_y()) + int(c.has_theta());
      if (given == 3) {
        const Placement p{c.x(), c.y(), c.theta()};
        contact.placement = swapped ? SwappedPlacement(p) : p;
      } else if (given == 0) {
        contact.placement = RecoverPlacement(system_->ComputeSurfaceFrameAt(contact.pair.s1, q),
                                             system_->ComputeSurfaceFrameAt(contact.pair.s2, q))
                                .placement;
      } else {
        throw site.Error(
            "give all of x, y and theta, or none (then they come from the start configuration)");
      }
      contacts.push_back(contact);
      pairs.push_back(contact.pair);
    }
    CheckNoDuplicatePairs(pairs, field);
    return Stance(std::move(contacts));
  }

  void CheckNoDuplicatePairs(const std::vector<SurfacePair>& pairs,
                             const std::string& field) const {
    for (size_t i = 0; i < pairs.size(); ++i) {
      for (size_t j = 0; j < i; ++j) {
        if (pairs[i] == pairs[j]) {
          throw root_.Error(field, static_cast<int>(i),
                            "duplicate surface pair " + system_->PairName(pairs[i]) + " (also " +
                                field + "[" + std::to_string(j) + "])");
        }
      }
    }
  }

  Goal BuildGoal() {
    Goal goal;
    const proto::Goal& g = msg_.goal();
    if (!msg_.has_goal() || g.target_case() == proto::Goal::TARGET_NOT_SET) {
      throw root_.Error("goal", -1, "the scenario needs a goal: stance, configuration or frames");
    }
    const Site site = root_.Nested("goal");
    if (!(g.contact_tolerance() >= 0.0) || !std::isfinite(g.contact_tolerance()))
      throw site.Error("contact_tolerance", -1, "must be a distance >= 0");
    goal.contact_tolerance = g.contact_tolerance();
    switch (g.target_case()) {
      case proto::Goal::kStance: {
        goal.kind = Goal::Kind::kStance;
        const Site s = site.Nested("stance");
        std::vector<Contact> contacts;
        for (int i = 0; i < g.stance().contact_size(); ++i) {
          const proto::Contact& c = g.stance().contact(i);
          const Site cs = s.Nested("contact", i);
          bool swapped = false;
          Contact contact;
          contact.pair = Pair(c, cs, &swapped);
          if (!(c.has_x() && c.has_y() && c.has_theta()))
            throw cs.Error("a goal contact needs x, y and theta");
          const Placement p{c.x(), c.y(), c.theta()};
          contact.placement = swapped ? SwappedPlacement(p) : p;
          for (const Contact& other : contacts) {
            if (other.pair == contact.pair)
              throw cs.Error("duplicate surface pair " + system_->PairName(contact.pair));
          }
          contacts.push_back(contact);
        }
        goal.stance = Stance(std::move(contacts));
        break;
      }
      case proto::Goal::kConfiguration: {
        goal.kind = Goal::Kind::kConfiguration;
        goal.configuration =
            Configurations(g.configuration().robot(), site.Nested("configuration"), "robot");
        break;
      }
      case proto::Goal::kFrames:
        goal.kind = Goal::Kind::kFrames;
        goal.frames = Targets(g.frames(), site.Nested("frames"), "frames goal");
        break;
      default:
        break;
    }
    for (int i = 0; i < g.guide_size(); ++i)
      goal.guide.push_back(Targets(g.guide(i), site.Nested("guide", i), "guide stage"));
    return goal;
  }

  std::vector<FrameTarget> Targets(const proto::FramesGoal& frames, const Site& fs,
                                   const std::string& what) const {
    if (frames.target_size() == 0) throw fs.Error(what + " lists no target");
    std::vector<FrameTarget> targets;
    for (int i = 0; i < frames.target_size(); ++i) {
      const proto::FrameTarget& t = frames.target(i);
      const Site ts = fs.Nested("target", i);
      FrameTarget out;
      const auto r = system_->FindRobot(t.robot());
      if (!r) throw ts.Error("robot", -1, "unknown robot '" + t.robot() + "'");
      out.robot = *r;
      const auto b = system_->robot(*r).FindBody(t.body());
      if (!b)
        throw ts.Error("body", -1, "unknown body '" + t.body() + "' of robot '" + t.robot() + "'");
      out.body = *b;
      out.p_BQ = ToVector(t.point());
      if (!t.has_position()) throw ts.Error("position", -1, "target position is missing");
      out.p_WQ_target = ToVector(t.position());
      if (t.has_rpy()) out.R_WB_target = RotationFromRpy(ToVector(t.rpy()));
      if (t.has_quaternion()) out.R_WB_target = ToRotation(t.quaternion(), ts, "quaternion");
      if (!(t.position_tolerance() > 0.0)) throw ts.Error("position_tolerance", -1, "must be > 0");
      if (!(t.orientation_tolerance() > 0.0))
        throw ts.Error("orientation_tolerance", -1, "must be > 0");
      out.position_tolerance = t.position_tolerance();
      out.orientation_tolerance = t.orientation_tolerance();
      out.from_start = t.from_start();
      targets.push_back(out);
    }
    return targets;
  }

  PlannerOptions Options() const {
    const proto::PlannerOptions& p = msg_.planner();
    const Site site = root_.Nested("planner");
    auto positive = [&](const char* field, double v) {
      if (!(v > 0.0) || !std::isfinite(v))
        throw site.Error(field, -1, "must be a positive number, got " + Num(v));
      return v;
    };
    PlannerOptions o;
    o.epsilon = positive("epsilon", p.epsilon());
    o.delta = positive("delta", p.delta());
    o.rotation_scale = positive("rotation_scale", p.rotation_scale());
    o.time_limit_s = positive("time_limit_s", p.time_limit_s());
    if (o.time_limit_s > kMaxTimeLimitS) {
      throw site.Error("time_limit_s", -1,
                       "must be at most " + Num(kMaxTimeLimitS) + " s, got " + Num(o.time_limit_s));
    }
    if (p.max_expansions() <= 0) throw site.Error("max_expansions", -1, "must be > 0");
    o.max_expansions = p.max_expansions();
    o.discrete_grid_step = positive("discrete_grid_step", p.discrete_grid_step());
    o.discrete_cost_increment = positive("discrete_cost_increment", p.discrete_cost_increment());
    if (p.posture_stall_iterations() < 0)
      throw site.Error("posture_stall_iterations", -1,
                       "must be >= 0, got " + std::to_string(p.posture_stall_iterations()));
    o.posture_stall_iterations = p.posture_stall_iterations();
    if (p.posture_max_iterations() <= 0)
      throw site.Error("posture_max_iterations", -1,
                       "must be > 0, got " + std::to_string(p.posture_max_iterations()));
    o.posture_max_iterations = p.posture_max_iterations();
    o.posture_lbfgs_system = p.posture_lbfgs_system() == proto::LBFGS_EXTENDED
                                 ? LbfgsSystem::kExtended
                                 : LbfgsSystem::kLowRankUpdate;
    o.posture_hessian = p.posture_hessian() == proto::HESSIAN_DIFFERENCES
                            ? HessianSource::kDifferences
                            : HessianSource::kLimitedMemory;
    if (!(p.support_margin() >= 0.0 && p.support_margin() <= 0.5))
      throw site.Error("support_margin", -1,
                       "must lie in [0, 0.5], got " + Num(p.support_margin()));
    o.support_margin = p.support_margin();
    if (!(p.friction_margin() >= 0.0 && p.friction_margin() < 1.0))
      throw site.Error("friction_margin", -1,
                       "must lie in [0, 1), got " + Num(p.friction_margin()));
    o.friction_margin = p.friction_margin();
    const proto::CostWeights& w = p.weights();
    const Site ws = site.Nested("weights");
    auto non_negative = [&](const char* field, double v) {
      if (!(v >= 0.0) || !std::isfinite(v))
        throw ws.Error(field, -1, "must be >= 0, got " + Num(v));
      return v;
    };
    o.weights.joint = non_negative("joint", w.joint());
    o.weights.base_position = non_negative("base_position", w.base_position());
    o.weights.base_orientation = non_negative("base_orientation", w.base_orientation());
    o.weights.surface_position = non_negative("surface_position", w.surface_position());
    o.weights.surface_pull_limit = non_negative("surface_pull_limit", w.surface_pull_limit());
    o.weights.surface_pull_reach = non_negative("surface_pull_reach", w.surface_pull_reach());
    return o;
  }

  MotionOptions Motion() const {
    const proto::Motion& p = msg_.motion();
    const Site site = root_.Nested("motion");
    auto bounded = [&](const char* field, double v, double upper) {
      if (!(v > 0.0 && v <= upper))
        throw site.Error(field, -1, "must lie in (0, " + Num(upper) + "], got " + Num(v));
      return v;
    };
    MotionOptions o;
    o.clearance = bounded("clearance", p.clearance(), 1.0);
    o.max_joint_step = bounded("max_joint_step", p.max_joint_step(), 1.0);
    o.max_body_step = bounded("max_body_step", p.max_body_step(), 1.0);
    if (p.max_samples() < 2 || p.max_samples() > 100000)
      throw site.Error("max_samples", -1,
                       "must lie in [2, 100000], got " + std::to_string(p.max_samples()));
    o.max_samples = p.max_samples();
    o.joint_speed = bounded("joint_speed", p.joint_speed(), 1e3);
    o.base_speed = bounded("base_speed", p.base_speed(), 1e3);
    o.base_turn = bounded("base_turn", p.base_turn(), 1e3);
    if (!(p.swing_rise() >= 0.0 && p.swing_rise() <= 2.0))
      throw site.Error("swing_rise", -1, "must lie in [0, 2], got " + Num(p.swing_rise()));
    o.swing_rise = p.swing_rise();
    return o;
  }

  const proto::Scenario& msg_;
  Site root_;
  const ScenarioReaders& readers_;
  std::vector<RobotModel> robots_;
  std::vector<bool> self_contact_;
  std::vector<bool> no_geometry_;     // parallel to robots_: no_collision_geometry said
  std::vector<RobotSource> sources_;  // parallel to robots_
  std::vector<Surface> surfaces_;
  const RobotSystem* system_ = nullptr;
  std::vector<std::string> notes_;
};

}  // namespace

LoadedScenario LoadScenarioText(const std::string& text, const std::string& source,
                                const UrdfReader& read_urdf) {
  ScenarioReaders readers;
  readers.read_urdf = read_urdf;
  return LoadScenarioText(text, source, readers);
}

LoadedScenario LoadScenarioText(const std::string& text, const std::string& source,
                                const ScenarioReaders& readers) {
  proto::Scenario msg;
  Tree tree;
  ParseTextInput(text, source, &msg, &tree);
  const Site root(&source, &tree, proto::Scenario::descriptor(), "",
                  pb::TextFormat::ParseLocation(0, 0));
  if (msg.robot_size() == 0) throw root.Error("robot", -1, "the scenario lists no robot");
  Builder builder(msg, root, readers);
  return builder.Build(source);
}

LoadedScenario LoadScenarioFile(const std::string& path, ScenarioSources* sources) {
  const std::string text = ReadInputFile(path, kMaxTextFileBytes, "scenario");
  const std::string dir = Dirname(path);
  if (sources) {
    sources->text = text;
    sources->urdfs.clear();
    sources->mesh_hulls.clear();
  }
  auto in_dir = [&](const std::string& p) { return !p.empty() && p[0] == '/' ? p : dir + "/" + p; };
  ScenarioReaders readers;
  readers.read_urdf = [&](const std::string& urdf) {
    std::string urdf_text = ReadInputFile(in_dir(urdf), kMaxTextFileBytes, "URDF");
    if (sources) sources->urdfs.emplace_back(urdf, urdf_text);
    return urdf_text;
  };
  // The scenario writes package folders relative to its own folder.
  auto search_on_disk = [&](PackageSearch search) {
    for (std::string& root : search.roots) root = in_dir(root);
    for (auto& package : search.packages) package.second = in_dir(package.second);
    return search;
  };
  readers.mesh_hulls = [&](const std::string& urdf, const MeshHullOptions& options) {
    MeshHullOptions on_disk = options;
    on_disk.search = search_on_disk(options.search);
    return DiskMeshHulls(in_dir(urdf), on_disk, sources ? &sources->mesh_hulls : nullptr);
  };
  readers.mesh_files = [&](const std::string& urdf, const std::string& filename,
                           const MeshHullOptions& options) -> std::string {
    try {
      std::string path =
          ResolveMeshPath(filename, in_dir(urdf), search_on_disk(options.search), urdf);
      if (char* real = ::realpath(path.c_str(), nullptr)) {
        path = real;
        std::free(real);
      }
      return path;
    } catch (const InputError&) {
      return "";  // a visual mesh that is not there: the viewer says so
    }
  };
  return LoadScenarioText(text, path, readers);
}

}  // namespace mcsp

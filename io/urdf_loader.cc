#include "io/urdf_loader.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <regex>
#include <sstream>

#include "core/error.h"
#include "core/input_file.h"
#include "io/mesh_hulls.h"
#include "io/xml_text.h"

namespace mcsp {
namespace {

// Collects what urdfdom reports through console_bridge instead of letting it reach stderr.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages.push_back(text);
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) ++errors;
  }
  std::vector<std::string> messages;
  int errors = 0;
};

// console_bridge's handler is process-global.
std::mutex& ParserMutex() {
  static std::mutex m;
  return m;
}

// 1-based line of the first element carrying name="...", or 0.
int LineOfNamedElement(const std::string& xml, const std::string& name) {
  for (const char q : {'"', '\''}) {
    const std::string needle = std::string("name=") + q + name + q;
    const size_t pos = xml.find(needle);
    if (pos != std::string::npos) {
      return 1 +
             static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<long>(pos), '\n'));
    }
  }
  return 0;
}

// "file:line: message" when the message names an element ("[name]") found in the text.
std::string Locate(const std::string& xml, const std::string& source, const std::string& msg) {
  // urdfdom brackets values as well as names ("mass [nan] is not a float; ... Link [arm]"):
  // the first bracketed word that names an element gives the line.
  static const std::regex bracket(R"(\[([^\]]+)\])");
  for (auto it = std::sregex_iterator(msg.begin(), msg.end(), bracket);
       it != std::sregex_iterator(); ++it) {
    const int line = LineOfNamedElement(xml, (*it)[1]);
    if (line > 0) return source + ":" + std::to_string(line) + ": " + msg;
  }
  return source + ": " + msg;
}

Isometry3 ToIsometry(const urdf::Pose& p) {
  const Eigen::Quaterniond q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  return MakeIsometry(q.normalized().toRotationMatrix(),
                      Vector3(p.position.x, p.position.y, p.position.z));
}

void FillInertial(const urdf::Link& link, Body* body) {
  if (!link.inertial) return;
  const urdf::Inertial& in = *link.inertial;
  body->mass = in.mass;
  const Isometry3 X = ToIsometry(in.origin);
  body->com = X.translation();
  Matrix3 I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  body->inertia = X.linear() * I * X.linear().transpose();
}

bool Finite(const urdf::Vector3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool Finite(const urdf::Pose& p) {
  return Finite(p.position) && std::isfinite(p.rotation.x) && std::isfinite(p.rotation.y) &&
         std::isfinite(p.rotation.z) && std::isfinite(p.rotation.w);
}

// What urdfdom accepts but would change the model behind the user's back, or let NaN into
// the kinematics: every number finite, masses and inertias physical, one parent per link.
// Messages are located only when there is one, so a sound file is checked in linear time.
void CheckUrdfNumbers(const urdf::ModelInterface& model, const std::string& xml,
                      const std::string& source) {
  auto where = [&](const char* kind, const std::string& name) {
    return Locate(xml, source, std::string(kind) + " [" + name + "]");
  };
  std::map<std::string, std::vector<std::string>> parents;  // child link -> joints
  for (const auto& [name, joint] : model.joints_) {
    if (!joint) continue;
    parents[joint->child_link_name].push_back(name);
    MCSP_THROW_UNLESS(Finite(joint->parent_to_joint_origin_transform),
                      where("joint", name) + ": <origin> must be finite numbers");
    MCSP_THROW_UNLESS(Finite(joint->axis),
                      where("joint", name) + ": <axis> must be finite numbers");
    if (joint->limits) {
      const urdf::JointLimits& l = *joint->limits;
      MCSP_THROW_UNLESS(std::isfinite(l.lower) && std::isfinite(l.upper) &&
                            std::isfinite(l.effort) && std::isfinite(l.velocity),
                        where("joint", name) +
                            ": <limit> lower, upper, effort and velocity must be finite numbers");
    }
  }
  for (const auto& [child, joints] : parents) {
    if (joints.size() < 2) continue;
    throw InputError(where("link", child) + ": link has " + std::to_string(joints.size()) +
                     " parent joints ('" + joints[0] + "' and '" + joints[1] +
                     "'); a URDF is a tree, so each link has at most one");
  }
  for (const auto& entry : model.links_) {
    // Named, not a structured binding: lambdas below capture it (C++17 forbids capturing those).
    const std::string& name = entry.first;
    const urdf::LinkSharedPtr& link = entry.second;
    if (!link) continue;
    if (link->inertial) {
      const urdf::Inertial& in = *link->inertial;
      auto at = [&] { return where("link", name) + ": <inertial>"; };
      MCSP_THROW_UNLESS(std::isfinite(in.mass) && in.mass >= 0.0,
                        at() + ": mass must be a finite number >= 0");
      MCSP_THROW_UNLESS(Finite(in.origin), at() + ": <origin> must be finite numbers");
      MCSP_THROW_UNLESS(std::isfinite(in.ixx) && std::isfinite(in.ixy) && std::isfinite(in.ixz) &&
                            std::isfinite(in.iyy) && std::isfinite(in.iyz) && std::isfinite(in.izz),
                        at() + ": <inertia> must be finite numbers");
      Matrix3 I;
      I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      const Vector3 e = Eigen::SelfAdjointEigenSolver<Matrix3>(I).eigenvalues();  // ascending
      // A rigid body's principal moments are >= 0 and obey the triangle inequality; the
      // tolerance lets through the rounding of exported files.
      const double tol = 1e-6 * std::max(e.cwiseAbs().maxCoeff(), 1e-9);
      if (e[0] < -tol || e[0] + e[1] < e[2] - tol) {
        std::ostringstream m;
        m << at() << ": <inertia> is no rigid body's (principal moments " << e[0] << ", " << e[1]
          << ", " << e[2]
          << (e[0] < -tol ? ": one is negative)" : ": two are less than the third)");
        throw InputError(m.str());
      }
    }
    for (const urdf::CollisionSharedPtr& c : link->collision_array) {
      if (!c) continue;
      MCSP_THROW_UNLESS(Finite(c->origin),
                        where("link", name) + ": <collision> <origin> must be finite numbers");
    }
  }
}

// 1-based line of the k-th <collision> of the link named `link` (0 if not found).
int LineOfCollision(const std::string& xml, const std::string& link, int k) {
  const int link_line = LineOfNamedElement(xml, link);
  if (link_line == 0) return 0;
  size_t pos = 0;
  for (int line = 1; line < link_line && pos != std::string::npos; ++line) {
    pos = xml.find('\n', pos);
    if (pos != std::string::npos) ++pos;
  }
  for (int i = 0; i <= k && pos != std::string::npos; ++i) {
    pos = xml.find("<collision", pos);
    if (pos != std::string::npos && i < k) ++pos;
  }
  if (pos == std::string::npos) return link_line;
  return 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<long>(pos), '\n'));
}

void FillGeometry(const urdf::Link& link, const std::string& xml, const std::string& source,
                  const UrdfOptions& options, Body* body) {
  int index = -1;
  for (const urdf::CollisionSharedPtr& c : link.collision_array) {
    ++index;
    if (!c || !c->geometry) continue;
    CollisionGeometry g;
    g.X_BG = ToIsometry(c->origin);
    g.name = c->name;
    switch (c->geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*c->geometry);
        g.shape = CollisionGeometry::Shape::kBox;
        g.size = Vector3(b.dim.x, b.dim.y, b.dim.z);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
        g.shape = CollisionGeometry::Shape::kCylinder;
        g.size = Vector3(cy.radius, cy.length, 0.0);
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& s = static_cast<const urdf::Sphere&>(*c->geometry);
        g.shape = CollisionGeometry::Shape::kSphere;
        g.size = Vector3(s.radius, 0.0, 0.0);
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(*c->geometry);
        MeshRequest request;
        request.urdf = source;
        request.filename = m.filename;
        request.scale = Vector3(m.scale.x, m.scale.y, m.scale.z);
        request.where = source + ":" + std::to_string(LineOfCollision(xml, link.name, index)) +
                        ": link '" + link.name + "'";
        MCSP_THROW_UNLESS(request.scale.allFinite() && request.scale.minCoeff() > 0.0,
                          request.where + ": <mesh scale> must be positive");
        MCSP_THROW_UNLESS(options.read_mesh != nullptr, request.where + ": mesh '" + m.filename +
                                                            "': this loader reads no mesh files");
        g.shape = CollisionGeometry::Shape::kConvex;
        g.hull = options.read_mesh(request);
        MCSP_THROW_UNLESS(g.hull != nullptr,
                          request.where + ": mesh '" + m.filename + "' gave no collision hull");
        CheckConvexHull(*g.hull, request.where + ": mesh '" + m.filename + "'");
        g.mesh = m.filename;
        break;
      }
      default:
        throw InputError(source + ": link '" + link.name + "': unknown collision geometry");
    }
    if (g.shape != CollisionGeometry::Shape::kConvex) {
      const int used = g.shape == CollisionGeometry::Shape::kBox        ? 3
                       : g.shape == CollisionGeometry::Shape::kCylinder ? 2
                                                                        : 1;
      MCSP_THROW_UNLESS(g.size.head(used).allFinite() && g.size.head(used).minCoeff() > 0.0,
                        source + ":" + std::to_string(LineOfCollision(xml, link.name, index)) +
                            ": link '" + link.name +
                            "': <collision> sizes must be finite numbers > 0");
    }
    body->geometries.push_back(g);
  }
}

}  // namespace

std::string ReadTextFile(const std::string& path) {
  return ReadInputFile(path, kMaxTextFileBytes, "text");
}

UrdfBodies ParseUrdf(const std::string& xml, const std::string& source,
                     const UrdfOptions& options) {
  CheckXmlText(xml, source);
  CheckNoPercentOutsideComments(xml, source);
  urdf::ModelInterfaceSharedPtr model;
  CapturingHandler handler;
  {
    std::lock_guard<std::mutex> lock(ParserMutex());
    console_bridge::useOutputHandler(&handler);
    model = urdf::parseURDF(xml);
    console_bridge::restorePreviousOutputHandler();
  }
  // urdfdom logs some errors and goes on without the element (a mass of "nan" leaves the link
  // massless, a collision with a bad size is dropped): a model it had to change is refused.
  if (!model || handler.errors > 0) {
    std::string msg = "malformed URDF";
    if (!handler.messages.empty()) msg = handler.messages.front();
    for (size_t i = 1; i < handler.messages.size(); ++i) msg += "; " + handler.messages[i];
    throw InputError(Locate(xml, source, msg));
  }
  urdf::LinkConstSharedPtr root = model->getRoot();
  MCSP_THROW_UNLESS(root != nullptr, source + ": URDF has no root link");
  CheckUrdfNumbers(*model, xml, source);

  UrdfBodies out;
  out.robot_name = model->getName();
  // A massless "world" root holding the base through a floating joint: the free flyer is the
  // robot kind's business, so start at the base.
  if (root->child_joints.size() == 1 && root->child_joints[0]->type == urdf::Joint::FLOATING &&
      (!root->inertial || root->inertial->mass == 0.0) && root->collision_array.empty()) {
    out.notes.push_back("root link '" + root->name + "' and floating joint '" +
                        root->child_joints[0]->name + "' dropped; the base is '" +
                        root->child_links[0]->name + "'");
    root = root->child_links[0];
  }

  // Depth-first, children in URDF order: parents always precede children.
  struct Item {
    urdf::LinkConstSharedPtr link;
    int parent;
  };
  std::vector<Item> stack{{root, -1}};
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    const urdf::Link& link = *item.link;
    Body body;
    body.name = link.name;
    body.parent = item.parent;
    FillInertial(link, &body);
    FillGeometry(link, xml, source, options, &body);
    auto note_mesh = [&](const urdf::GeometrySharedPtr& g) {
      if (!g || g->type != urdf::Geometry::MESH) return;
      const std::string& f = static_cast<const urdf::Mesh&>(*g).filename;
      if (std::find(out.mesh_filenames.begin(), out.mesh_filenames.end(), f) ==
          out.mesh_filenames.end())
        out.mesh_filenames.push_back(f);
    };
    for (const urdf::VisualSharedPtr& v : link.visual_array) note_mesh(v ? v->geometry : nullptr);
    for (const urdf::CollisionSharedPtr& c : link.collision_array)
      note_mesh(c ? c->geometry : nullptr);
    if (item.parent >= 0) {
      const urdf::Joint& j = *link.parent_joint;
      // Located only for an error: finding the line scans the file.
      auto where_text = [&] { return Locate(xml, source, "joint [" + j.name + "]"); };
      body.joint.name = j.name;
      body.joint.X_PJ = ToIsometry(j.parent_to_joint_origin_transform);
      body.joint.axis = Vector3(j.axis.x, j.axis.y, j.axis.z);
      switch (j.type) {
        case urdf::Joint::FIXED:
          body.joint.type = JointType::kFixed;
          break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::PRISMATIC: {
          body.joint.type =
              j.type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
          MCSP_THROW_UNLESS(j.limits != nullptr || j.type == urdf::Joint::CONTINUOUS,
                            where_text() + " has no <limit>");
          if (j.limits) {
            if (j.type != urdf::Joint::CONTINUOUS) {
              body.joint.limits.lower = j.limits->lower;
              body.joint.limits.upper = j.limits->upper;
              MCSP_THROW_UNLESS(j.limits->lower <= j.limits->upper,
                                where_text() + ": <limit> lower > upper");
            }
            body.joint.limits.velocity = j.limits->velocity;
            body.joint.limits.effort = j.limits->effort;
            MCSP_THROW_UNLESS(j.limits->effort > 0.0,
                              where_text() + ": <limit effort> must be > 0 (the torque bound)");
          }
          break;
        }
        default:
          throw InputError(where_text() +
                           ": floating and planar joints are not supported inside the "
                           "tree; the free flyer comes from the robot kind");
      }
    }
    const int index = static_cast<int>(out.bodies.size());
    out.bodies.push_back(std::move(body));
    for (auto it = link.child_links.rbegin(); it != link.child_links.rend(); ++it) {
      stack.push_back({*it, index});
    }
  }
  return out;
}

UrdfBodies ParseUrdfFile(const std::string& path) {
  UrdfOptions options;
  options.read_mesh = DiskMeshHulls(path, MeshHullOptions{}, nullptr);
  return ParseUrdf(ReadInputFile(path, kMaxTextFileBytes, "URDF"), path, options);
}

RobotModel LoadUrdfModel(const std::string& path, const std::string& name, RobotKind kind,
                         const Isometry3& X_WB) {
  UrdfBodies parsed = ParseUrdfFile(path);
  try {
    return RobotModel(name, kind, std::move(parsed.bodies), X_WB);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace mcsp

// mcsp-surfaces URDF: proposes contact surfaces from a URDF's collision geometry and prints them
// as scenario text ready to paste. For a robot: per end link (or each --link), the largest flat
// face of its shapes, preferring among faces of nearly the same area the outermost one (farthest
// out along its normal from the link's joint: a sole below the ankle, a flange at the end of an
// arm, not the face it is mounted by); the runners-up follow as comments. With --environment: every
// flat face that faces up where the URDF places it (ground, steps, tables). Exit status: 0 on
// success, 2 on bad input or a link with no flat face.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli/command.h"
#include "core/error.h"
#include "core/flat_faces.h"
#include "core/input_file.h"
#include "core/kinematics.h"
#include "io/mesh_hulls.h"
#include "io/urdf_loader.h"

namespace {

struct Options {
  std::string urdf;
  std::string robot;
  std::vector<std::string> links;
  bool environment = false;
  double up_angle_deg = 45.0;
  std::vector<std::string> package_paths;
  std::vector<std::pair<std::string, std::string>> packages;  // (NAME, folder)
};

// Faces smaller than this (m^2) are edges of a hull, not places to stand.
constexpr double kMinArea = 1e-4;
// Faces within this fraction of the largest area are taken as equally large.
constexpr double kSameArea = 0.1;

struct Candidate {
  int body = -1;
  mcsp::FlatFace face;  // body frame
  mcsp::Vector3 normal_W = mcsp::Vector3::UnitZ();
  std::string shape;         // the collision element's name or index, for the surface name
  double outwardness = 0.0;  // see Outwardness
};

std::string Fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", std::abs(v) < 5e-10 ? 0.0 : v);
  return buf;
}

mcsp::Vector3 RpyFromRotation(const mcsp::Matrix3& R) {
  // R = Rz(yaw) Ry(pitch) Rx(roll), the URDF convention RotationFromRpy inverts.
  const double pitch = std::asin(std::max(-1.0, std::min(1.0, -R(2, 0))));
  double roll, yaw;
  if (std::abs(R(2, 0)) < 1.0 - 1e-9) {
    roll = std::atan2(R(2, 1), R(2, 2));
    yaw = std::atan2(R(1, 0), R(0, 0));
  } else {
    roll = 0.0;
    yaw = std::atan2(-R(0, 1), R(1, 1));
  }
  return mcsp::Vector3(roll, pitch, yaw);
}

// The surface's frame: origin at the face centre, z into the body, x the in-plane direction
// nearest `forward` (body frame), so a sole's x runs along the foot.
std::string SurfaceText(const std::string& name, const std::string& robot, const std::string& body,
                        const mcsp::FlatFace& f, const mcsp::Vector3& forward,
                        const std::string& indent) {
  const mcsp::Vector3 z = -f.outward_normal;
  mcsp::Vector3 x = forward - forward.dot(z) * z;
  if (x.norm() < 1e-6) {
    const mcsp::Vector3 other =
        std::abs(z.x()) < 0.9 ? mcsp::Vector3::UnitX() : mcsp::Vector3::UnitY();
    x = other - other.dot(z) * z;
  }
  x.normalize();
  const mcsp::Vector3 y = z.cross(x);
  mcsp::Matrix3 R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  std::vector<Eigen::Vector2d> poly;
  for (const mcsp::Vector3& p : f.polygon)
    poly.emplace_back((p - f.centre).dot(x), (p - f.centre).dot(y));
  if (mcsp::PolygonArea(poly) < 0.0) std::reverse(poly.begin(), poly.end());
  const mcsp::Vector3 rpy = RpyFromRotation(R);
  std::string s = indent + "surface {\n";
  s += indent + "  name: \"" + name + "\"\n";
  s += indent + "  robot: \"" + robot + "\"\n";
  s += indent + "  body: \"" + body + "\"\n";
  s += indent + "  frame {\n";
  s += indent + "    position { x: " + Fmt(f.centre.x()) + " y: " + Fmt(f.centre.y()) +
       " z: " + Fmt(f.centre.z()) + " }\n";
  s += indent + "    rpy { x: " + Fmt(rpy.x()) + " y: " + Fmt(rpy.y()) + " z: " + Fmt(rpy.z()) +
       " }\n";
  s += indent + "  }\n";
  for (const Eigen::Vector2d& v : poly) {
    s += indent + "  vertex { x: " + Fmt(v.x()) + " y: " + Fmt(v.y()) + " }\n";
  }
  s += indent + "}\n";
  return s;
}

// Bodies of the same rigid group as `body` (linked by fixed joints).
int GroupRoot(const mcsp::RobotModel& m, int b) {
  while (m.body(b).parent >= 0 && m.body(b).joint.type == mcsp::JointType::kFixed)
    b = m.body(b).parent;
  return b;
}

// End links: rigid groups from which no moving joint leads on, that have geometry.
std::vector<int> EndGroups(const mcsp::RobotModel& m) {
  std::vector<bool> has_moving_child(static_cast<size_t>(m.num_bodies()), false);
  for (int b = 0; b < m.num_bodies(); ++b) {
    if (m.body(b).parent >= 0 && m.body(b).joint.type != mcsp::JointType::kFixed) {
      has_moving_child[static_cast<size_t>(GroupRoot(m, m.body(b).parent))] = true;
    }
  }
  std::vector<int> out;
  for (int b = 0; b < m.num_bodies(); ++b) {
    if (GroupRoot(m, b) == b && !has_moving_child[static_cast<size_t>(b)]) out.push_back(b);
  }
  return out;
}

// How far out the face lies along its normal from the origin of its rigid group's root (the
// joint that carries it).
double Outwardness(const mcsp::RobotModel& m, const Candidate& c) {
  const int root = GroupRoot(m, c.body);
  mcsp::Isometry3 X_RB = mcsp::Isometry3::Identity();
  for (int b = c.body; b != root; b = m.body(b).parent) X_RB = m.body(b).joint.X_PJ * X_RB;
  return (X_RB * c.face.centre).dot(X_RB.linear() * c.face.outward_normal);
}

// A surface name from a link name: letters, digits and '_' ("/wam7" -> "wam7").
std::string SurfaceName(const std::string& link, const std::string& suffix) {
  std::string out;
  for (char ch : link) {
    const bool ok = std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
    if (ok)
      out += ch;
    else if (!out.empty() && out.back() != '_')
      out += '_';
  }
  if (out.empty()) out = "link";
  return out + suffix;
}

std::vector<Candidate> GroupFaces(const mcsp::RobotModel& m, const mcsp::RobotData& data,
                                  int group) {
  std::vector<Candidate> out;
  for (int b = 0; b < m.num_bodies(); ++b) {
    if (GroupRoot(m, b) != group) continue;
    const mcsp::Body& body = m.body(b);
    for (size_t g = 0; g < body.geometries.size(); ++g) {
      for (const mcsp::FlatFace& f : mcsp::FlatFaces(body.geometries[g], {})) {
        if (f.area < kMinArea) continue;
        Candidate c;
        c.body = b;
        c.face = f;
        c.normal_W = data.X_WB[static_cast<size_t>(b)].linear() * f.outward_normal;
        c.shape = body.geometries[g].name.empty() ? std::to_string(g) : body.geometries[g].name;
        c.outwardness = Outwardness(m, c);
        out.push_back(c);
      }
    }
  }
  // The faces within kSameArea of the largest first, outermost first; then by area.
  double largest = 0.0;
  for (const Candidate& c : out) largest = std::max(largest, c.face.area);
  std::stable_sort(out.begin(), out.end(), [&](const Candidate& a, const Candidate& b) {
    const bool a_big = a.face.area >= (1.0 - kSameArea) * largest;
    const bool b_big = b.face.area >= (1.0 - kSameArea) * largest;
    if (a_big != b_big) return a_big;
    if (a_big && a.outwardness != b.outwardness) return a.outwardness > b.outwardness;
    return a.face.area > b.face.area;
  });
  return out;
}

std::string Describe(const Candidate& c) {
  double extent = 0.0;
  for (const mcsp::Vector3& p : c.face.polygon) {
    for (const mcsp::Vector3& q : c.face.polygon) extent = std::max(extent, (p - q).norm());
  }
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "%.4f m^2, %zu vertices, %.3f m across, outward normal at the neutral posture "
                "(%+.2f, %+.2f, %+.2f)",
                c.face.area, c.face.polygon.size(), extent, c.normal_W.x(), c.normal_W.y(),
                c.normal_W.z());
  return buf;
}

int Run(const Options& o) {
  mcsp::MeshHullOptions mesh;
  mesh.search.roots = o.package_paths;
  mesh.search.packages = o.packages;
  // The full hull, so a sole keeps its corners (what the planner keeps may be coarser).
  mesh.hull.max_vertices = mcsp::kMaxHullVertices;
  mcsp::UrdfOptions urdf_options;
  urdf_options.read_mesh = mcsp::DiskMeshHulls(o.urdf, mesh, nullptr);
  mcsp::UrdfBodies parsed = mcsp::ParseUrdf(
      mcsp::ReadInputFile(o.urdf, mcsp::kMaxTextFileBytes, "URDF"), o.urdf, urdf_options);
  const std::string robot = o.robot.empty() ? parsed.robot_name : o.robot;
  const mcsp::RobotModel m(
      robot, o.environment ? mcsp::RobotKind::kEnvironment : mcsp::RobotKind::kFixedBase,
      std::move(parsed.bodies));
  mcsp::RobotData data = m.MakeData();
  mcsp::ForwardKinematics(m, m.NeutralConfiguration(), &data);

  if (o.environment) {
    const double cos_up = std::cos(o.up_angle_deg * M_PI / 180.0);
    int found = 0;
    for (int b = 0; b < m.num_bodies(); ++b) {
      for (const Candidate& c : GroupFaces(m, data, b)) {
        if (c.body != b || c.normal_W.z() < cos_up) continue;
        std::printf("# %s/%s [%s]: %s\n", robot.c_str(), m.body(b).name.c_str(), c.shape.c_str(),
                    Describe(c).c_str());
        const mcsp::Vector3 forward =
            data.X_WB[static_cast<size_t>(b)].linear().transpose() * mcsp::Vector3::UnitX();
        std::printf("%s", SurfaceText(SurfaceName(m.body(b).name, "_" + c.shape), robot,
                                      m.body(b).name, c.face, forward, "")
                              .c_str());
        ++found;
      }
    }
    if (found == 0) {
      std::fprintf(stderr, "mcsp-surfaces: %s: no face faces up within %g degrees\n",
                   o.urdf.c_str(), o.up_angle_deg);
      return 2;
    }
    return 0;
  }

  std::vector<int> groups;
  for (const std::string& link : o.links) {
    const auto b = m.FindBody(link);
    if (!b) throw mcsp::InputError(o.urdf + ": no link '" + link + "'");
    groups.push_back(GroupRoot(m, *b));
  }
  if (o.links.empty()) groups = EndGroups(m);
  int missing = 0;
  for (int g : groups) {
    const std::vector<Candidate> faces = GroupFaces(m, data, g);
    if (faces.empty()) {
      if (!o.links.empty()) {
        std::fprintf(stderr,
                     "mcsp-surfaces: %s: link '%s' has no flat face of at least %g m^2 in its "
                     "collision geometry (nor in links fixed to it)\n",
                     o.urdf.c_str(), m.body(g).name.c_str(), kMinArea);
        ++missing;
      }
      continue;
    }
    const Candidate& best = faces.front();
    const std::string& body = m.body(best.body).name;
    std::printf("# %s/%s [%s]: %s\n", robot.c_str(), body.c_str(), best.shape.c_str(),
                Describe(best).c_str());
    std::printf("%s", SurfaceText(SurfaceName(body, "_contact"), robot, body, best.face,
                                  mcsp::Vector3::UnitX(), "")
                          .c_str());
    for (size_t k = 1; k < faces.size() && k < 3; ++k) {
      const Candidate& c = faces[k];
      const std::string& cb = m.body(c.body).name;
      std::printf("# runner-up %zu, %s [%s]: %s\n", k, cb.c_str(), c.shape.c_str(),
                  Describe(c).c_str());
      std::printf("%s", SurfaceText(SurfaceName(cb, "_contact_" + std::to_string(k)), robot, cb,
                                    c.face, mcsp::Vector3::UnitX(), "# ")
                            .c_str());
    }
  }
  return missing == 0 ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  mcsp::cli::Command cmd(
      "mcsp-surfaces",
      "mcsp-surfaces URDF [--robot NAME] [--link LINK]... [--environment]\n"
      "                     [--package-path DIR]... [--package NAME=DIR]... [--up-angle DEG]",
      "  Proposes contact surfaces from the URDF's collision shapes (boxes, cylinders, mesh\n"
      "  hulls) as scenario text. Robot: the largest flat face of each end link (or of each\n"
      "  --link), runners-up as comments. --environment: every face that faces up within\n"
      "  --up-angle degrees.");
  CLI::App& app = cmd.app();
  app.add_option("URDF", o.urdf, "the URDF file")->required()->type_name("");
  app.add_option("--robot", o.robot, "the robot's name in the text (default: the URDF's name)")
      ->type_name("NAME");
  // Repeated, each adds one: these are lists, not a value the last one replaces.
  app.add_option("--link", o.links, "propose a surface on this link (repeat for more)")
      ->type_name("LINK")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_flag("--environment", o.environment, "every face that faces up (ground, steps, tables)");
  app.add_option("--package-path", o.package_paths,
                 "a folder holding package:// packages (repeat for more)")
      ->type_name("DIR")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  std::vector<std::string> packages;
  app.add_option("--package", packages,
                 "the folder of package NAME, as the scenario's meshes block\n"
                 "(repeat for more)")
      ->type_name("NAME=DIR")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  mcsp::cli::AddReal(app, "--up-angle", &o.up_angle_deg, {0.0, 90.0, false, true, "degrees"},
                     "with --environment: how far from up a face may turn (default 45)")
      ->type_name("DEG");
  app.footer("  Exit 0 on success, 2 on bad input or a link with no flat face.");
  if (const std::optional<int> exit = cmd.Parse(argc, argv)) return *exit;
  for (const std::string& v : packages) {
    const size_t eq = v.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == v.size())
      return cmd.Refuse("--package wants NAME=DIR, got '" + v + "'");
    o.packages.emplace_back(v.substr(0, eq), v.substr(eq + 1));
  }
  if (o.environment && !o.links.empty())
    return cmd.Refuse("--link is for robots, not with --environment");
  try {
    return Run(o);
  } catch (const mcsp::InputError& e) {
    std::fprintf(stderr, "mcsp-surfaces: %s\n", e.what());
    return 2;
  }
}

#include "core/robot_system.h"

#include <algorithm>
#include <set>

#include "core/configuration.h"
#include "core/error.h"
#include "core/kinematics.h"

namespace mcsp {

RobotSystem::RobotSystem(std::vector<RobotModel> robots, std::vector<Surface> surfaces)
    : robots_(std::move(robots)), surfaces_(std::move(surfaces)) {
  self_contact_.assign(robots_.size(), SelfContact::kExcluded);
  std::set<std::string> names;
  bool seen_non_env = false;
  for (const RobotModel& r : robots_) {
    MCSP_THROW_UNLESS(names.insert(r.name()).second, "robot name '" + r.name() + "' repeats");
    if (r.kind() == RobotKind::kEnvironment) {
      MCSP_THROW_UNLESS(!seen_non_env, "environment '" + r.name() +
                                           "' must be listed before every non-environment robot");
    } else {
      seen_non_env = true;
    }
  }
  std::stable_sort(surfaces_.begin(), surfaces_.end(),
                   [](const Surface& a, const Surface& b) { return a.robot < b.robot; });
  std::set<std::pair<int, std::string>> surface_names;
  for (const Surface& s : surfaces_) {
    MCSP_THROW_UNLESS(s.robot >= 0 && s.robot < num_robots(),
                      "surface '" + s.name + "' names no robot");
    const RobotModel& r = robot(s.robot);
    MCSP_THROW_UNLESS(s.body >= 0 && s.body < r.num_bodies(),
                      "surface '" + s.name + "' names no body of robot '" + r.name() + "'");
    MCSP_THROW_UNLESS(surface_names.insert({s.robot, s.name}).second,
                      "surface '" + r.name() + "/" + s.name + "' is defined twice");
    const PolygonCheck polygon = CheckConvexPolygon(s.polygon);
    MCSP_THROW_UNLESS(polygon.ok(),
                      "surface '" + r.name() + "/" + s.name + "': " + polygon.message);
    MCSP_THROW_UNLESS(s.friction >= 0.0,
                      "surface '" + r.name() + "/" + s.name + "': friction must be >= 0");
  }
}

void RobotSystem::SetCollisionRules(CollisionRules rules) {
  auto check_body = [&](const BodyRef& b) {
    MCSP_THROW_UNLESS(
        b.robot >= 0 && b.robot < num_robots(),
        "collision rule names robot " + std::to_string(b.robot) + ", which is not one");
    MCSP_THROW_UNLESS(b.body >= 0 && b.body < robot(b.robot).num_bodies(),
                      "collision rule names body " + std::to_string(b.body) + " of robot '" +
                          robot(b.robot).name() + "', which is not one");
  };
  for (const BodyPair& p : rules.ignore) {
    check_body(p.a);
    check_body(p.b);
  }
  for (const BodyPair& p : rules.check) {
    check_body(p.a);
    check_body(p.b);
    MCSP_THROW_UNLESS(!(p.a == p.b), "collision rule checks body '" +
                                         robot(p.a.robot).body(p.a.body).name + "' against itself");
    MCSP_THROW_UNLESS(robot(p.a.robot).kind() != RobotKind::kEnvironment ||
                          robot(p.b.robot).kind() != RobotKind::kEnvironment,
                      "collision rule checks two environment bodies, which never move");
  }
  collision_rules_ = std::move(rules);
}

std::optional<int> RobotSystem::FindRobot(const std::string& name) const {
  for (int r = 0; r < num_robots(); ++r) {
    if (robots_[static_cast<size_t>(r)].name() == name) return r;
  }
  return std::nullopt;
}

std::optional<int> RobotSystem::FindSurface(const std::string& qualified_name) const {
  const size_t slash = qualified_name.find('/');
  if (slash == std::string::npos) return std::nullopt;
  const auto r = FindRobot(qualified_name.substr(0, slash));
  if (!r) return std::nullopt;
  const std::string name = qualified_name.substr(slash + 1);
  for (int s = 0; s < num_surfaces(); ++s) {
    if (surfaces_[static_cast<size_t>(s)].robot == *r &&
        surfaces_[static_cast<size_t>(s)].name == name) {
      return s;
    }
  }
  return std::nullopt;
}

std::string RobotSystem::SurfaceName(int s) const {
  return robot(surface(s).robot).name() + "/" + surface(s).name;
}

std::string RobotSystem::PairName(const SurfacePair& p) const {
  return SurfaceName(p.s1) + " on " + SurfaceName(p.s2);
}

ContactPairCheck RobotSystem::CheckContactPair(int a, int b) const {
  const Surface& sa = surface(a);
  const Surface& sb = surface(b);
  if (a == b) return {ContactPairStatus::kSameSurface, "a surface cannot touch itself"};
  if (robot(sa.robot).kind() == RobotKind::kEnvironment &&
      robot(sb.robot).kind() == RobotKind::kEnvironment) {
    return {ContactPairStatus::kBothEnvironment, "both surfaces belong to the environment"};
  }
  if (sa.robot == sb.robot && sa.body == sb.body) {
    return {ContactPairStatus::kSameBody,
            "both surfaces are on body '" + robot(sa.robot).body(sa.body).name + "'"};
  }
  return {};
}

SurfacePair RobotSystem::MakePair(int a, int b, bool* swapped) const {
  const ContactPairCheck check = CheckContactPair(a, b);
  MCSP_THROW_UNLESS(check.possible(), SurfaceName(a) + " and " + SurfaceName(b) +
                                          " cannot form a contact: " + check.message);
  const int ra = surface(a).robot;
  const int rb = surface(b).robot;
  // Definition 1: r2 <= r1, and s2 < s1 within one robot.
  const bool a_first = ra > rb || (ra == rb && a > b);
  if (swapped) *swapped = !a_first;
  return a_first ? SurfacePair{ra, a, rb, b} : SurfacePair{rb, b, ra, a};
}

std::vector<SurfacePair> RobotSystem::CandidatePairs() const {
  auto accepts = [this](int s, int other) {
    const Surface& surf = surface(s);
    if (surf.contact_with.empty()) return true;
    const std::string name = SurfaceName(other);
    return std::any_of(surf.contact_with.begin(), surf.contact_with.end(),
                       [&](const std::string& pat) { return GlobMatch(pat, name); });
  };
  std::vector<SurfacePair> out;
  for (int a = 0; a < num_surfaces(); ++a) {
    for (int b = 0; b < a; ++b) {
      if (!CheckContactPair(a, b).possible()) continue;
      const int ra = surface(a).robot;
      if (ra == surface(b).robot && self_contact(ra) == SelfContact::kExcluded) continue;
      if (!accepts(a, b) || !accepts(b, a)) continue;
      out.push_back(MakePair(a, b));
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

void RobotSystem::SetSelfContact(int robot, SelfContact mode) {
  self_contact_.at(static_cast<size_t>(robot)) = mode;
}

int RobotSystem::total_nq() const {
  int n = 0;
  for (const RobotModel& r : robots_) n += r.nq();
  return n;
}

int RobotSystem::total_nv() const {
  int n = 0;
  for (const RobotModel& r : robots_) n += r.nv();
  return n;
}

SurfaceFrame RobotSystem::ComputeSurfaceFrameAt(int s, const SystemConfiguration& q) const {
  const Surface& surf = surface(s);
  const RobotModel& model = robot(surf.robot);
  MCSP_THROW_UNLESS(q.size() == robots_.size(), "system configuration has the wrong size");
  RobotData data = model.MakeData();
  ForwardKinematics(model, q[static_cast<size_t>(surf.robot)], &data);
  return ComputeSurfaceFrame(data.X_WB[static_cast<size_t>(surf.body)], surf);
}

}  // namespace mcsp

#include "solver/candidate_screen.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/contact_component.h"
#include "core/contact_patch.h"

namespace mcsp {
namespace {

// Length of the kinematic chain between two surfaces of one robot, through their deepest
// common body: a bound on how far apart the two can get.
double PathLength(const RobotSystem& system, int surface_a, int surface_b) {
  const Surface& a = system.surface(surface_a);
  const Surface& b = system.surface(surface_b);
  const RobotModel& m = system.robot(a.robot);
  std::vector<int> up_a;  // a's body and its ancestors, to the root
  for (int x = a.body; x >= 0; x = m.body(x).parent) up_a.push_back(x);
  int lca = 0;
  double len = a.X_BS.translation().norm() + b.X_BS.translation().norm();
  for (int x = b.body; x >= 0; x = m.body(x).parent) {
    if (std::find(up_a.begin(), up_a.end(), x) != up_a.end()) {
      lca = x;
      break;
    }
    len += m.body(x).joint.X_PJ.translation().norm();
  }
  for (int x : up_a) {
    if (x == lca) break;
    len += m.body(x).joint.X_PJ.translation().norm();
  }
  return len;
}

// Distance from a world point to a surface's polygon.
double DistanceToPolygon(const RobotSystem& system, int surface, const SystemConfiguration& q,
                         const Vector3& p_W) {
  const Surface& s = system.surface(surface);
  const SurfaceFrame f = system.ComputeSurfaceFrameAt(surface, q);
  const Vector3 d = p_W - f.o;
  const Eigen::Vector2d p(d.dot(f.x), d.dot(f.y));
  const double normal = std::abs(d.dot(f.z));
  double in_plane = 0.0;
  const auto margins = PolygonInclusionMargins(s.polygon, {p});
  bool inside = true;
  for (double m : margins) inside = inside && m >= 0.0;
  if (!inside) {
    in_plane = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < s.polygon.size(); ++i) {
      const Eigen::Vector2d a = s.polygon[i], b = s.polygon[(i + 1) % s.polygon.size()];
      const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      in_plane = std::min(in_plane, (p - (a + t * (b - a))).norm());
    }
  }
  return std::hypot(normal, in_plane);
}

// Every free-flying robot with mass must keep a force-bearing path to the environment or a
// fixed base: otherwise no posture can hold it, and no NLP is needed to say so.
bool Supported(const RobotSystem& sys, const Stance& forces) {
  for (const std::vector<int>& comp : ContactComponents(sys, forces)) {
    bool needs = false, anchored = false;
    for (int r : comp) {
      const RobotModel& m = sys.robot(r);
      if (HasFreeFlyer(m.kind()) && m.total_mass() > 0) needs = true;
      if (m.kind() == RobotKind::kFixedBase) anchored = true;
    }
    for (const Contact& c : forces.contacts()) {
      const bool in = std::find(comp.begin(), comp.end(), c.pair.r1) != comp.end();
      if (in && sys.robot(c.pair.r2).kind() == RobotKind::kEnvironment) anchored = true;
    }
    if (needs && !anchored) return false;
  }
  return true;
}

// A new contact whose surfaces are farther apart than their chains can bring them.
bool Reachable(const RobotSystem& sys, const SurfacePair& p, const SystemConfiguration& q) {
  double reach = 0.0;
  for (int s : {p.s1, p.s2}) {
    const RobotModel& m = sys.robot(sys.surface(s).robot);
    if (m.kind() == RobotKind::kRigidObject) return true;  // carried objects: no bound
    if (m.kind() == RobotKind::kFreeBase) reach += 2.0 * ChainLength(sys, s);
    if (m.kind() == RobotKind::kFixedBase) reach += ChainLength(sys, s);
  }
  const Vector3 o1 = sys.ComputeSurfaceFrameAt(p.s1, q).o;
  return DistanceToPolygon(sys, p.s2, q, o1) <= reach;
}

// Largest distance from a surface's origin to its polygon's vertices.
double PatchRadius(const Surface& s) {
  double r = 0.0;
  for (const Eigen::Vector2d& v : s.polygon) r = std::max(r, v.norm());
  return r;
}

// A new contact of a carried object with the environment. The object has no joints to reach
// with: it goes only where the contacts it keeps let it, and those keep their placements during
// the transition. Through a kept contact the object's new surface stays at a fixed distance
// from the partner surface (one rigid body, one fixed placement); a partner on the environment
// fixes the object, and one on a free-base robot stays within its chain of each environment
// contact that robot keeps. Partners on fixed-base robots or other objects give no bound here.
bool CarriedObjectReachable(const RobotSystem& sys, const SurfacePair& pair, const Stance& stance,
                            const SystemConfiguration& q) {
  SurfacePair p = pair;
  if (sys.robot(p.r1).kind() == RobotKind::kEnvironment) p = {p.r2, p.s2, p.r1, p.s1};
  if (sys.robot(p.r1).kind() != RobotKind::kRigidObject) return true;
  if (sys.robot(p.r2).kind() != RobotKind::kEnvironment) return true;
  const Vector3 o_new = sys.ComputeSurfaceFrameAt(p.s1, q).o;
  const double landing = PatchRadius(sys.surface(p.s1));  // origin to the touching region
  for (const Contact& c : stance.contacts()) {
    int held = -1, partner = -1;
    if (c.pair.r1 == p.r1) held = c.pair.s1, partner = c.pair.s2;
    if (c.pair.r2 == p.r1) held = c.pair.s2, partner = c.pair.s1;
    if (held < 0) continue;
    const int carrier = sys.surface(partner).robot;
    const RobotKind kind = sys.robot(carrier).kind();
    if (kind == RobotKind::kEnvironment) {
      // A planar contact with a fixed placement fixes the object: the new surface must already
      // lie on the new partner's plane, facing it (equations (1) and (4)). Patches of a sphere
      // follow other equations and are left to the NLP.
      if (sys.surface(held).sphere_radius > 0 || sys.surface(partner).sphere_radius > 0 ||
          sys.surface(p.s1).sphere_radius > 0)
        continue;
      const SurfaceFrame f1 = sys.ComputeSurfaceFrameAt(p.s1, q);
      const SurfaceFrame f2 = sys.ComputeSurfaceFrameAt(p.s2, q);
      constexpr double kTolerance = 1e-4;  // the warm start meets the kept contacts to this
      if (f1.z.dot(f2.z) > -1.0 + kTolerance || std::abs((f1.o - f2.o).dot(f2.z)) > kTolerance ||
          DistanceToPolygon(sys, p.s2, q, o_new) > landing + kTolerance)
        return false;
    } else if (kind == RobotKind::kFreeBase) {
      const Vector3 o_held = sys.ComputeSurfaceFrameAt(held, q).o;
      const Vector3 o_partner = sys.ComputeSurfaceFrameAt(partner, q).o;
      const double rigid = (o_new - o_held).norm() + (o_held - o_partner).norm();
      for (const Contact& a : stance.contacts()) {
        int anchor = -1;
        if (a.pair.r1 == carrier && sys.robot(a.pair.r2).kind() == RobotKind::kEnvironment)
          anchor = a.pair.s1;
        if (a.pair.r2 == carrier && sys.robot(a.pair.r1).kind() == RobotKind::kEnvironment)
          anchor = a.pair.s2;
        if (anchor < 0) continue;
        const Vector3 o_anchor = sys.ComputeSurfaceFrameAt(anchor, q).o;
        const double bound = PathLength(sys, anchor, partner) + rigid + landing;
        if (DistanceToPolygon(sys, p.s2, q, o_anchor) > bound) return false;
      }
    }
  }
  return true;
}

// A new contact of a robot with the environment, while the robot keeps other contacts with
// the environment: those stay where they are during the transition, so the new surface can
// get no farther from each of them than the chain between the two.
bool ReachableFromAnchors(const RobotSystem& sys, const SurfacePair& p, const Stance& stance,
                          const SystemConfiguration& q) {
  if (sys.robot(p.r2).kind() != RobotKind::kEnvironment) return true;
  if (sys.robot(p.r1).kind() == RobotKind::kRigidObject) return true;
  for (const Contact& c : stance.contacts()) {
    if (c.pair.r1 != p.r1 || sys.robot(c.pair.r2).kind() != RobotKind::kEnvironment) continue;
    const Vector3 anchor = sys.ComputeSurfaceFrameAt(c.pair.s1, q).o;
    if (DistanceToPolygon(sys, p.s2, q, anchor) > PathLength(sys, c.pair.s1, p.s1)) return false;
  }
  return true;
}

// A surface already in contact has its plane fixed by its partner: it can take a second
// contact only on a coplanar surface. Decided exactly when both partners are environment
// surfaces (fixed planes); otherwise the NLP decides.
bool PlanesAgree(const RobotSystem& sys, const SurfacePair& p, const Stance& stance,
                 const SystemConfiguration& q) {
  auto fixed = [&](int s) {
    return sys.robot(sys.surface(s).robot).kind() == RobotKind::kEnvironment;
  };
  // Two surfaces of one body keep their relative pose whatever the configuration.
  auto same_body = [&](int a, int b) {
    return sys.surface(a).robot == sys.surface(b).robot &&
           sys.surface(a).body == sys.surface(b).body;
  };
  for (const Contact& c : stance.contacts()) {
    for (const auto& [x, y] : {std::pair<int, int>{p.s1, p.s2}, std::pair<int, int>{p.s2, p.s1}}) {
      int z = -1;
      if (c.pair.s1 == x) z = c.pair.s2;
      if (c.pair.s2 == x) z = c.pair.s1;
      if (z < 0 || z == y) continue;
      if (!(fixed(z) && fixed(y)) && !same_body(z, y)) continue;
      // A plane touches a sphere at one point: one surface cannot rest on two patches of it.
      if (sys.surface(z).sphere_radius > 0 || sys.surface(y).sphere_radius > 0) return false;
      const SurfaceFrame fz = sys.ComputeSurfaceFrameAt(z, q);
      const SurfaceFrame fy = sys.ComputeSurfaceFrameAt(y, q);
      if (fz.z.dot(fy.z) < 1.0 - 1e-9 || std::abs((fy.o - fz.o).dot(fz.z)) > 1e-6) return false;
    }
  }
  return true;
}

}  // namespace

double ChainLength(const RobotSystem& system, int surface) {
  const Surface& s = system.surface(surface);
  const RobotModel& m = system.robot(s.robot);
  double len = s.X_BS.translation().norm();
  for (int b = s.body; b > 0; b = m.body(b).parent)
    len += m.body(b).joint.X_PJ.translation().norm();
  return len;
}

const char* ToString(ScreenReason reason) {
  switch (reason) {
    case ScreenReason::kWorthSolving:
      return "worth solving";
    case ScreenReason::kNoForcePath:
      return "no force path";
    case ScreenReason::kOutOfReach:
      return "out of reach";
    case ScreenReason::kNotCoplanar:
      return "not coplanar";
  }
  return "?";
}

ScreenVerdict ScreenQuery(const RobotSystem& system, const InverseStanceQuery& query) {
  if (query.type == QueryType::kType2) {
    if (!Supported(system, query.stance.Without(query.removed)))
      return {ScreenReason::kNoForcePath,
              "screened: without " + system.PairName(query.removed) +
                  " a free-flying body has no force path to the environment"};
  } else if (query.type == QueryType::kType3) {
    const SurfacePair& p = query.added;
    const SystemConfiguration& q = query.warm_start;
    if (!Reachable(system, p, q) || !ReachableFromAnchors(system, p, query.stance, q) ||
        !CarriedObjectReachable(system, p, query.stance, q))
      return {ScreenReason::kOutOfReach, "screened: " + system.PairName(p) + " is out of reach"};
    if (!PlanesAgree(system, p, query.stance, q))
      return {ScreenReason::kNotCoplanar, "screened: " + system.PairName(p) +
                                              " is not coplanar with a contact the surface keeps"};
  }
  return {};
}

std::optional<std::vector<int>> EnvironmentPartnersInReach(const RobotSystem& system,
                                                           const SurfaceIndex& index, int surface,
                                                           const Stance& stance,
                                                           const SystemConfiguration& q) {
  const int robot = system.surface(surface).robot;
  const RobotKind kind = system.robot(robot).kind();
  if (kind != RobotKind::kFreeBase && kind != RobotKind::kFixedBase) return std::nullopt;
  // Reachable: the distance between one surface's origin and the other's polygon is at most
  // the chains' reach. Which origin depends on the pair's order; from this surface's origin
  // to the partner's polygon or origin it is at most that reach plus this surface's radius.
  const Vector3 o = system.ComputeSurfaceFrameAt(surface, q).o;
  const double chain = ChainLength(system, surface);
  const double reach =
      (kind == RobotKind::kFreeBase ? 2.0 * chain : chain) + PatchRadius(system.surface(surface));
  // ReachableFromAnchors, for partners ordered after this robot (an environment robot listed
  // before it, Definition 1's order): each environment contact the robot keeps stays put, and
  // the new contact's polygon is within the chain between the two surfaces of its origin.
  struct Ball {
    Vector3 centre;
    double radius;
  };
  std::vector<Ball> anchors;
  for (const Contact& c : stance.contacts()) {
    if (c.pair.r1 != robot || system.robot(c.pair.r2).kind() != RobotKind::kEnvironment) continue;
    anchors.push_back(
        {system.ComputeSurfaceFrameAt(c.pair.s1, q).o, PathLength(system, c.pair.s1, surface)});
  }
  std::vector<int> out;
  for (int e : index.Near(o, reach)) {
    const Aabb& box = index.Bounds(e);
    bool keep = true;
    if (system.surface(e).robot < robot) {
      for (const Ball& b : anchors) keep = keep && !(box.Distance(b.centre) > b.radius);
    }
    if (keep) out.push_back(e);
  }
  return out;
}

bool ReachLookup::MayReach(const SurfacePair& p) {
  const bool env1 = system_.robot(p.r1).kind() == RobotKind::kEnvironment;
  const bool env2 = system_.robot(p.r2).kind() == RobotKind::kEnvironment;
  if (env1 == env2) return true;
  const int own = env1 ? p.s2 : p.s1;
  const int partner = env1 ? p.s1 : p.s2;
  auto it = partners_.find(own);
  if (it == partners_.end())
    it =
        partners_.emplace(own, EnvironmentPartnersInReach(system_, index_, own, stance_, q_)).first;
  if (!it->second) return true;
  return std::binary_search(it->second->begin(), it->second->end(), partner);
}

}  // namespace mcsp

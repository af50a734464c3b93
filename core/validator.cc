#include "core/validator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/contact_equations.h"
#include "core/error.h"

namespace mcsp {
namespace {

void Fail(ValidationReport* r, const std::string& what, double value, double tol) {
  std::ostringstream s;
  s << what << ": " << value << " (tolerance " << tol << ")";
  r->failures.push_back(s.str());
  r->ok = false;
}

bool Checked(const ValidationInput& in, int robot) {
  return in.robots.empty() ||
         std::find(in.robots.begin(), in.robots.end(), robot) != in.robots.end();
}

}  // namespace

void CheckStanceIndices(const RobotSystem& system, const Stance& stance) {
  const int num_surfaces = static_cast<int>(system.surfaces().size());
  for (const Contact& c : stance.contacts()) {
    const SurfacePair& p = c.pair;
    MCSP_THROW_UNLESS(p.s1 >= 0 && p.s1 < num_surfaces && p.s2 >= 0 && p.s2 < num_surfaces,
                      "a contact names a surface index out of range");
    MCSP_THROW_UNLESS(system.surface(p.s1).robot == p.r1 && system.surface(p.s2).robot == p.r2,
                      "a contact names a surface of another robot");
  }
}

std::vector<Eigen::VectorXd> ContactGeneralizedForces(
    const RobotSystem& system, const SystemConfiguration& q, const Stance& forces,
    const std::vector<ContactForce>& contact_forces) {
  MCSP_THROW_UNLESS(contact_forces.size() == forces.size(),
                    "one ContactForce per force-bearing contact is needed");
  CheckStanceIndices(system, forces);
  std::vector<RobotData> data;
  std::vector<Eigen::VectorXd> tau;
  for (int r = 0; r < system.num_robots(); ++r) {
    const RobotModel& m = system.robot(r);
    data.push_back(m.MakeData());
    ForwardKinematics(m, q[static_cast<size_t>(r)], &data.back());
    tau.push_back(m.nv() > 0 && m.total_mass() > 0 ? GravityGeneralizedForces(m, data.back())
                                                   : Eigen::VectorXd::Zero(m.nv()));
  }
  auto apply = [&](int s, const Vector3& p_B, const Wrench& w) {
    const Surface& surf = system.surface(s);
    const RobotModel& m = system.robot(surf.robot);
    if (m.nv() == 0) return;
    Eigen::VectorXd jtw = Eigen::VectorXd::Zero(m.nv());
    AddWrenchGeneralizedForces(m, data[static_cast<size_t>(surf.robot)], surf.body, p_B, w, &jtw);
    tau[static_cast<size_t>(surf.robot)] -= jtw;
  };
  for (size_t k = 0; k < forces.size(); ++k) {
    const Contact& c = forces.contacts()[k];
    const ContactForce& f = contact_forces[k];
    const ContactPatch patch = MakeContactPatch(system, c);
    if (patch.type == ContactType::kBilateral) {
      apply(patch.bearer, patch.origin_bearer, f.wrench);
      apply(patch.other, patch.origin_other, -f.wrench);
      continue;
    }
    MCSP_THROW_UNLESS(
        f.vertex_forces.size() == patch.p_bearer.size(),
        "contact " + system.PairName(c.pair) + ": one force per polygon vertex needed");
    for (size_t v = 0; v < f.vertex_forces.size(); ++v) {
      Wrench w;
      w << f.vertex_forces[v], Vector3::Zero();
      apply(patch.bearer, patch.p_bearer[v], w);
      apply(patch.other, patch.p_other[v], -w);
    }
  }
  return tau;
}

ValidationReport Validate(const RobotSystem& system, const ValidationInput& in,
                          const ValidationTolerances& tol) {
  MCSP_THROW_UNLESS(in.geometry && in.forces && in.contact_forces && in.q,
                    "validator input is incomplete");
  MCSP_THROW_UNLESS(in.contact_forces->size() == in.forces->size(),
                    "one ContactForce per force-bearing contact is needed");
  CheckStanceIndices(system, *in.geometry);
  CheckStanceIndices(system, *in.forces);
  const SystemConfiguration& q = *in.q;
  MCSP_THROW_UNLESS(static_cast<int>(q.size()) == system.num_robots(),
                    "configuration has the wrong number of robots");
  ValidationReport rep;
  // A step with NaN or infinity anywhere fails before any check: every check below is a
  // comparison, which NaN passes, and kinematics and collision distances of it are meaningless.
  for (int r = 0; r < system.num_robots(); ++r) {
    const Eigen::VectorXd& qr = q[static_cast<size_t>(r)];
    if (qr.size() != system.robot(r).nq()) {
      throw InputError("configuration of robot " + system.robot(r).name() + " has " +
                       std::to_string(qr.size()) + " values, not " +
                       std::to_string(system.robot(r).nq()));
    }
    if (!qr.allFinite()) {
      rep.ok = false;
      rep.failures.push_back("robot " + system.robot(r).name() +
                             ": configuration is not finite numbers");
    }
  }
  for (const Stance* s : {in.geometry, in.forces}) {
    for (const Contact& c : s->contacts()) {
      const Placement& p = c.placement;
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta)) {
        rep.ok = false;
        rep.failures.push_back("contact " + system.PairName(c.pair) +
                               ": placement is not finite numbers");
      }
    }
  }
  for (size_t k = 0; k < in.contact_forces->size(); ++k) {
    const ContactForce& f = (*in.contact_forces)[k];
    bool finite = f.wrench.allFinite();
    for (const Vector3& v : f.vertex_forces) finite = finite && v.allFinite();
    if (!finite) {
      rep.ok = false;
      rep.failures.push_back("contact " + system.PairName(in.forces->contacts()[k].pair) +
                             ": forces are not finite numbers");
    }
  }
  if (!rep.ok) return rep;
  std::vector<RobotData> data;
  for (int r = 0; r < system.num_robots(); ++r) {
    data.push_back(system.robot(r).MakeData());
    ForwardKinematics(system.robot(r), q[static_cast<size_t>(r)], &data.back());
  }
  auto frame = [&](int s) {
    const Surface& surf = system.surface(s);
    return ComputeSurfaceFrame(
        data[static_cast<size_t>(surf.robot)].X_WB[static_cast<size_t>(surf.body)], surf);
  };

  // Geometry: contact equations (1)-(4) and polygon inclusion.
  for (const Contact& c : in.geometry->contacts()) {
    if (!Checked(in, c.pair.r1) && !Checked(in, c.pair.r2)) continue;
    const double res =
        ContactResidualOf(system, c,
                          data[static_cast<size_t>(c.pair.r1)]
                              .X_WB[static_cast<size_t>(system.surface(c.pair.s1).body)],
                          data[static_cast<size_t>(c.pair.r2)]
                              .X_WB[static_cast<size_t>(system.surface(c.pair.s2).body)])
            .norm();
    rep.max_contact_residual = std::max(rep.max_contact_residual, res);
    if (res > tol.contact)
      Fail(&rep, "contact " + system.PairName(c.pair) + " residual", res, tol.contact);
    const ContactPatch patch = MakeContactPatch(system, c);
    const auto on_other = ComputeBearerVerticesOnOther(system, c.pair, c.placement);
    for (double m : PolygonInclusionMargins(system.surface(patch.other).polygon, on_other.points)) {
      rep.max_inclusion_violation = std::max(rep.max_inclusion_violation, -m);
      if (-m > tol.inclusion) {
        Fail(&rep, "contact " + system.PairName(c.pair) + " polygon outside by", -m, tol.inclusion);
        break;
      }
    }
  }

  const std::vector<Eigen::VectorXd> tau =
      ContactGeneralizedForces(system, q, *in.forces, *in.contact_forces);
  // Coulomb: every vertex force pushes into the bearer (along its inward z) within the cone.
  for (size_t k = 0; k < in.forces->size(); ++k) {
    const Contact& c = in.forces->contacts()[k];
    const ContactForce& f = (*in.contact_forces)[k];
    const ContactPatch patch = MakeContactPatch(system, c);
    if (patch.type == ContactType::kBilateral) continue;
    const SurfaceFrame fb = frame(patch.bearer);
    for (size_t v = 0; v < f.vertex_forces.size(); ++v) {
      const Vector3& fv = f.vertex_forces[v];
      const double fn = fv.dot(fb.z);
      const double ft = (fv - fn * fb.z).norm();
      const double viol = std::max(-fn, ft - patch.friction * fn);
      rep.max_friction_violation = std::max(rep.max_friction_violation, viol);
      if (viol > tol.friction) {
        Fail(&rep,
             "contact " + system.PairName(c.pair) + " vertex " + std::to_string(v) +
                 " outside the friction cone by",
             viol, tol.friction);
      }
    }
  }

  for (int r = 0; r < system.num_robots(); ++r) {
    if (!Checked(in, r)) continue;
    const RobotModel& m = system.robot(r);
    const Eigen::VectorXd& t = tau[static_cast<size_t>(r)];
    if (HasFreeFlyer(m.kind())) {
      const double res = t.head<6>().lpNorm<Eigen::Infinity>();
      rep.max_equilibrium_residual = std::max(rep.max_equilibrium_residual, res);
      if (res > tol.equilibrium)
        Fail(&rep, "robot " + m.name() + " equilibrium residual", res, tol.equilibrium);
    }
    for (int b : m.moving_joint_bodies()) {
      const Joint& j = m.body(b).joint;
      const double qj = q[static_cast<size_t>(r)][j.q_index];
      const double lim = std::max(j.limits.lower - qj, qj - j.limits.upper);
      rep.max_joint_limit_violation = std::max(rep.max_joint_limit_violation, lim);
      if (lim > tol.joint_limit)
        Fail(&rep, "joint " + m.name() + "/" + j.name + " beyond its limit by", lim,
             tol.joint_limit);
      const double over = std::abs(t[j.v_index]) - j.limits.effort;
      rep.max_torque_violation = std::max(rep.max_torque_violation, over);
      if (over > tol.torque)
        Fail(&rep, "joint " + m.name() + "/" + j.name + " torque over its limit by", over,
             tol.torque);
    }
  }

  rep.min_distance = std::numeric_limits<double>::infinity();
  if (in.collisions) {
    const Stance& exempt = in.collision_exempt ? *in.collision_exempt : *in.geometry;
    const CollisionCheck check = in.collisions->Check(q, exempt, in.robots);
    rep.min_distance = check.min_distance;
    if (rep.min_distance == -std::numeric_limits<double>::infinity()) {
      rep.ok = false;
      rep.failures.push_back("collision " + check.pair + ": the shapes intersect");
    } else if (!(rep.min_distance >= in.collision_margin - tol.collision)) {  // NaN fails too
      Fail(&rep, "collision " + check.pair + ": distance", rep.min_distance,
           in.collision_margin - tol.collision);
    }
    rep.collision_pairs = check.pairs;
    // "Collision-free" must not be said of a robot whose geometry was checked against nothing.
    for (int r = 0; r < system.num_robots(); ++r) {
      if (!in.robots.empty() && std::find(in.robots.begin(), in.robots.end(), r) == in.robots.end())
        continue;
      const RobotModel& m = system.robot(r);
      if (m.kind() == RobotKind::kEnvironment) continue;
      bool has_geometry = false;
      for (const Body& b : m.bodies()) has_geometry = has_geometry || !b.geometries.empty();
      const int checked = r < static_cast<int>(check.pairs_per_robot.size())
                              ? check.pairs_per_robot[static_cast<size_t>(r)]
                              : 0;
      if (has_geometry && checked == 0) {
        rep.ok = false;
        rep.failures.push_back("robot " + m.name() +
                               " has collision geometry but no pair of it was checked");
      }
    }
  }
  return rep;
}

void MergeWorst(const ValidationReport& r, ValidationReport* worst) {
  worst->max_contact_residual = std::max(worst->max_contact_residual, r.max_contact_residual);
  worst->max_inclusion_violation =
      std::max(worst->max_inclusion_violation, r.max_inclusion_violation);
  worst->max_equilibrium_residual =
      std::max(worst->max_equilibrium_residual, r.max_equilibrium_residual);
  worst->max_friction_violation = std::max(worst->max_friction_violation, r.max_friction_violation);
  worst->max_joint_limit_violation =
      std::max(worst->max_joint_limit_violation, r.max_joint_limit_violation);
  worst->max_torque_violation = std::max(worst->max_torque_violation, r.max_torque_violation);
  worst->min_distance = std::min(worst->min_distance, r.min_distance);
}

}  // namespace mcsp

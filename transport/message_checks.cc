#include "transport/message_checks.h"

#include "core/contact_patch.h"

namespace mcsp::transport {
namespace {

std::string CheckPair(const RobotSystem& system, const SurfacePair& p, const std::string& field) {
  const int nr = system.num_robots();
  const int ns = static_cast<int>(system.surfaces().size());
  if (p.r1 < 0 || p.r1 >= nr || p.r2 < 0 || p.r2 >= nr) return field + ": robot index out of range";
  if (p.s1 < 0 || p.s1 >= ns || p.s2 < 0 || p.s2 >= ns)
    return field + ": surface index out of range";
  if (system.surfaces()[static_cast<size_t>(p.s1)].robot != p.r1 ||
      system.surfaces()[static_cast<size_t>(p.s2)].robot != p.r2)
    return field + ": surface does not belong to the robot named";
  return {};
}

std::string CheckStance(const RobotSystem& system, const Stance& s, const std::string& field) {
  for (const Contact& c : s.contacts()) {
    const std::string e = CheckPair(system, c.pair, field);
    if (!e.empty()) return e;
  }
  return {};
}

std::string CheckConfiguration(const RobotSystem& system, const SystemConfiguration& q,
                               const std::string& field) {
  if (static_cast<int>(q.size()) != system.num_robots())
    return field + ": " + std::to_string(q.size()) + " robots, the system has " +
           std::to_string(system.num_robots());
  for (int r = 0; r < system.num_robots(); ++r) {
    if (q[static_cast<size_t>(r)].size() != system.robot(r).nq())
      return field + ": robot " + system.robot(r).name() + " has " +
             std::to_string(q[static_cast<size_t>(r)].size()) + " coordinates, wants " +
             std::to_string(system.robot(r).nq());
  }
  return {};
}

}  // namespace

std::string CheckQueryShape(const RobotSystem& system, const InverseStanceQuery& query) {
  std::string e = CheckStance(system, query.stance, "stance");
  if (e.empty() && query.type == QueryType::kType2) e = CheckPair(system, query.removed, "removed");
  if (e.empty() && query.type == QueryType::kType3) e = CheckPair(system, query.added, "added");
  for (const SurfacePair& p : query.persistent)
    if (e.empty()) e = CheckPair(system, p, "persistent");
  if (!e.empty()) return e;
  if (query.component.empty()) return "component: empty";
  for (int r : query.component)
    if (r < 0 || r >= system.num_robots()) return "component: robot index out of range";
  e = CheckConfiguration(system, query.warm_start, "warm_start");
  if (e.empty() && !query.goal.empty()) e = CheckConfiguration(system, query.goal, "goal");
  return e;
}

std::string CheckResultShape(const RobotSystem& system, const InverseStanceQuery& query,
                             const InverseStanceResult& result) {
  if (!result.solved()) return {};  // a failure carries nothing the search uses
  std::string e = CheckConfiguration(system, result.q, "q");
  if (e.empty()) e = CheckStance(system, result.geometry, "geometry");
  if (e.empty()) e = CheckStance(system, result.force_stance, "force_stance");
  if (!e.empty()) return e;
  if (result.forces.size() != result.force_stance.size())
    return "forces: " + std::to_string(result.forces.size()) + " for " +
           std::to_string(result.force_stance.size()) + " force-bearing contacts";
  for (size_t k = 0; k < result.forces.size(); ++k) {
    // The validator and the plan writer index a contact's forces by its bearer's vertices.
    const ContactPatch patch = MakeContactPatch(system, result.force_stance.contacts()[k]);
    const size_t vertices = result.forces[k].vertex_forces.size();
    if (patch.type != ContactType::kBilateral && vertices != patch.p_bearer.size())
      return "forces: " + std::to_string(vertices) + " vertex forces for contact " +
             system.PairName(result.force_stance.contacts()[k].pair) + ", which has " +
             std::to_string(patch.p_bearer.size()) + " vertices";
  }
  if (query.type == QueryType::kType3 && !result.geometry.Contains(query.added))
    return "geometry: the added contact is missing";
  return {};
}

}  // namespace mcsp::transport

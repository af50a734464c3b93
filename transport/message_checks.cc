#include "transport/message_checks.h"

#include <utility>

#include "core/contact_patch.h"

namespace mcsp::transport {
namespace {

ShapeCheck Defect(ShapeStatus status, std::string message) { return {status, std::move(message)}; }

ShapeCheck CheckPair(const RobotSystem& system, const SurfacePair& p, const std::string& field) {
  const int nr = system.num_robots();
  const int ns = static_cast<int>(system.surfaces().size());
  if (p.r1 < 0 || p.r1 >= nr || p.r2 < 0 || p.r2 >= nr)
    return Defect(ShapeStatus::kRobotIndex, field + ": robot index out of range");
  if (p.s1 < 0 || p.s1 >= ns || p.s2 < 0 || p.s2 >= ns)
    return Defect(ShapeStatus::kSurfaceIndex, field + ": surface index out of range");
  if (system.surfaces()[static_cast<size_t>(p.s1)].robot != p.r1 ||
      system.surfaces()[static_cast<size_t>(p.s2)].robot != p.r2)
    return Defect(ShapeStatus::kSurfaceOwner,
                  field + ": surface does not belong to the robot named");
  return {};
}

ShapeCheck CheckStance(const RobotSystem& system, const Stance& s, const std::string& field) {
  for (const Contact& c : s.contacts()) {
    ShapeCheck e = CheckPair(system, c.pair, field);
    if (!e.fits()) return e;
  }
  return {};
}

ShapeCheck CheckConfiguration(const RobotSystem& system, const SystemConfiguration& q,
                              const std::string& field) {
  if (static_cast<int>(q.size()) != system.num_robots())
    return Defect(ShapeStatus::kConfiguration, field + ": " + std::to_string(q.size()) +
                                                   " robots, the system has " +
                                                   std::to_string(system.num_robots()));
  for (int r = 0; r < system.num_robots(); ++r) {
    if (q[static_cast<size_t>(r)].size() != system.robot(r).nq())
      return Defect(ShapeStatus::kConfiguration,
                    field + ": robot " + system.robot(r).name() + " has " +
                        std::to_string(q[static_cast<size_t>(r)].size()) + " coordinates, wants " +
                        std::to_string(system.robot(r).nq()));
  }
  return {};
}

}  // namespace

const char* ToString(ShapeStatus s) {
  switch (s) {
    case ShapeStatus::kFits:
      return "fits";
    case ShapeStatus::kRobotIndex:
      return "robot index";
    case ShapeStatus::kSurfaceIndex:
      return "surface index";
    case ShapeStatus::kSurfaceOwner:
      return "surface owner";
    case ShapeStatus::kEmptyComponent:
      return "empty component";
    case ShapeStatus::kConfiguration:
      return "configuration size";
    case ShapeStatus::kForceCount:
      return "force count";
    case ShapeStatus::kVertexForceCount:
      return "vertex force count";
    case ShapeStatus::kMissingContact:
      return "missing contact";
  }
  return "?";
}

ShapeCheck CheckQueryShape(const RobotSystem& system, const InverseStanceQuery& query) {
  ShapeCheck e = CheckStance(system, query.stance, "stance");
  if (e.fits() && query.type == QueryType::kType2) e = CheckPair(system, query.removed, "removed");
  if (e.fits() && query.type == QueryType::kType3) e = CheckPair(system, query.added, "added");
  for (const SurfacePair& p : query.persistent)
    if (e.fits()) e = CheckPair(system, p, "persistent");
  if (e.fits() && query.clearance) e = CheckPair(system, query.clearance->pair, "clearance");
  for (const SurfaceTarget& t : query.surface_targets) {
    if (e.fits() && !(t.surface >= 0 && t.surface < system.num_surfaces()))
      e = Defect(ShapeStatus::kSurfaceIndex, "surface_targets: surface index out of range");
  }
  if (!e.fits()) return e;
  if (query.component.empty()) return Defect(ShapeStatus::kEmptyComponent, "component: empty");
  for (int r : query.component)
    if (r < 0 || r >= system.num_robots())
      return Defect(ShapeStatus::kRobotIndex, "component: robot index out of range");
  e = CheckConfiguration(system, query.warm_start, "warm_start");
  if (e.fits() && !query.goal.empty()) e = CheckConfiguration(system, query.goal, "goal");
  return e;
}

ShapeCheck CheckResultShape(const RobotSystem& system, const InverseStanceQuery& query,
                            const InverseStanceResult& result) {
  if (!result.solved()) return {};
  ShapeCheck e = CheckConfiguration(system, result.q, "q");
  if (e.fits()) e = CheckStance(system, result.geometry, "geometry");
  if (e.fits()) e = CheckStance(system, result.force_stance, "force_stance");
  if (!e.fits()) return e;
  if (result.forces.size() != result.force_stance.size())
    return Defect(ShapeStatus::kForceCount,
                  "forces: " + std::to_string(result.forces.size()) + " for " +
                      std::to_string(result.force_stance.size()) + " force-bearing contacts");
  for (size_t k = 0; k < result.forces.size(); ++k) {
    // The validator and the plan writer index a contact's forces by its bearer's vertices.
    const ContactPatch patch = MakeContactPatch(system, result.force_stance.contacts()[k]);
    const size_t vertices = result.forces[k].vertex_forces.size();
    if (patch.type != ContactType::kBilateral && vertices != patch.p_bearer.size())
      return Defect(ShapeStatus::kVertexForceCount,
                    "forces: " + std::to_string(vertices) + " vertex forces for contact " +
                        system.PairName(result.force_stance.contacts()[k].pair) + ", which has " +
                        std::to_string(patch.p_bearer.size()) + " vertices");
  }
  if (query.type == QueryType::kType3 && !result.geometry.Contains(query.added))
    return Defect(ShapeStatus::kMissingContact, "geometry: the added contact is missing");
  return {};
}

}  // namespace mcsp::transport

// mcsp-check SCENARIO: loads a scenario file with every check of meaning and prints a summary,
// the collision shapes and pairs among it.
// Exit status: 0 when the scenario is sound, 2 on bad input (the message names file:line:col).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "cli/command.h"
#include "coordinator/planning_goal.h"
#include "core/contact_equations.h"
#include "core/contact_patch.h"
#include "core/error.h"
#include "io/scenario_loader.h"
#include "solver/collision_model.h"
#include "solver/fcl_collision_checker.h"

namespace {

// Contact residual at the start guess above which mcsp-check warns (m, or rad for the normals).
constexpr double kLargeStartResidual = 0.05;

const char* GoalKindName(mcsp::Goal::Kind k) {
  switch (k) {
    case mcsp::Goal::Kind::kStance:
      return "stance";
    case mcsp::Goal::Kind::kConfiguration:
      return "configuration";
    case mcsp::Goal::Kind::kFrames:
      return "target frames";
  }
  return "?";
}

// Per robot, what collision checks will see: shapes by kind, bodies with none, and for every
// mesh how its hull was made and how far the hull may lie inside the mesh.
void PrintCollisionShapes(const mcsp::Scenario& sc, const mcsp::ScenarioSources& sources) {
  const mcsp::RobotSystem& sys = sc.system;
  using Shape = mcsp::CollisionGeometry::Shape;
  std::printf("collision shapes:\n");
  for (int r = 0; r < sys.num_robots(); ++r) {
    const mcsp::RobotModel& m = sys.robot(r);
    int counts[4] = {0, 0, 0, 0};
    size_t hull_vertices = 0;
    std::string bare;
    int num_bare = 0;
    for (const mcsp::Body& b : m.bodies()) {
      for (const mcsp::CollisionGeometry& g : b.geometries) {
        ++counts[static_cast<int>(g.shape)];
        if (g.shape == Shape::kConvex) hull_vertices += g.hull->vertices.size();
      }
      if (b.geometries.empty()) {
        bare += (num_bare++ == 0 ? "" : ", ") + b.name;
      }
    }
    std::printf("  %-14s %d boxes, %d cylinders, %d spheres, %d mesh hulls (%zu vertices)",
                m.name().c_str(), counts[0], counts[1], counts[2], counts[3], hull_vertices);
    if (num_bare > 0) std::printf("; %d bodies without geometry: %s", num_bare, bare.c_str());
    std::printf("\n");
  }
  // The pairs the solver and the validator check (before a stance exempts its contacts).
  const mcsp::CollisionModel model(sys);
  const std::vector<mcsp::CollisionPair> pairs = model.Pairs({});
  for (int r = 0; r < sys.num_robots(); ++r) {
    int self = 0;
    int others = 0;
    for (const mcsp::CollisionPair& p : pairs) {
      if (p.a.robot == r && p.b.robot == r) ++self;
      if ((p.a.robot == r) != (p.b.robot == r)) ++others;
    }
    std::printf("  %-14s checks %d self pairs and %d pairs with other robots\n",
                sys.robot(r).name().c_str(), self, others);
  }
  for (const mcsp::TouchingPair& t : model.TouchingPairs()) {
    const mcsp::RobotModel& m = sys.robot(t.pair.a.robot);
    std::printf("  not checked: %s/%s - %s (%s)\n", m.name().c_str(),
                m.body(t.pair.a.body).name.c_str(), m.body(t.pair.b.body).name.c_str(),
                t.reason == mcsp::TouchingReason::kAtNeutral
                    ? "they overlap at the neutral configuration"
                    : "they overlap in every sampled configuration");
  }
  auto body_name = [&](const mcsp::BodyRef& b) {
    return sys.robot(b.robot).name() + "/" + sys.robot(b.robot).body(b.body).name;
  };
  const mcsp::CollisionRules& rules = sys.collision_rules();
  for (const mcsp::BodyPair& p : rules.ignore) {
    std::printf("  not checked: %s - %s (the scenario's collision.ignore or SRDF)\n",
                body_name(p.a).c_str(), body_name(p.b).c_str());
  }
  for (const mcsp::BodyPair& p : rules.check) {
    std::printf("  checked on request: %s - %s (collision.check)\n", body_name(p.a).c_str(),
                body_name(p.b).c_str());
  }
  // What the start stance's contacts exempt: the shapes carrying the two surfaces.
  for (const mcsp::Contact& c : sc.start_stance.contacts()) {
    auto carrying = [&](int s) {
      const mcsp::Surface& surface = sys.surface(s);
      const mcsp::Body& body = sys.robot(surface.robot).body(surface.body);
      const mcsp::ContactShapes shapes = mcsp::ContactShapesOf(sys, s);
      auto names = [&](const std::vector<int>& list) {
        std::string out;
        for (int g : list) {
          const std::string& name = body.geometries[static_cast<size_t>(g)].name;
          out += (out.empty() ? "" : ", ") + (name.empty() ? "#" + std::to_string(g) : name);
        }
        return out;
      };
      std::string out = body.name;
      if (!shapes.carrying.empty()) out += " [" + names(shapes.carrying) + "]";
      if (!shapes.neighbours.empty()) out += " (with " + names(shapes.neighbours) + " at its edge)";
      return out;
    };
    std::printf("  contact %s exempts %s - %s and the links next to them\n",
                sys.PairName(c.pair).c_str(), carrying(c.pair.s1).c_str(),
                carrying(c.pair.s2).c_str());
  }
  for (const mcsp::MeshHullRecord& h : sources.mesh_hulls) {
    std::printf("  mesh %s (%s): %d triangles, hull %d vertices", h.filename.c_str(),
                h.path.c_str(), h.mesh_triangles, h.full_hull_vertices);
    if (static_cast<int>(h.hull->vertices.size()) < h.full_hull_vertices) {
      std::printf(", kept %zu, lies up to %.1f mm inside", h.hull->vertices.size(),
                  1e3 * h.max_deviation);
    }
    if (h.flat) std::printf(", flat: given a thickness");
    std::printf("\n");
  }
}

void PrintSummary(const mcsp::LoadedScenario& loaded, const mcsp::ScenarioSources& sources,
                  bool list_pairs) {
  const mcsp::Scenario& sc = loaded.scenario;
  const mcsp::RobotSystem& sys = sc.system;
  std::printf("scenario %s (%s)\n", sc.name.c_str(), sc.source_file.c_str());
  std::printf("robots: %d, dim C = %d (nq %d)\n", sys.num_robots(), sys.total_nv(), sys.total_nq());
  for (int r = 0; r < sys.num_robots(); ++r) {
    const mcsp::RobotModel& m = sys.robot(r);
    std::printf("  [%d] %-14s %-12s dof %2d (nq %2d)  bodies %2d  joints %2d  mass %.3f kg\n", r,
                m.name().c_str(), std::string(mcsp::ToString(m.kind())).c_str(), m.nv(), m.nq(),
                m.num_bodies(), m.num_joint_dofs(), m.total_mass());
  }
  PrintCollisionShapes(sc, sources);
  std::printf("surfaces: %d\n", sys.num_surfaces());
  for (int s = 0; s < sys.num_surfaces(); ++s) {
    const mcsp::Surface& surf = sys.surface(s);
    std::printf("  [%d] %-24s body %-14s %s mu %.2f, %zu vertices\n", s, sys.SurfaceName(s).c_str(),
                sys.robot(surf.robot).body(surf.body).name.c_str(),
                surf.type == mcsp::ContactType::kBilateral ? "bilateral " : "unilateral",
                surf.friction, surf.polygon.size());
  }
  const auto pairs = sys.CandidatePairs();
  std::printf("candidate surface pairs: %zu\n", pairs.size());
  if (list_pairs) {
    for (const auto& p : pairs) std::printf("  %s\n", sys.PairName(p).c_str());
  }
  std::printf("start stance: %zu contacts\n", sc.start_stance.size());
  for (const mcsp::Contact& c : sc.start_stance.contacts()) {
    const auto rec =
        mcsp::RecoverPlacement(sys.ComputeSurfaceFrameAt(c.pair.s1, sc.start_configuration),
                               sys.ComputeSurfaceFrameAt(c.pair.s2, sc.start_configuration));
    const auto body_pose = [&](int surface) {
      const mcsp::Surface& surf = sys.surface(surface);
      const mcsp::RobotModel& m = sys.robot(surf.robot);
      mcsp::RobotData d = m.MakeData();
      mcsp::ForwardKinematics(m, sc.start_configuration[static_cast<size_t>(surf.robot)], &d);
      return d.X_WB[static_cast<size_t>(surf.body)];
    };
    const auto res = mcsp::ContactResidualOf(sys, c, body_pose(c.pair.s1), body_pose(c.pair.s2));
    std::printf("  %-44s x %+.4f y %+.4f theta %+.4f  residual at start guess %.2e (gap %+.4f)\n",
                sys.PairName(c.pair).c_str(), c.placement.x, c.placement.y, c.placement.theta,
                res.norm(), rec.gap);
    // The start solve closes what the guess leaves open, but a large residual usually means a
    // wrong base height, a flipped surface normal or a model whose up axis is y.
    if (res.norm() > kLargeStartResidual) {
      std::printf(
          "  warning: %s is %.3f off at the start guess (gap %+.3f m); is the base "
          "height right, the surface's z pointing into its body, the model z-up?\n",
          sys.PairName(c.pair).c_str(), res.norm(), rec.gap);
    }
  }
  std::printf("persistent contacts: %zu\n", sc.persistent.size());
  std::printf("goal: %s\n", GoalKindName(sc.goal.kind));
  // The stance the search must reach (Remark 3 for a configuration goal): a goal whose derived
  // stance cannot hold the system in equilibrium is never reached, so show it.
  const auto print_target = [&](const mcsp::FrameTarget& t) {
    const mcsp::RobotModel& m = sys.robot(t.robot);
    std::printf("  %s/%s point (%+.3f %+.3f %+.3f) %s (%+.3f %+.3f %+.3f) within %.3f m",
                m.name().c_str(), m.body(t.body).name.c_str(), t.p_BQ.x(), t.p_BQ.y(), t.p_BQ.z(),
                t.from_start ? "moved from the start by" : "to", t.p_WQ_target.x(),
                t.p_WQ_target.y(), t.p_WQ_target.z(), t.position_tolerance);
    if (t.R_WB_target) std::printf(", oriented within %.3f rad", t.orientation_tolerance);
    std::printf("\n");
  };
  for (const mcsp::FrameTarget& t : sc.goal.frames) print_target(t);
  for (size_t k = 0; k < sc.goal.guide.size(); ++k) {
    std::printf("guide stage %zu:\n", k + 1);
    for (const mcsp::FrameTarget& t : sc.goal.guide[k]) print_target(t);
  }
  const mcsp::PlanningGoal goal(sc);
  if (goal.stance()) {
    std::printf("goal stance: %zu contacts\n", goal.stance()->size());
    for (const mcsp::Contact& c : goal.stance()->contacts()) {
      std::printf("  %-44s x %+.4f y %+.4f theta %+.4f\n", sys.PairName(c.pair).c_str(),
                  c.placement.x, c.placement.y, c.placement.theta);
    }
  }
  std::printf("planner: epsilon %.3f delta %.3f time limit %.0f s, max expansions %d\n",
              sc.options.epsilon, sc.options.delta, sc.options.time_limit_s,
              sc.options.max_expansions);
  const mcsp::PlannerOptions& o = sc.options;
  std::printf(
      "posture: support margin %.2f of each contact polygon's half width, friction "
      "cones of %.2f mu",
      o.support_margin, 1.0 - o.friction_margin);
  if (o.weights.surface_pull_reach > 0)
    std::printf(", new contacts pulled at most %.2f of their reach", o.weights.surface_pull_reach);
  if (o.weights.surface_pull_limit > 0)
    std::printf(", at most %.2f m", o.weights.surface_pull_limit);
  std::printf("\n");
  for (const std::string& n : loaded.notes) std::printf("note: %s\n", n.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  std::string path;
  bool list_pairs = false;
  mcsp::cli::Command cmd(
      "mcsp-check", "mcsp-check SCENARIO.pbtxt [--pairs]",
      "  Loads a scenario (robots, surfaces, start, goal, options), checks it and prints a\n"
      "  summary.");
  cmd.app().add_option("SCENARIO", path, "the scenario file (.pbtxt)")->required()->type_name("");
  cmd.app().add_flag("--pairs", list_pairs, "list every candidate surface pair");
  cmd.app().footer("  Exit 0 if sound, 2 on bad input (file:line:col: field: message).");
  if (const std::optional<int> exit = cmd.Parse(argc, argv)) return *exit;
  try {
    mcsp::ScenarioSources sources;
    const mcsp::LoadedScenario loaded = mcsp::LoadScenarioFile(path, &sources);
    PrintSummary(loaded, sources, list_pairs);
  } catch (const mcsp::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}

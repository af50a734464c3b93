// Options of the inverse stance solver. Every field has a default that works on the paper's
// scenarios; Ipopt's own options are set in one place, internal/ipopt_adapter.cc, from these.
#pragma once

#include "core/scenario.h"

namespace mcsp {

// Coulomb friction at each polygon vertex.
enum class FrictionCone {
  // The 4-sided pyramid |f.x| <= mu' f.z, |f.y| <= mu' f.z inscribed in the cone, mu' = mu / sqrt
  // 2:
  // linear in the force for a given frame, and conservative.
  kInscribedPyramid4,
  // The exact cone mu^2 (f.z)^2 >= (f.x)^2 + (f.y)^2, f.z >= 0.
  kQuadratic,
};

enum class CollisionAvoidance { kEnforced, kIgnored };

// Whether a query is first screened (solver/candidate_screen.h): on in the planner; off where
// the NLP itself is under test.
enum class Screening { kOn, kOff };

// The linear solver of Ipopt's KKT systems.
enum class KktSolver {
  // internal/kkt_ldlt.h (through Ipopt's MA27 interface) up to 500 KKT rows (kOwnKktRowLimit in
  // internal/ipopt_adapter.cc), MUMPS above.
  kAuto,
  kMumps,
};

struct SolverOptions {
  Screening screening = Screening::kOn;
  FrictionCone friction_cone = FrictionCone::kInscribedPyramid4;
  CollisionAvoidance collisions = CollisionAvoidance::kEnforced;
  double collision_margin = 0.005;     // m, required distance between bodies
  double collision_activation = 0.10;  // m: pairs closer than this at the warm start are
                                       // constrained; the rest are re-checked after the solve
  int active_set_rounds = 3;           // re-solves that add collision pairs found too close
  // Weight on |f / f_share|^2 (f_share: the component's weight divided among its contact
  // points): picks one force distribution among the many that balance the system, and keeps
  // the NLP strictly convex in the forces.
  double force_regularization = 1e-3;
  double bilateral_bound = 2000.0;  // N and N m per wrench component of a grasp
  // Each unilateral contact's centre of pressure stays this fraction of its polygon's half
  // width inside the polygon (support_margin_constraint.h); 0: anywhere in it (the paper). A
  // scenario's plan runs with its planner option (SolverOptionsFor; default 0.15 there).
  double support_margin = 0.0;
  // Vertex forces of unilateral contacts inside the friction cone of (1 - this) mu; 0: of mu
  // (the paper). A scenario's plan runs with its planner option.
  double friction_margin = 0.0;
  int max_iterations = 300;
  double tolerance = 1e-6;
  double acceptable_tolerance = 1e-2;             // see internal/ipopt_adapter.cc
  double acceptable_constraint_tolerance = 1e-6;  // m, rad and N: well inside the validator's
  double constraint_tolerance = 1e-7;
  // s of the solving thread's CPU time per Ipopt run, checked once per iteration: a loaded
  // machine gives the answers an idle one does (internal/ipopt_adapter.cc).
  double max_solve_time_s = 10.0;
  // An L-BFGS run can sit feasible for hundreds of iterations while its cost creeps down by
  // fractions of a percent: once a feasible point is known and the lowest feasible cost has not
  // dropped by stall_improvement (relative) within stall_iterations iterations, stop there and
  // return that point. stall_iterations = 0 runs to Ipopt's own convergence or max_iterations.
  // The scenario chooses (PlannerOptions::posture_stall_iterations): the postures differ a
  // little, and so does the search that follows from them.
  int stall_iterations = 0;
  double stall_improvement = 1e-3;
  LbfgsSystem lbfgs_system = LbfgsSystem::kLowRankUpdate;  // see core/scenario.h
  KktSolver kkt_solver = KktSolver::kAuto;
  HessianSource hessian = HessianSource::kLimitedMemory;  // see core/scenario.h
};

// The solver options a scenario's plan runs with: the defaults and what its planner options set.
inline SolverOptions SolverOptionsFor(const PlannerOptions& planner) {
  SolverOptions o;
  o.stall_iterations = planner.posture_stall_iterations;
  o.max_iterations = planner.posture_max_iterations;
  o.lbfgs_system = planner.posture_lbfgs_system;
  o.hessian = planner.posture_hessian;
  o.support_margin = planner.support_margin;
  o.friction_margin = planner.friction_margin;
  return o;
}

}  // namespace mcsp

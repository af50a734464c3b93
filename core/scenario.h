// Scenario: everything a planning problem needs, as plain data. Built by the scenario loader
// (io/) from a scenario file; consumed by the solver and the planner.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/robot_system.h"
#include "core/stance.h"

namespace mcsp {

// A point on a body that the goal asks to bring to a world position, optionally with the
// body's orientation.
struct FrameTarget {
  int robot = -1;
  int body = -1;
  Vector3 p_BQ = Vector3::Zero();
  Vector3 p_WQ_target = Vector3::Zero();
  std::optional<Matrix3> R_WB_target;
  double position_tolerance = 0.05;    // m
  double orientation_tolerance = 0.1;  // rad
  // p_WQ_target and R_WB_target are a displacement and a rotation (world frame) from where the
  // solved start posture holds the point and the body.
  bool from_start = false;
};

struct Goal {
  enum class Kind { kStance, kConfiguration, kFrames };
  Kind kind = Kind::kConfiguration;
  Stance stance;                      // kStance
  SystemConfiguration configuration;  // kConfiguration (Remark 3: sigma_goal = p_Sigma(q_goal))
  std::vector<FrameTarget> frames;    // kFrames
  // Waypoints passed in order before the goal, each a set of frame targets (any goal kind).
  std::vector<std::vector<FrameTarget>> guide;
  // kConfiguration: how near a surface pair must be at q_goal to be in the goal's stance (m).
  double contact_tolerance = 0.01;
};

// Weights of the paper's objective obj(q) = (q - q_goal)^T A (q - q_goal) + surface terms, and
// of the queue cost.
struct CostWeights {
  double joint = 1.0;              // A on joint angles, rad^-2
  double base_position = 0.0;      // A on free-flyer position, m^-2
  double base_orientation = 0.0;   // A on free-flyer orientation, rad^-2
  double surface_position = 10.0;  // B1 = B2, m^-2
  // m: the surface term's target at most this far from the warm start's surface; 0: no limit
  double surface_pull_limit = 0.0;
  // Free-flying robots with joints: the same limit as this share of the surface's distance
  // from the robot's root at the warm start; the smaller limit holds; 0: none.
  double surface_pull_reach = 0.33;
};

// How the posture solver's L-BFGS Hessian enters each Newton step's linear system. The low-rank
// update factors the system without the stored pairs and corrects each solve with one more
// solve per pair; extended factors one system with the pairs as extra rows. A sparse-solver call
// has a fixed cost, paid again by each small solve of the update: the extended system solved
// the humanoid scenarios' queries about twice as fast, the ball's 1.5x, the table's no faster;
// and the postures it rounds to differently led the ball's and the box's searches astray. So it
// is the scenario's choice.
enum class LbfgsSystem { kLowRankUpdate, kExtended };

// Where a posture solve's second derivatives come from: Ipopt's L-BFGS approximation, or forward
// differences of the analytic gradient (InverseStanceProblem::HessianValues), a Newton step at
// about one gradient evaluation per variable.
enum class HessianSource { kLimitedMemory, kDifferences };

// The longest time limit accepted anywhere (ten days): beyond any planning run, and far inside
// what a steady_clock deadline can hold (1e308 s overflowed it and ended a search at once).
inline constexpr double kMaxTimeLimitS = 864000.0;

struct PlannerOptions {
  double epsilon = 0.03;        // reject a stance closer than this to the tree (DISTANCE units)
  double delta = 0.05;          // goal reached when DISTANCE(sigma_goal, V) < delta
  double rotation_scale = 0.1;  // m per rad in DISTANCE
  double time_limit_s = 600.0;  // (0, kMaxTimeLimitS]
  int max_expansions = 100000;
  double discrete_grid_step = 0.15;      // m, Algorithm 1's E_finite
  double discrete_cost_increment = 0.5;  // added to a failed transition's cost
  CostWeights weights;
  int posture_stall_iterations = 0;  // see SolverOptions::stall_iterations; 0: off
  int posture_max_iterations = 300;  // SolverOptions::max_iterations
  LbfgsSystem posture_lbfgs_system = LbfgsSystem::kLowRankUpdate;  // SolverOptions::lbfgs_system
  HessianSource posture_hessian = HessianSource::kLimitedMemory;   // SolverOptions::hessian
  // Fraction of each unilateral contact polygon's half width its centre of pressure keeps
  // inside the polygon (SolverOptions::support_margin); 0: anywhere in it.
  double support_margin = 0.15;
  // Vertex forces inside the cone of (1 - friction_margin) mu (SolverOptions::friction_margin).
  double friction_margin = 0.0;
};

// Where a robot's model came from. The viewer draws robots from the URDF itself, so plan JSON
// carries the text and a plan file can be viewed without the scenario's folder.
struct RobotSource {
  std::string urdf;       // path as written in the scenario (relative to its folder)
  std::string urdf_text;  // the URDF text the model was built from
  // Every mesh file the URDF names (visual and collision), as (filename as the URDF writes
  // it, the file it was found at); empty where the scenario was loaded without files.
  std::vector<std::pair<std::string, std::string>> mesh_files;
};

// How the quasi-static motion between a plan's steps is sampled (issue 22,
// core/quasi_static_motion.h); the scenario's `motion { }` block.
struct MotionOptions {
  double clearance = 0.03;       // m a moving contact rises off its surface before it travels
  double max_joint_step = 0.05;  // rad (m for a prismatic joint) between consecutive samples
  double max_body_step = 0.02;   // m any body origin moves between consecutive samples
  // The transfer carries each moving contact surface along an arc that rises this share of its
  // length (at least the clearance) above the straight line between its ends: over the terrain
  // between the two places rather than through it.
  double swing_rise = 0.25;
  int max_samples = 400;   // per transition, the refinement's bound
  int max_bisections = 6;  // of one interval between two samples
  // Timing: each interval lasts as long as the slowest coordinate needs at these speeds (a
  // joint's URDF velocity limit when it has a finite, positive one).
  double joint_speed = 1.0;  // rad/s (m/s), joints without a velocity limit
  double base_speed = 0.2;   // m/s of a free-flyer's root
  double base_turn = 0.5;    // rad/s of a free-flyer's root
  // Where each projection is pulled: the interpolated posture, joints and free-flyer roots.
  CostWeights weights = DefaultMotionWeights();
  static CostWeights DefaultMotionWeights() {
    CostWeights w;
    w.joint = 1.0;
    w.base_position = 100.0;  // 1 cm of root weighs as 0.1 rad of joint
    w.base_orientation = 10.0;
    w.surface_position = 100.0;  // the moving surface along its arc: 1 cm as 0.1 rad
    w.surface_pull_reach = 0.0;
    return w;
  }
};

struct Scenario {
  std::string name;
  std::string source_file;  // the scenario file it came from
  RobotSystem system{{}, {}};
  // Indexed like system.robots(); empty for a scenario built in code without files.
  std::vector<RobotSource> robot_sources;
  Stance start_stance;
  SystemConfiguration start_configuration;  // a guess for the type 1 query
  std::vector<SurfacePair> persistent;      // contacts that must never be removed
  Goal goal;
  PlannerOptions options;
  MotionOptions motion;
};

}  // namespace mcsp

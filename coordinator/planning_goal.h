// What the search steers to. From the scenario's goal (a stance, a configuration, or target
// frames) it derives:
//   * sigma_goal, the goal stance (Remark 3: sigma_goal = p_Sigma(q_goal) for a configuration
//     goal: every candidate pair whose surfaces touch at q_goal);
//   * q_goal, the configuration the queries' objective pulls towards (for stance and frame
//     goals, the start configuration with each robot's root moved by the displacement its goal
//     asks for; a frame target's orientation turns its root too, and free-flying robots no
//     target names move by the targets' mean displacement);
//   * the queue cost f(q): for every free-flying robot or object, the distance of its root
//     to q_goal's plus rotation_scale times the angle between their orientations (m); for
//     frames goals, each target's distance (plus rotation_scale times its angle) plus the
//     distance of each following robot's root to q_goal's.
#pragma once

#include <optional>
#include <vector>

#include "core/scenario.h"

namespace mcsp {

class PlanningGoal {
 public:
  // Built from the scenario's start guess; StartFrom rebuilds it from the solved start posture,
  // which is where targets given from the start are measured from.
  explicit PlanningGoal(const Scenario& scenario);
  void StartFrom(const SystemConfiguration& start);

  const SystemConfiguration& configuration() const { return q_goal_; }
  // Empty for a frames goal (reached by frame tolerances instead).
  const std::optional<Stance>& stance() const { return stance_; }
  double Cost(const SystemConfiguration& q) const;
  // For frames goals: every target within its tolerances at q.
  bool FramesReached(const SystemConfiguration& q) const;
  // The frame targets in world terms (those given from the start resolved).
  const std::vector<FrameTarget>& frames() const { return frames_; }

 private:
  // Frames goals: free-flying robots no target names move by the targets' mean displacement.
  void FollowTargets(const SystemConfiguration& start);
  void Build(const SystemConfiguration& start);
  void CheckReachable() const;

  const Scenario& scenario_;
  SystemConfiguration q_goal_;
  std::optional<Stance> stance_;
  std::vector<FrameTarget> frames_;
  std::vector<bool> followers_;  // by robot: follows the frame targets
};

// p_Sigma(q): the candidate pairs whose surfaces are in contact at q (normals opposed, no gap,
// the bearer polygon inside the other), with their placements.
Stance StanceAt(const RobotSystem& system, const SystemConfiguration& q, double tolerance);

}  // namespace mcsp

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
//     frames goals, each target's distance (plus rotation_scale times its angle) plus, for
//     each following robot, how far its root's displacement from the start differs from the
//     targeted roots' mean displacement so far: followers count for staying with the targets,
//     not for getting ahead of them.
#pragma once

#include <optional>
#include <vector>

#include "core/scenario.h"

namespace mcsp {

class PlanningGoal {
 public:
  // Each guide stage not yet passed adds this to the queue cost (m): a stance further along the
  // guide always comes first.
  static constexpr double kStagePenalty = 100.0;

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

  // The guide (Goal::guide): a stance is at stage k when it has passed stages 0..k-1 in order;
  // stage num_stages() means the whole guide is behind it. Cost and configuration (what the
  // queries pull towards) lead to the stage's targets, then to the goal.
  int num_stages() const { return static_cast<int>(stages_.size()); }
  int Advance(const SystemConfiguration& q, int stage) const;
  double Cost(const SystemConfiguration& q, int stage) const;
  const SystemConfiguration& configuration(int stage) const;

 private:
  // Frame targets in world terms, the configuration they pull towards, and which free-flying
  // robots follow them (those no target names, moved by the targets' mean displacement).
  struct TargetSet {
    std::vector<FrameTarget> targets;
    SystemConfiguration q;
    SystemConfiguration start;  // where the displacements are measured from
    std::vector<int> leaders;   // free-flying robots a target names
    std::vector<bool> followers;
  };
  TargetSet Resolve(const std::vector<FrameTarget>& targets,
                    const SystemConfiguration& start) const;
  double TargetsCost(const TargetSet& set, const SystemConfiguration& q) const;
  bool TargetsReached(const TargetSet& set, const SystemConfiguration& q) const;
  void Build(const SystemConfiguration& start);
  void CheckReachable() const;
  std::string NearestPairs() const;

  const Scenario& scenario_;
  SystemConfiguration q_goal_;
  std::optional<Stance> stance_;
  TargetSet final_;                // frames goals
  std::vector<TargetSet> stages_;  // the guide
};

// p_Sigma(q): the candidate pairs whose surfaces are in contact at q (normals opposed, no gap,
// the bearer polygon inside the other), with their placements.
Stance StanceAt(const RobotSystem& system, const SystemConfiguration& q, double tolerance);

}  // namespace mcsp

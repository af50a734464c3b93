// Where a fixed-base robot's joints would put a point of one of its bodies on a world target:
// damped least squares from a start configuration, inside the joint limits. The search uses
// the answer as the configuration its queries pull towards (a reaching arm has no root to move
// towards a target, so without it the pull would be back to the start). It need not be feasible
// (no contacts, collisions or torques are looked at) and may stop short of an unreachable target.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "core/robot_model.h"

namespace mcsp {

struct ReachTarget {
  int body = -1;
  Vector3 p_BQ = Vector3::Zero();
  Vector3 p_WQ = Vector3::Zero();
  std::optional<Matrix3> R_WB;  // the body's orientation too, when given
  double rotation_scale = 0.1;  // m per rad when position and orientation errors are weighed
};

struct ReachOptions {
  int max_iterations = 200;
  double damping = 1e-2;    // of the least-squares step (m)
  double max_step = 0.2;    // rad per iteration and joint
  double tolerance = 1e-3;  // m: the target is met when the weighed error is below
  int restarts = 16;        // seeded starts within the joint limits, besides q0
};

// The joint configuration (root left where q0 has it) that brings the target closest: from q0,
// then from seeded starts while the target is not met; deterministic.
Eigen::VectorXd SolveReach(const RobotModel& model, const Eigen::VectorXd& q0,
                           const ReachTarget& target, const ReachOptions& options);

}  // namespace mcsp

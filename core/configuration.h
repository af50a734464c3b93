// Operations on one robot's configuration q and tangent vectors v (layout in robot_model.h).
#pragma once

#include <Eigen/Core>
#include <random>

#include "core/robot_model.h"

namespace mcsp {

// q moved by the tangent step v: joints add, the root position adds v[0:3], the root rotation
// becomes ExpSO3(v[3:6]) * R. The quaternion of the result is unit.
Eigen::VectorXd Integrate(const RobotModel& model, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& v);

// The nv x nq matrix M with v = M * dq for an infinitesimal change dq of the coordinates. The
// quaternion block accounts for normalisation (FK uses q's quaternion divided by its norm), so
// J_q = J_v * M is the exact Jacobian with respect to the raw coordinates of q.
Eigen::MatrixXd TangentMap(const RobotModel& model, const Eigen::VectorXd& q);

// Throws InputError unless q has size nq and a non-zero quaternion.
void CheckConfiguration(const RobotModel& model, const Eigen::VectorXd& q);

// Uniform joint values within limits (infinite limits are replaced by [-pi, pi]), a random unit
// quaternion, and a root position uniform in [-1, 1]^3. For tests and sampling.
Eigen::VectorXd RandomConfiguration(const RobotModel& model, std::mt19937* rng);

}  // namespace mcsp

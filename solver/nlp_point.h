// The variables of one inverse stance problem and the kinematics at the current point. Terms of
// the problem (constraint_term.h) read this shared state instead of recomputing kinematics.
//
// Variables x, in this order:
//   q of each free robot of the component (raw coordinates, quaternion included),
//   (x, y, theta) of the added contact (type 3 only),
//   forces of each force-bearing contact touching the component: 3 world components per
//   bearer polygon vertex (unilateral) or a 6-D wrench (force; moment about the bearer surface
//   origin) for a bilateral grasp.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/contact_patch.h"
#include "core/kinematics.h"
#include "core/robot_system.h"

namespace mcsp {

struct ForceBlock {
  int contact = -1;  // index into the force-bearing stance
  ContactPatch patch;
  int bearer_robot = -1;
  int other_robot = -1;
  int offset = -1;  // first variable
  int size = 0;
};

struct NlpLayout {
  int num_variables = 0;
  std::vector<int> q_offset;  // per system robot; -1 when the robot is fixed
  int placement_offset = -1;  // type 3 only
  std::vector<ForceBlock> forces;
  // Newtons per unit of a force variable: forces are scaled to O(1) for the solver (the
  // weight of the component shared among its contact points).
  double force_scale = 1.0;

  bool IsFree(int robot) const { return q_offset[static_cast<size_t>(robot)] >= 0; }
};

class NlpPoint {
 public:
  NlpPoint(const RobotSystem& system, const NlpLayout& layout, SystemConfiguration fixed);

  // Unpacks x and refreshes the kinematics of the free robots.
  void Update(const Eigen::Ref<const Eigen::VectorXd>& x);

  const RobotSystem& system() const { return system_; }
  const NlpLayout& layout() const { return layout_; }
  const Eigen::VectorXd& x() const { return x_; }
  const SystemConfiguration& q() const { return q_; }
  const RobotData& data(int robot) const { return data_[static_cast<size_t>(robot)]; }
  // v = M dq for the robot's raw coordinates (configuration.h).
  const Eigen::MatrixXd& tangent_map(int robot) const {
    return tangent_[static_cast<size_t>(robot)];
  }
  Placement placement() const;
  SurfaceFrame frame(int surface) const;
  // Point Jacobian (6 x nv) of a point fixed on a surface's body.
  void PointJacobianOn(int surface, const Vector3& p_B, Matrix6X* J) const;

 private:
  const RobotSystem& system_;
  const NlpLayout& layout_;
  SystemConfiguration q_;
  std::vector<RobotData> data_;
  std::vector<Eigen::MatrixXd> tangent_;
  Eigen::VectorXd x_;
};

}  // namespace mcsp

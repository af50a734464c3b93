// RobotModel: the immutable description of one robot of the system (a kinematic tree of bodies
// linked by joints), and RobotData, the per-evaluation buffers the kinematics functions fill.
// This is the Pinocchio-style model/data split: many threads or solves may share one model, each
// with its own data.
//
// Configuration layout (q, size nq) and tangent layout (v, size nv):
//   free base / rigid object: q = (p_WB [3], quaternion of R_WB as x, y, z, w [4], joints...),
//                             v = (linear [3], angular [3], joints...), both expressed in world
//                             axes: a tangent step (dp, dw) moves the root to p + dp and rotates
//                             every body of the robot by ExpSO3(dw) about the root origin.
//   fixed base:               q = v = (joints...); the root sits at the model's X_WB.
//   environment:              nq = nv = 0; bodies are fixed at X_WB times their joint chain.
// Joint variables appear in body order (parents before children). Fixed joints have none.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/collision_geometry.h"
#include "core/robot_kind.h"
#include "core/spatial.h"

namespace mcsp {

enum class JointType { kFixed, kRevolute, kPrismatic };

struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double velocity = std::numeric_limits<double>::infinity();
  double effort = std::numeric_limits<double>::infinity();  // torque or force bound
};

// The joint that links a body to its parent. Its frame coincides with the child body frame at
// q = 0 (the URDF convention), and the axis is expressed in that frame.
struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  Isometry3 X_PJ = Isometry3::Identity();  // joint frame in parent body frame, at q = 0
  Vector3 axis = Vector3::UnitZ();
  JointLimits limits;
  int q_index = -1;  // index into q (and, minus the free-flyer offset, into v); -1 if fixed
  int v_index = -1;
};

struct Body {
  std::string name;
  int parent = -1;  // body index; -1 for the root
  Joint joint;      // the joint to the parent; unused for the root
  double mass = 0.0;
  Vector3 com = Vector3::Zero();              // in body frame
  Matrix3 inertia = Matrix3::Zero();          // about the CoM, body axes
  std::vector<CollisionGeometry> geometries;  // in body frame
};

class RobotData;

class RobotModel {
 public:
  // Bodies must be listed parents first, body 0 is the root. Throws InputError on an
  // inconsistent tree or on moving joints for rigid objects and environments. X_WB is the
  // placement of the root for fixed bases and environments (ignored for free-flying kinds).
  RobotModel(std::string name, RobotKind kind, std::vector<Body> bodies,
             const Isometry3& X_WB = Isometry3::Identity());

  const std::string& name() const { return name_; }
  RobotKind kind() const { return kind_; }
  const Isometry3& base_placement() const { return X_WB_; }
  const std::vector<Body>& bodies() const { return bodies_; }
  const Body& body(int i) const { return bodies_.at(static_cast<size_t>(i)); }
  int num_bodies() const { return static_cast<int>(bodies_.size()); }
  int nq() const { return nq_; }
  int nv() const { return nv_; }
  // Number of joint variables (excludes the free flyer).
  int num_joint_dofs() const { return num_joint_dofs_; }
  // Offset of the first joint variable in q and in v.
  int joint_q_offset() const { return HasFreeFlyer(kind_) ? 7 : 0; }
  int joint_v_offset() const { return HasFreeFlyer(kind_) ? 6 : 0; }
  double total_mass() const { return total_mass_; }

  std::optional<int> FindBody(const std::string& name) const;
  // The body whose joint has this name (moving or fixed).
  std::optional<int> FindJoint(const std::string& name) const;
  // Body indices of the moving joints, in q order.
  const std::vector<int>& moving_joint_bodies() const { return moving_joint_bodies_; }

  // Adjacent bodies are never collision-checked together: bodies of one rigid group (linked by
  // fixed joints), and groups linked by moving joints through groups without collision
  // geometry only (parent and child, or across a zero-length wrist or hip link).
  bool AreAdjacent(int i, int j) const;

  // Neutral configuration: identity root at the origin, joints at 0 clamped into their limits.
  Eigen::VectorXd NeutralConfiguration() const;
  RobotData MakeData() const;

 private:
  std::string name_;
  RobotKind kind_;
  std::vector<Body> bodies_;
  Isometry3 X_WB_;
  int nq_ = 0;
  int nv_ = 0;
  int num_joint_dofs_ = 0;
  double total_mass_ = 0.0;
  std::vector<int> moving_joint_bodies_;
};

// Buffers filled by ForwardKinematics and read by the Jacobian functions. Created by
// RobotModel::MakeData; sized for that model only.
class RobotData {
 public:
  std::vector<Isometry3> X_WB;  // pose of every body in world
  // For every body with a moving joint: its axis and its origin in world (for Jacobians).
  std::vector<Vector3> joint_axis_W;
  std::vector<Vector3> joint_origin_W;
  int num_bodies = 0;
  int nv = 0;
};

}  // namespace mcsp

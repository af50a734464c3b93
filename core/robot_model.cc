#include "core/robot_model.h"

#include <algorithm>

#include "core/error.h"

namespace mcsp {

RobotModel::RobotModel(std::string name, RobotKind kind, std::vector<Body> bodies,
                       const Isometry3& X_WB)
    : name_(std::move(name)), kind_(kind), bodies_(std::move(bodies)), X_WB_(X_WB) {
  MCSP_THROW_UNLESS(!bodies_.empty(), "robot '" + name_ + "' has no bodies");
  MCSP_THROW_UNLESS(bodies_[0].parent == -1,
                    "robot '" + name_ + "': body 0 ('" + bodies_[0].name + "') must be the root");
  int q = joint_q_offset();
  int v = joint_v_offset();
  for (size_t i = 0; i < bodies_.size(); ++i) {
    Body& b = bodies_[i];
    total_mass_ += b.mass;
    MCSP_THROW_UNLESS(b.mass >= 0.0,
                      "robot '" + name_ + "': body '" + b.name + "' has a negative mass");
    if (i == 0) continue;
    MCSP_THROW_UNLESS(b.parent >= 0 && b.parent < static_cast<int>(i),
                      "robot '" + name_ + "': body '" + b.name +
                          "' must come after its parent (one root, no loops)");
    if (b.joint.type == JointType::kFixed) {
      b.joint.q_index = b.joint.v_index = -1;
      continue;
    }
    MCSP_THROW_UNLESS(kind_ == RobotKind::kFreeBase || kind_ == RobotKind::kFixedBase,
                      "robot '" + name_ + "' is a " + std::string(ToString(kind_)) +
                          " but joint '" + b.joint.name + "' moves; only fixed joints allowed");
    MCSP_THROW_UNLESS(b.joint.axis.norm() > 1e-12,
                      "robot '" + name_ + "': joint '" + b.joint.name + "' has a zero axis");
    b.joint.axis.normalize();
    MCSP_THROW_UNLESS(b.joint.limits.lower <= b.joint.limits.upper,
                      "robot '" + name_ + "': joint '" + b.joint.name + "' has lower > upper");
    b.joint.q_index = q++;
    b.joint.v_index = v++;
    moving_joint_bodies_.push_back(static_cast<int>(i));
  }
  nq_ = q;
  nv_ = v;
  num_joint_dofs_ = static_cast<int>(moving_joint_bodies_.size());
}

std::optional<int> RobotModel::FindBody(const std::string& name) const {
  for (int i = 0; i < num_bodies(); ++i) {
    if (bodies_[static_cast<size_t>(i)].name == name) return i;
  }
  return std::nullopt;
}

std::optional<int> RobotModel::FindJoint(const std::string& name) const {
  for (int i = 1; i < num_bodies(); ++i) {
    if (bodies_[static_cast<size_t>(i)].joint.name == name) return i;
  }
  return std::nullopt;
}

bool RobotModel::AreAdjacent(int i, int j) const {
  // Rigid group of a body: climb fixed joints up to the first body with a moving joint.
  auto group = [this](int b) {
    while (b > 0 && bodies_[static_cast<size_t>(b)].joint.type == JointType::kFixed) {
      b = bodies_[static_cast<size_t>(b)].parent;
    }
    return b;
  };
  auto parent_group = [&](int g) {
    return g > 0 ? group(bodies_[static_cast<size_t>(g)].parent) : -1;
  };
  auto has_geometry = [&](int g) {
    for (int b = 0; b < num_bodies(); ++b) {
      if (group(b) == g && !bodies_[static_cast<size_t>(b)].geometries.empty()) return true;
    }
    return false;
  };
  int gi = group(i);
  int gj = group(j);
  // Walk both groups up to their common ancestor; every group strictly between them must be
  // without geometry (a zero-length wrist or hip link between two joints).
  auto depth = [&](int g) {
    int d = 0;
    for (; g > 0; g = parent_group(g)) ++d;
    return d;
  };
  int di = depth(gi), dj = depth(gj);
  bool between_has_geometry = false;
  bool first_i = true, first_j = true;
  while (gi != gj) {
    if (di >= dj) {
      if (!first_i && has_geometry(gi)) between_has_geometry = true;
      first_i = false;
      gi = parent_group(gi);
      --di;
    } else {
      if (!first_j && has_geometry(gj)) between_has_geometry = true;
      first_j = false;
      gj = parent_group(gj);
      --dj;
    }
  }
  // The common ancestor lies between them unless it is one of the two.
  if (!first_i && !first_j && has_geometry(gi)) between_has_geometry = true;
  return !between_has_geometry;
}

Eigen::VectorXd RobotModel::NeutralConfiguration() const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nq_);
  if (HasFreeFlyer(kind_)) q[6] = 1.0;  // quaternion w
  for (int b : moving_joint_bodies_) {
    const Joint& j = bodies_[static_cast<size_t>(b)].joint;
    q[j.q_index] = std::clamp(0.0, j.limits.lower, j.limits.upper);
  }
  return q;
}

RobotData RobotModel::MakeData() const {
  RobotData d;
  d.num_bodies = num_bodies();
  d.nv = nv_;
  d.X_WB.assign(bodies_.size(), Isometry3::Identity());
  d.joint_axis_W.assign(bodies_.size(), Vector3::Zero());
  d.joint_origin_W.assign(bodies_.size(), Vector3::Zero());
  return d;
}

}  // namespace mcsp

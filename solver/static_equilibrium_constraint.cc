#include "solver/static_equilibrium_constraint.h"

#include <algorithm>
#include <cmath>

namespace mcsp {

StaticEquilibriumConstraint::StaticEquilibriumConstraint(const RobotSystem& system,
                                                         const NlpLayout& layout, int robot,
                                                         const std::vector<int>& bounded_joints)
    : system_(system), layout_(layout), robot_(robot) {
  const RobotModel& m = system.robot(robot);
  if (HasFreeFlyer(m.kind())) {
    for (int i = 0; i < 6; ++i) {
      row_index_.push_back(i);
      lower_.push_back(0.0);
      upper_.push_back(0.0);
    }
  }
  for (int b : m.moving_joint_bodies()) {
    const Joint& j = m.body(b).joint;
    if (!std::isfinite(j.limits.effort)) continue;
    if (std::find(bounded_joints.begin(), bounded_joints.end(), j.v_index) ==
        bounded_joints.end()) {
      continue;
    }
    row_index_.push_back(j.v_index);
    lower_.push_back(-j.limits.effort);
    upper_.push_back(j.limits.effort);
  }
  AppendRobotColumns(layout, system, robot, &cols_);
  for (const ForceBlock& b : layout.forces) {
    if (b.bearer_robot != robot && b.other_robot != robot) continue;
    for (int i = 0; i < b.size; ++i) cols_.push_back(b.offset + i);
  }
  std::sort(cols_.begin(), cols_.end());
  cols_.erase(std::unique(cols_.begin(), cols_.end()), cols_.end());
}

void StaticEquilibriumConstraint::Bounds(Eigen::Ref<Eigen::VectorXd> lower,
                                         Eigen::Ref<Eigen::VectorXd> upper) const {
  for (int i = 0; i < rows(); ++i) {
    lower[i] = lower_[static_cast<size_t>(i)];
    upper[i] = upper_[static_cast<size_t>(i)];
  }
}

Wrench StaticEquilibriumConstraint::WrenchOf(const NlpPoint& at, const ForceBlock& b, int vertex) {
  Wrench w = Wrench::Zero();
  if (vertex < 0) {
    w = at.x().segment<6>(b.offset);
  } else {
    w.head<3>() = at.x().segment<3>(b.offset + 3 * vertex);
  }
  return at.layout().force_scale * w;
}

template <typename F>
void StaticEquilibriumConstraint::ForEachWrench(F&& f) const {
  for (const ForceBlock& b : layout_.forces) {
    const bool bilateral = b.patch.type == ContactType::kBilateral;
    const int n = bilateral ? 1 : static_cast<int>(b.patch.p_bearer.size());
    for (int k = 0; k < n; ++k) {
      const int vertex = bilateral ? -1 : k;
      if (b.bearer_robot == robot_) {
        f(b, vertex, bilateral ? b.patch.origin_bearer : b.patch.p_bearer[static_cast<size_t>(k)],
          system_.surface(b.patch.bearer).body, 1.0);
      }
      if (b.other_robot == robot_) {
        f(b, vertex, bilateral ? b.patch.origin_other : b.patch.p_other[static_cast<size_t>(k)],
          system_.surface(b.patch.other).body, -1.0);
      }
    }
  }
}

Eigen::VectorXd StaticEquilibriumConstraint::GeneralizedForces(const NlpPoint& at) const {
  const RobotModel& m = system_.robot(robot_);
  const RobotData& d = at.data(robot_);
  Eigen::VectorXd tau = GravityGeneralizedForces(m, d);
  Eigen::VectorXd jtw = Eigen::VectorXd::Zero(m.nv());
  ForEachWrench([&](const ForceBlock& b, int vertex, const Vector3& p, int body, double sign) {
    AddWrenchGeneralizedForces(m, d, body, p, sign * WrenchOf(at, b, vertex), &jtw);
  });
  return tau - jtw;
}

void StaticEquilibriumConstraint::Evaluate(const NlpPoint& at,
                                           Eigen::Ref<Eigen::VectorXd> g) const {
  const Eigen::VectorXd tau = GeneralizedForces(at);
  for (int i = 0; i < rows(); ++i) g[i] = tau[row_index_[static_cast<size_t>(i)]];
}

void StaticEquilibriumConstraint::Jacobian(const NlpPoint& at,
                                           Eigen::Ref<Eigen::MatrixXd> J) const {
  J.setZero();
  const RobotModel& m = system_.robot(robot_);
  const RobotData& d = at.data(robot_);
  const bool free = layout_.IsFree(robot_);
  Eigen::MatrixXd Dv = free ? GravityGeneralizedForcesDerivative(m, d) : Eigen::MatrixXd();
  Eigen::MatrixXd Dw = free ? Eigen::MatrixXd::Zero(m.nv(), m.nv()) : Eigen::MatrixXd();
  Matrix6X Jp;
  ForEachWrench([&](const ForceBlock& b, int vertex, const Vector3& p, int body, double sign) {
    const Wrench w = sign * WrenchOf(at, b, vertex);
    if (free) AddWrenchGeneralizedForcesDerivative(m, d, body, p, w, &Dw);
    // d tau / d w = -sign J^T.
    PointJacobian(m, d, body, p, &Jp);
    const int col = ColumnOf(cols_, vertex < 0 ? b.offset : b.offset + 3 * vertex);
    const int width = vertex < 0 ? 6 : 3;
    for (int i = 0; i < rows(); ++i) {
      const int r = row_index_[static_cast<size_t>(i)];
      J.block(i, col, 1, width) += -sign * layout_.force_scale * Jp.col(r).head(width).transpose();
    }
  });
  if (free) {
    const Eigen::MatrixXd Dq = (Dv - Dw) * at.tangent_map(robot_);
    const int col = ColumnOf(cols_, layout_.q_offset[static_cast<size_t>(robot_)]);
    for (int i = 0; i < rows(); ++i)
      J.block(i, col, 1, m.nq()) = Dq.row(row_index_[static_cast<size_t>(i)]);
  }
}

}  // namespace mcsp

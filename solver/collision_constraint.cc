#include "solver/collision_constraint.h"

#include <algorithm>

namespace mcsp {

CollisionConstraint::CollisionConstraint(const RobotSystem& system, const NlpLayout& layout,
                                         const CollisionModel& model,
                                         std::vector<CollisionPair> pairs, double margin)
    : system_(system), model_(model), pairs_(std::move(pairs)), margin_(margin) {
  for (const CollisionPair& p : pairs_) {
    AppendRobotColumns(layout, system, p.a.robot, &cols_);
    AppendRobotColumns(layout, system, p.b.robot, &cols_);
  }
  std::sort(cols_.begin(), cols_.end());
  cols_.erase(std::unique(cols_.begin(), cols_.end()), cols_.end());
}

void CollisionConstraint::Bounds(Eigen::Ref<Eigen::VectorXd> lower,
                                 Eigen::Ref<Eigen::VectorXd> upper) const {
  lower.setConstant(margin_);
  upper.setConstant(2e19);
}

const std::vector<CollisionDistance>& CollisionConstraint::DistancesAt(const NlpPoint& at) const {
  if (cached_.size() == pairs_.size() && cached_x_.size() == at.x().size() && cached_x_ == at.x()) {
    return cached_;
  }
  cached_.clear();
  for (const CollisionPair& p : pairs_) {
    cached_.push_back(model_.Distance(p, at.data(p.a.robot).X_WB[static_cast<size_t>(p.a.body)],
                                      at.data(p.b.robot).X_WB[static_cast<size_t>(p.b.body)]));
  }
  cached_x_ = at.x();
  return cached_;
}

void CollisionConstraint::Evaluate(const NlpPoint& at, Eigen::Ref<Eigen::VectorXd> g) const {
  const std::vector<CollisionDistance>& d = DistancesAt(at);
  for (size_t i = 0; i < pairs_.size(); ++i) g[static_cast<int>(i)] = d[i].distance;
}

void CollisionConstraint::Jacobian(const NlpPoint& at, Eigen::Ref<Eigen::MatrixXd> J) const {
  J.setZero();
  Matrix6X Jp;
  for (size_t i = 0; i < pairs_.size(); ++i) {
    const CollisionPair& p = pairs_[i];
    const CollisionDistance& d = DistancesAt(at)[i];
    auto add = [&](const BodyRef& b, const Vector3& p_W, double sign) {
      if (!at.layout().IsFree(b.robot)) return;
      const RobotModel& m = system_.robot(b.robot);
      const RobotData& data = at.data(b.robot);
      const Vector3 p_B = data.X_WB[static_cast<size_t>(b.body)].inverse() * p_W;
      PointJacobian(m, data, b.body, p_B, &Jp);
      const int col = ColumnOf(cols_, at.layout().q_offset[static_cast<size_t>(b.robot)]);
      J.block(static_cast<int>(i), col, 1, m.nq()) +=
          sign * d.normal_W.transpose() * Jp.topRows<3>() * at.tangent_map(b.robot);
    };
    add(p.a, d.p_WA, -1.0);
    add(p.b, d.p_WB, 1.0);
  }
}

}  // namespace mcsp

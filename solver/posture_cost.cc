#include "solver/posture_cost.h"

#include <algorithm>
#include <limits>

#include "core/error.h"

namespace mcsp {
namespace {
constexpr double kNoLimit = std::numeric_limits<double>::infinity();
}  // namespace

PostureCost::PostureCost(const RobotSystem& system, const NlpLayout& layout,
                         const SystemConfiguration& goal, const SystemConfiguration& from,
                         const CostWeights& weights, const SurfacePair& added,
                         const std::vector<SurfaceTarget>& targets, double force_regularization)
    : system_(system), layout_(layout), surface_weight_(weights.surface_position) {
  MCSP_THROW_UNLESS(static_cast<int>(goal.size()) == system.num_robots(),
                    "goal configuration has the wrong number of robots");
  target_ = Eigen::VectorXd::Zero(layout.num_variables);
  weight_ = Eigen::VectorXd::Zero(layout.num_variables);
  for (int r = 0; r < system.num_robots(); ++r) {
    if (!layout.IsFree(r)) continue;
    const RobotModel& m = system.robot(r);
    const int o = layout.q_offset[static_cast<size_t>(r)];
    target_.segment(o, m.nq()) = goal[static_cast<size_t>(r)];
    if (HasFreeFlyer(m.kind())) {
      weight_.segment<3>(o).setConstant(weights.base_position);
      // |dc|^2 of unit quaternions is about angle^2 / 4.
      weight_.segment<4>(o + 3).setConstant(4.0 * weights.base_orientation);
    }
    weight_.segment(o + m.joint_q_offset(), m.num_joint_dofs()).setConstant(weights.joint);
  }
  for (const ForceBlock& b : layout.forces) {
    weight_.segment(b.offset, b.size).setConstant(force_regularization);
  }
  if (added.s1 >= 0 && surface_weight_ > 0) {
    for (int s : {added.s1, added.s2}) {
      if (!layout.IsFree(system.surface(s).robot)) continue;  // constant term
      Vector3 target = system.ComputeSurfaceFrameAt(s, goal).o;
      const Vector3 o = system.ComputeSurfaceFrameAt(s, from).o;
      double limit = weights.surface_pull_limit > 0 ? weights.surface_pull_limit : kNoLimit;
      const int r = system.surface(s).robot;
      const RobotModel& m = system.robot(r);
      if (weights.surface_pull_reach > 0 && HasFreeFlyer(m.kind()) && m.num_joint_dofs() > 0) {
        const Vector3 root = from[static_cast<size_t>(r)].head<3>();
        limit = std::min(limit, weights.surface_pull_reach * (o - root).norm());
      }
      const double d = (target - o).norm();
      if (d > limit) target = o + (target - o) * (limit / d);
      surfaces_.emplace_back(s, target);
    }
  }
  if (surface_weight_ > 0) {
    for (const SurfaceTarget& t : targets) {
      if (layout.IsFree(system.surface(t.surface).robot))
        surfaces_.emplace_back(t.surface, t.point_W);
    }
  }
}

Eigen::VectorXd PostureCost::Offset(const NlpPoint& at) const {
  Eigen::VectorXd d = at.x() - target_;
  // q and -q are the same rotation: measure to the nearer sign of the goal quaternion.
  for (int r = 0; r < system_.num_robots(); ++r) {
    if (!layout_.IsFree(r) || !HasFreeFlyer(system_.robot(r).kind())) continue;
    const int o = layout_.q_offset[static_cast<size_t>(r)] + 3;
    if (at.x().segment<4>(o).dot(target_.segment<4>(o)) < 0) {
      d.segment<4>(o) = at.x().segment<4>(o) + target_.segment<4>(o);
    }
  }
  return d;
}

double PostureCost::Value(const NlpPoint& at) const {
  const Eigen::VectorXd d = Offset(at);
  double v = d.cwiseProduct(d).dot(weight_);
  for (const auto& [s, o_goal] : surfaces_)
    v += surface_weight_ * (at.frame(s).o - o_goal).squaredNorm();
  return v;
}

void PostureCost::Gradient(const NlpPoint& at, Eigen::Ref<Eigen::VectorXd> grad) const {
  const Eigen::VectorXd d = Offset(at);
  grad = 2.0 * d.cwiseProduct(weight_);
  Matrix6X J;
  for (const auto& [s, o_goal] : surfaces_) {
    const int r = system_.surface(s).robot;
    at.PointJacobianOn(s, system_.surface(s).X_BS.translation(), &J);
    const Eigen::RowVectorXd g = 2.0 * surface_weight_ * (at.frame(s).o - o_goal).transpose() *
                                 J.topRows<3>() * at.tangent_map(r);
    grad.segment(layout_.q_offset[static_cast<size_t>(r)], system_.robot(r).nq()) += g.transpose();
  }
}

}  // namespace mcsp

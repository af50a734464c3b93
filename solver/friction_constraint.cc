#include "solver/friction_constraint.h"

#include <algorithm>
#include <cmath>

namespace mcsp {

FrictionConstraint::FrictionConstraint(const RobotSystem& system, const NlpLayout& layout,
                                       const ForceBlock& block, FrictionCone cone, double margin)
    : layout_(layout), block_(block), cone_(cone) {
  vertices_ = static_cast<int>(block.patch.p_bearer.size());
  rows_per_vertex_ = cone == FrictionCone::kInscribedPyramid4 ? 4 : 2;
  const double mu = (1.0 - std::clamp(margin, 0.0, 1.0)) * block.patch.friction;
  mu_ = cone == FrictionCone::kInscribedPyramid4 ? mu / std::sqrt(2.0) : mu;
  AppendRobotColumns(layout, system, block.bearer_robot, &cols_);
  for (int i = 0; i < block.size; ++i) cols_.push_back(block.offset + i);
  std::sort(cols_.begin(), cols_.end());
}

void FrictionConstraint::PyramidDirections(const SurfaceFrame& f, Vector3 dirs[4]) const {
  dirs[0] = f.x - mu_ * f.z;
  dirs[1] = -f.x - mu_ * f.z;
  dirs[2] = f.y - mu_ * f.z;
  dirs[3] = -f.y - mu_ * f.z;
}

void FrictionConstraint::Bounds(Eigen::Ref<Eigen::VectorXd> lower,
                                Eigen::Ref<Eigen::VectorXd> upper) const {
  if (cone_ == FrictionCone::kInscribedPyramid4) {
    lower.setConstant(-2e19);
    upper.setZero();
  } else {
    lower.setZero();
    upper.setConstant(2e19);
  }
}

void FrictionConstraint::Evaluate(const NlpPoint& at, Eigen::Ref<Eigen::VectorXd> g) const {
  const SurfaceFrame f = at.frame(block_.patch.bearer);
  Vector3 dirs[4];
  PyramidDirections(f, dirs);
  for (int k = 0; k < vertices_; ++k) {
    const Vector3 force = layout_.force_scale * at.x().segment<3>(block_.offset + 3 * k);
    if (cone_ == FrictionCone::kInscribedPyramid4) {
      for (int i = 0; i < 4; ++i) g[4 * k + i] = dirs[i].dot(force);
    } else {
      const double fz = f.z.dot(force), fx = f.x.dot(force), fy = f.y.dot(force);
      g[2 * k] = mu_ * mu_ * fz * fz - fx * fx - fy * fy;
      g[2 * k + 1] = fz;
    }
  }
}

void FrictionConstraint::Jacobian(const NlpPoint& at, Eigen::Ref<Eigen::MatrixXd> J) const {
  J.setZero();
  const SurfaceFrame f = at.frame(block_.patch.bearer);
  const bool free = layout_.IsFree(block_.bearer_robot);
  int qcol = 0;
  const Eigen::MatrixXd Jw =
      BodyAngularJacobian(at, layout_, block_.patch.bearer, block_.bearer_robot, cols_, &qcol);
  Vector3 dirs[4];
  PyramidDirections(f, dirs);
  // For a direction a fixed on the bearer: d(a . force) = a . dforce + w . (a x force).
  for (int k = 0; k < vertices_; ++k) {
    const Vector3 force = layout_.force_scale * at.x().segment<3>(block_.offset + 3 * k);
    const double s = layout_.force_scale;
    const int fcol = ColumnOf(cols_, block_.offset + 3 * k);
    if (cone_ == FrictionCone::kInscribedPyramid4) {
      for (int i = 0; i < 4; ++i) {
        J.block<1, 3>(4 * k + i, fcol) = s * dirs[i].transpose();
        if (free) J.block(4 * k + i, qcol, 1, Jw.cols()) = dirs[i].cross(force).transpose() * Jw;
      }
    } else {
      const double fz = f.z.dot(force), fx = f.x.dot(force), fy = f.y.dot(force);
      const Vector3 dforce = 2 * mu_ * mu_ * fz * f.z - 2 * fx * f.x - 2 * fy * f.y;
      J.block<1, 3>(2 * k, fcol) = s * dforce.transpose();
      J.block<1, 3>(2 * k + 1, fcol) = s * f.z.transpose();
      if (free) {
        const Vector3 dw = 2 * mu_ * mu_ * fz * f.z.cross(force) - 2 * fx * f.x.cross(force) -
                           2 * fy * f.y.cross(force);
        J.block(2 * k, qcol, 1, Jw.cols()) = dw.transpose() * Jw;
        J.block(2 * k + 1, qcol, 1, Jw.cols()) = f.z.cross(force).transpose() * Jw;
      }
    }
  }
}

}  // namespace mcsp

#include "solver/support_margin_constraint.h"

#include <algorithm>
#include <limits>

namespace mcsp {
namespace {

// Distance of p inside the edge a -> b of a counter-clockwise polygon.
double Inside(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d e = b - a;
  return (e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x())) / e.norm();
}

}  // namespace

double SupportMargin(const std::vector<Eigen::Vector2d>& polygon, double fraction) {
  fraction = std::clamp(fraction, 0.0, 0.5);
  double narrowest = std::numeric_limits<double>::infinity();
  for (size_t e = 0; e < polygon.size(); ++e) {
    const Eigen::Vector2d& a = polygon[e];
    const Eigen::Vector2d& b = polygon[(e + 1) % polygon.size()];
    double farthest = 0.0;
    for (const Eigen::Vector2d& v : polygon) farthest = std::max(farthest, Inside(a, b, v));
    narrowest = std::min(narrowest, farthest);
  }
  return polygon.size() < 3 ? 0.0 : fraction * 0.5 * narrowest;
}

SupportMarginConstraint::SupportMarginConstraint(const RobotSystem& system, const NlpLayout& layout,
                                                 const ForceBlock& block, double fraction)
    : layout_(layout), block_(block) {
  const std::vector<Eigen::Vector2d>& polygon = system.surface(block.patch.bearer).polygon;
  const double d = SupportMargin(polygon, fraction);
  const size_t n = block.patch.p_bearer.size();
  if (polygon.size() == n && n >= 3) {
    for (size_t e = 0; e < n; ++e) {
      std::vector<double> w(n);
      for (size_t k = 0; k < n; ++k) {
        w[k] = Inside(polygon[e], polygon[(e + 1) % n], polygon[k]) - d;
      }
      weights_.push_back(std::move(w));
    }
  }
  AppendRobotColumns(layout, system, block.bearer_robot, &cols_);
  for (int i = 0; i < block.size; ++i) cols_.push_back(block.offset + i);
  std::sort(cols_.begin(), cols_.end());
}

void SupportMarginConstraint::Bounds(Eigen::Ref<Eigen::VectorXd> lower,
                                     Eigen::Ref<Eigen::VectorXd> upper) const {
  lower.setZero();
  upper.setConstant(2e19);
}

void SupportMarginConstraint::Evaluate(const NlpPoint& at, Eigen::Ref<Eigen::VectorXd> g) const {
  const Vector3 z = at.frame(block_.patch.bearer).z;
  for (size_t e = 0; e < weights_.size(); ++e) {
    double sum = 0.0;
    for (size_t k = 0; k < weights_[e].size(); ++k) {
      const Vector3 f =
          layout_.force_scale * at.x().segment<3>(block_.offset + 3 * static_cast<int>(k));
      sum += weights_[e][k] * z.dot(f);
    }
    g[static_cast<Eigen::Index>(e)] = sum;
  }
}

void SupportMarginConstraint::Jacobian(const NlpPoint& at, Eigen::Ref<Eigen::MatrixXd> J) const {
  J.setZero();
  const Vector3 z = at.frame(block_.patch.bearer).z;
  const bool free = layout_.IsFree(block_.bearer_robot);
  int qcol = 0;
  const Eigen::MatrixXd Jw =
      BodyAngularJacobian(at, layout_, block_.patch.bearer, block_.bearer_robot, cols_, &qcol);
  const double s = layout_.force_scale;
  // z is fixed on the bearer: d(z . f) = z . df + w . (z x f).
  for (size_t e = 0; e < weights_.size(); ++e) {
    const Eigen::Index row = static_cast<Eigen::Index>(e);
    Vector3 dw = Vector3::Zero();
    for (size_t k = 0; k < weights_[e].size(); ++k) {
      const int offset = block_.offset + 3 * static_cast<int>(k);
      const Vector3 f = s * at.x().segment<3>(offset);
      J.block<1, 3>(row, ColumnOf(cols_, offset)) = s * weights_[e][k] * z.transpose();
      dw += weights_[e][k] * z.cross(f);
    }
    if (free) J.block(row, qcol, 1, Jw.cols()) = dw.transpose() * Jw;
  }
}

}  // namespace mcsp

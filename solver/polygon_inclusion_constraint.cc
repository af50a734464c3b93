#include "solver/polygon_inclusion_constraint.h"

namespace mcsp {

PolygonInclusionConstraint::PolygonInclusionConstraint(const RobotSystem& system,
                                                       const NlpLayout& layout,
                                                       const SurfacePair& pair)
    : system_(system), pair_(pair) {
  const ContactPatch patch = MakeContactPatch(system, Contact{pair, {}});
  other_polygon_ = system.surface(patch.other).polygon;
  rows_ = static_cast<int>(system.surface(patch.bearer).polygon.size() * other_polygon_.size());
  for (int i = 0; i < 3; ++i) cols_.push_back(layout.placement_offset + i);
}

void PolygonInclusionConstraint::Bounds(Eigen::Ref<Eigen::VectorXd> lower,
                                        Eigen::Ref<Eigen::VectorXd> upper) const {
  lower.setZero();
  upper.setConstant(2e19);
}

void PolygonInclusionConstraint::Evaluate(const NlpPoint& at, Eigen::Ref<Eigen::VectorXd> g) const {
  const auto v = ComputeBearerVerticesOnOther(system_, pair_, at.placement());
  const std::vector<double> m = PolygonInclusionMargins(other_polygon_, v.points);
  for (int i = 0; i < rows_; ++i) g[i] = m[static_cast<size_t>(i)];
}

void PolygonInclusionConstraint::Jacobian(const NlpPoint& at, Eigen::Ref<Eigen::MatrixXd> J) const {
  const auto v = ComputeBearerVerticesOnOther(system_, pair_, at.placement());
  const size_t ne = other_polygon_.size();
  for (size_t k = 0; k < v.points.size(); ++k) {
    for (size_t i = 0; i < ne; ++i) {
      const Eigen::Vector2d e = other_polygon_[(i + 1) % ne] - other_polygon_[i];
      // d cross(e, p - a) / |e| = (e.x dp.y - e.y dp.x) / |e|
      const Eigen::RowVector2d w(-e.y() / e.norm(), e.x() / e.norm());
      J.row(static_cast<int>(k * ne + i)) = w * v.d_placement[k];
    }
  }
}

}  // namespace mcsp

// Polygon inclusion for the contact added by a type 3 query: every vertex of the bearer's
// polygon lies inside the other surface's convex polygon. Depends on the placement only.
#pragma once

#include "solver/constraint_term.h"

namespace mcsp {

class PolygonInclusionConstraint : public ConstraintTerm {
 public:
  PolygonInclusionConstraint(const RobotSystem& system, const NlpLayout& layout,
                             const SurfacePair& pair);
  std::string name() const override { return "polygon inclusion"; }
  int rows() const override { return rows_; }
  const std::vector<int>& columns() const override { return cols_; }
  void Bounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override;
  void Evaluate(const NlpPoint& at, Eigen::Ref<Eigen::VectorXd> g) const override;
  void Jacobian(const NlpPoint& at, Eigen::Ref<Eigen::MatrixXd> J) const override;

 private:
  const RobotSystem& system_;
  SurfacePair pair_;
  std::vector<Eigen::Vector2d> other_polygon_;
  int rows_ = 0;
  std::vector<int> cols_;
};

}  // namespace mcsp

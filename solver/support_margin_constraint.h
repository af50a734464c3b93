// Support margin of one unilateral contact: its centre of pressure (the normal forces' centroid)
// stays a distance d inside every edge of the bearer's polygon. With the vertex forces f_k at
// the polygon's vertices v_k and the bearer's inward normal z, for each edge e, with g_ke the
// distance of v_k inside e:
//     sum_k (g_ke - d) (z . f_k) >= 0,
// linear in the forces. Without it the cheapest posture often rests the whole weight on one
// vertex, on the edge of tipping over (a third-party humanoid with 1411 N on one sole corner).
// d is a fraction of the polygon's half width (half the smallest, over its edges, of the
// farthest vertex's distance), so it means the same on a sole and a fingertip.
#pragma once

#include <vector>

#include "solver/constraint_term.h"

namespace mcsp {

// The margin d for a polygon (m), given the fraction (clamped to [0, 0.5], which keeps the
// shrunk polygon non-empty for any convex polygon).
double SupportMargin(const std::vector<Eigen::Vector2d>& polygon, double fraction);

class SupportMarginConstraint : public ConstraintTerm {
 public:
  SupportMarginConstraint(const RobotSystem& system, const NlpLayout& layout,
                          const ForceBlock& block, double fraction);
  std::string name() const override { return "support margin"; }
  int rows() const override { return static_cast<int>(weights_.size()); }
  const std::vector<int>& columns() const override { return cols_; }
  void Bounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override;
  void Evaluate(const NlpPoint& at, Eigen::Ref<Eigen::VectorXd> g) const override;
  void Jacobian(const NlpPoint& at, Eigen::Ref<Eigen::MatrixXd> J) const override;

 private:
  const NlpLayout& layout_;
  ForceBlock block_;
  // weights_[e][k] = g_ke - d
  std::vector<std::vector<double>> weights_;
  std::vector<int> cols_;
};

}  // namespace mcsp

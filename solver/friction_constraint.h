// Coulomb friction at the vertices of one unilateral contact: each vertex force, in world axes,
// lies in the friction cone about the bearer surface's inward normal z (the force pushes into
// the bearer). Form and size are chosen by FrictionCone (solver_options.h): 4 rows per vertex
// for the inscribed pyramid, 2 for the quadratic cone (cone and f.z >= 0).
#pragma once

#include "solver/constraint_term.h"
#include "solver/solver_options.h"

namespace mcsp {

class FrictionConstraint : public ConstraintTerm {
 public:
  // margin: the cone's coefficient is (1 - margin) mu, keeping forces off the slipping edge.
  FrictionConstraint(const RobotSystem& system, const NlpLayout& layout, const ForceBlock& block,
                     FrictionCone cone, double margin);
  std::string name() const override { return "friction"; }
  int rows() const override { return rows_per_vertex_ * vertices_; }
  const std::vector<int>& columns() const override { return cols_; }
  void Bounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override;
  void Evaluate(const NlpPoint& at, Eigen::Ref<Eigen::VectorXd> g) const override;
  void Jacobian(const NlpPoint& at, Eigen::Ref<Eigen::MatrixXd> J) const override;

 private:
  // Row directions of the pyramid for frame f: a . force <= 0.
  void PyramidDirections(const SurfaceFrame& f, Vector3 dirs[4]) const;

  const NlpLayout& layout_;
  ForceBlock block_;
  FrictionCone cone_;
  int vertices_ = 0;
  int rows_per_vertex_ = 0;
  double mu_ = 0.0;
  std::vector<int> cols_;
};

}  // namespace mcsp

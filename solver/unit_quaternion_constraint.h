// |c|^2 = 1 for the quaternion coordinates c of a free-flying robot. Kinematics normalise c
// anyway; the constraint removes the scale direction, which would leave the NLP singular.
#pragma once

#include "solver/constraint_term.h"

namespace mcsp {

class UnitQuaternionConstraint : public ConstraintTerm {
 public:
  UnitQuaternionConstraint(const NlpLayout& layout, int robot);
  std::string name() const override { return "unit quaternion"; }
  int rows() const override { return 1; }
  const std::vector<int>& columns() const override { return cols_; }
  void Bounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override;
  void Evaluate(const NlpPoint& at, Eigen::Ref<Eigen::VectorXd> g) const override;
  void Jacobian(const NlpPoint& at, Eigen::Ref<Eigen::MatrixXd> J) const override;

 private:
  std::vector<int> cols_;
};

}  // namespace mcsp

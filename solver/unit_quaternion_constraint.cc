#include "solver/unit_quaternion_constraint.h"

namespace mcsp {

UnitQuaternionConstraint::UnitQuaternionConstraint(const NlpLayout& layout, int robot) {
  const int o = layout.q_offset[static_cast<size_t>(robot)] + 3;
  for (int i = 0; i < 4; ++i) cols_.push_back(o + i);
}

void UnitQuaternionConstraint::Bounds(Eigen::Ref<Eigen::VectorXd> lower,
                                      Eigen::Ref<Eigen::VectorXd> upper) const {
  lower[0] = upper[0] = 0.0;
}

void UnitQuaternionConstraint::Evaluate(const NlpPoint& at, Eigen::Ref<Eigen::VectorXd> g) const {
  double n = 0.0;
  for (int c : cols_) n += at.x()[c] * at.x()[c];
  g[0] = n - 1.0;
}

void UnitQuaternionConstraint::Jacobian(const NlpPoint& at, Eigen::Ref<Eigen::MatrixXd> J) const {
  for (int i = 0; i < 4; ++i) J(0, i) = 2.0 * at.x()[cols_[static_cast<size_t>(i)]];
}

}  // namespace mcsp

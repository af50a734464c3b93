// Static equilibrium and joint torques of one robot of the component:
//   tau = g(q) - sum_k J_k(q)^T w_k
// over the wrenches w_k its contacts apply (bearer side +w, other side -w: Newton's third
// law). Free-flyer rows must vanish (the robot or object is in equilibrium as a free body);
// the listed joint rows stay within [-effort, effort] (the solver lists the joints whose
// torque comes near its bound: see ActiveSet in inverse_stance_problem.h).
#pragma once

#include "solver/constraint_term.h"

namespace mcsp {

class StaticEquilibriumConstraint : public ConstraintTerm {
 public:
  // bounded_joints: v indices of the joints whose torque is bounded (finite effort only).
  StaticEquilibriumConstraint(const RobotSystem& system, const NlpLayout& layout, int robot,
                              const std::vector<int>& bounded_joints);
  std::string name() const override { return "static equilibrium"; }
  int rows() const override { return static_cast<int>(row_index_.size()); }
  const std::vector<int>& columns() const override { return cols_; }
  void Bounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override;
  void Evaluate(const NlpPoint& at, Eigen::Ref<Eigen::VectorXd> g) const override;
  void Jacobian(const NlpPoint& at, Eigen::Ref<Eigen::MatrixXd> J) const override;

  // tau (nv) at the point; exposed for tests and results.
  Eigen::VectorXd GeneralizedForces(const NlpPoint& at) const;

 private:
  // Calls f(block, vertex or -1, point on this robot's body, body, sign) for every wrench on it.
  template <typename F>
  void ForEachWrench(F&& f) const;
  static Wrench WrenchOf(const NlpPoint& at, const ForceBlock& b, int vertex);

  const RobotSystem& system_;
  const NlpLayout& layout_;
  int robot_;
  std::vector<int> row_index_;  // which entries of tau are rows
  std::vector<double> lower_, upper_;
  std::vector<int> cols_;
};

}  // namespace mcsp

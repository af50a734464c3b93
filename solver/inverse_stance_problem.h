// One inverse stance problem as a smooth NLP: min cost(x) s.t. lower <= g(x) <= upper and
// variable bounds, with analytic first derivatives and a fixed sparse Jacobian structure. Built
// from a query; knows nothing of Ipopt (internal/ipopt_adapter.h feeds it to Ipopt), so tests
// can check every derivative against finite differences.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/inverse_stance_query.h"
#include "solver/collision_model.h"
#include "solver/constraint_term.h"
#include "solver/posture_cost.h"
#include "solver/solver_options.h"

namespace mcsp {

// Which collision pairs and joint torque bounds (robot, v index) a problem constrains. The
// solver constrains every torque bound, and the collision pairs in rounds (near ones first).
struct ActiveSet {
  std::vector<CollisionPair> collision_pairs;
  std::vector<std::pair<int, int>> torque_joints;
};

// Every finite torque bound of the robots (tests, and a solver that wants them all at once).
ActiveSet AllTorqueBounds(const RobotSystem& system, const std::vector<int>& robots);

class InverseStanceProblem {
 public:
  // Throws InputError on an inconsistent query (sizes, NaN, a component that is not closed
  // under the stance's robot-robot contacts, a removed or added pair that does not fit).
  // active: the collision pairs and torque bounds to constrain; collisions (the model of the
  // pairs) must outlive the problem and may be null when there are no pairs.
  InverseStanceProblem(const RobotSystem& system, const InverseStanceQuery& query,
                       const SolverOptions& options, const CollisionModel* collisions,
                       const ActiveSet& active);
  ~InverseStanceProblem();

  int num_variables() const { return layout_.num_variables; }
  int num_constraints() const { return num_rows_; }
  const NlpLayout& layout() const { return layout_; }
  const Stance& geometry() const { return geometry_; }
  const Stance& force_stance() const { return force_stance_; }

  void VariableBounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const;
  void ConstraintBounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const;
  Eigen::VectorXd InitialPoint() const;

  // Sparse structure of the constraint Jacobian: (row, col) of every entry, in the order
  // JacobianValues fills them.
  void JacobianStructure(std::vector<int>* rows, std::vector<int>* cols) const;

  // Evaluation at x (refreshes kinematics when x changed).
  double Cost(const Eigen::Ref<const Eigen::VectorXd>& x);
  void CostGradient(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> grad);
  void Constraints(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> g);
  void JacobianValues(const Eigen::Ref<const Eigen::VectorXd>& x, double* values);
  // The dense Jacobian (tests).
  Eigen::MatrixXd DenseJacobian(const Eigen::Ref<const Eigen::VectorXd>& x);

  // The Hessian of the Lagrangian, sigma * cost + lambda . g, as Ipopt takes it: the lower
  // triangle of a dense n x n matrix, (row, col) with row >= col, column by column. Second
  // derivatives are forward differences of the analytic gradient of the Lagrangian, one
  // variable at a time; the collision rows are left out (a distance's second derivative jumps
  // where the closest features change: Ipopt treats them as locally linear).
  void HessianStructure(std::vector<int>* rows, std::vector<int>* cols) const;
  void HessianValues(const Eigen::Ref<const Eigen::VectorXd>& x, double sigma,
                     const Eigen::Ref<const Eigen::VectorXd>& lambda, double* values);
  // sigma * grad cost + J' lambda over every term the Hessian includes (tests).
  Eigen::VectorXd LagrangianGradient(const Eigen::Ref<const Eigen::VectorXd>& x, double sigma,
                                     const Eigen::Ref<const Eigen::VectorXd>& lambda);

  // Unpacks a solution.
  SystemConfiguration ConfigurationAt(const Eigen::Ref<const Eigen::VectorXd>& x);
  std::vector<ContactForce> ForcesAt(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  Placement PlacementAt(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  // Names the term owning constraint row i (diagnostics).
  std::string RowName(int row) const;

 private:
  void Refresh(const Eigen::Ref<const Eigen::VectorXd>& x);
  void LagrangianGradientInto(const Eigen::Ref<const Eigen::VectorXd>& x, double sigma,
                              const Eigen::Ref<const Eigen::VectorXd>& lambda,
                              Eigen::Ref<Eigen::VectorXd> grad);

  const RobotSystem& system_;
  InverseStanceQuery query_;
  SolverOptions options_;
  Stance geometry_;
  Stance force_stance_;
  NlpLayout layout_;
  std::unique_ptr<NlpPoint> point_;
  bool point_valid_ = false;
  std::vector<std::unique_ptr<ConstraintTerm>> terms_;
  std::vector<int> row_offset_;
  std::vector<Eigen::MatrixXd> blocks_;  // per term, its Jacobian block (reused every call)
  int collision_term_ = -1;              // left out of the Hessian
  Eigen::VectorXd hessian_base_, hessian_x_;
  Eigen::MatrixXd hessian_;
  int num_rows_ = 0;
  std::unique_ptr<PostureCost> cost_;
  Placement initial_placement_;
};

}  // namespace mcsp

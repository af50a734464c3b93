// One group of constraint rows of an inverse stance problem. A term depends on a fixed set of
// variables and fills a dense block over them; the problem stitches the blocks into Ipopt's
// sparse Jacobian. Terms read the shared NlpPoint, which holds the current kinematics.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "solver/nlp_point.h"

namespace mcsp {

class ConstraintTerm {
 public:
  virtual ~ConstraintTerm() = default;
  virtual std::string name() const = 0;
  virtual int rows() const = 0;
  // Variable indices this term depends on, sorted; the block's columns.
  virtual const std::vector<int>& columns() const = 0;
  virtual void Bounds(Eigen::Ref<Eigen::VectorXd> lower,
                      Eigen::Ref<Eigen::VectorXd> upper) const = 0;
  virtual void Evaluate(const NlpPoint& at, Eigen::Ref<Eigen::VectorXd> g) const = 0;
  // rows() x columns().size() block.
  virtual void Jacobian(const NlpPoint& at, Eigen::Ref<Eigen::MatrixXd> J) const = 0;
};

// Appends the variable indices of a robot's q (when free) to cols.
void AppendRobotColumns(const NlpLayout& layout, const RobotSystem& system, int robot,
                        std::vector<int>* cols);
// Position of variable index `var` within a sorted column list.
int ColumnOf(const std::vector<int>& cols, int var);

// The angular velocity of a surface's body as a function of its robot's raw q (3 x nq), and the
// position of that q's first variable in cols; for terms on a direction fixed on the body
// (d(a . f) = a . df + w . (a x f)). Empty, and *qcol untouched, when the robot is fixed.
Eigen::MatrixXd BodyAngularJacobian(const NlpPoint& at, const NlpLayout& layout, int surface,
                                    int robot, const std::vector<int>& cols, int* qcol);

}  // namespace mcsp

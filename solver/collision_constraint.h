// Collision avoidance: distance(A, B) >= margin for each listed pair of bodies, with gradients
// from the witness points (d distance = n . (dp_B - dp_A)). The mcsp addition to the paper,
// whose implementation had none.
#pragma once

#include "solver/collision_model.h"
#include "solver/constraint_term.h"

namespace mcsp {

class CollisionConstraint : public ConstraintTerm {
 public:
  CollisionConstraint(const RobotSystem& system, const NlpLayout& layout,
                      const CollisionModel& model, std::vector<CollisionPair> pairs, double margin);
  std::string name() const override { return "collision"; }
  int rows() const override { return static_cast<int>(pairs_.size()); }
  const std::vector<int>& columns() const override { return cols_; }
  void Bounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override;
  void Evaluate(const NlpPoint& at, Eigen::Ref<Eigen::VectorXd> g) const override;
  void Jacobian(const NlpPoint& at, Eigen::Ref<Eigen::MatrixXd> J) const override;

 private:
  // Distances of every pair at the point, computed once per point: Ipopt asks for the values
  // and the Jacobian at the same x.
  const std::vector<CollisionDistance>& DistancesAt(const NlpPoint& at) const;

  const RobotSystem& system_;
  const CollisionModel& model_;
  std::vector<CollisionPair> pairs_;
  double margin_;
  std::vector<int> cols_;
  mutable Eigen::VectorXd cached_x_;
  mutable std::vector<CollisionDistance> cached_;
};

}  // namespace mcsp

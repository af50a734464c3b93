// The paper's objective (section III-B):
//   obj(q) = (q - q_goal)^T A (q - q_goal) + |o_s1(q) - o_s1(q_goal)|^2 B1 + (same for s2)
// with A diagonal (joint, base position and base orientation weights from the scenario), the
// surface terms for the contact a type 3 query adds (and the query's surface targets, for
// quasi-static motion), plus a small force regularisation that
// picks one force distribution among the many that balance the system.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/inverse_stance_query.h"
#include "core/scenario.h"
#include "solver/nlp_point.h"

namespace mcsp {

class PostureCost {
 public:
  // goal: q_goal of every robot; from: the warm start (where weights.surface_pull_limit is
  // measured from). added: the pair of a type 3 query, or s1 = -1.
  PostureCost(const RobotSystem& system, const NlpLayout& layout, const SystemConfiguration& goal,
              const SystemConfiguration& from, const CostWeights& weights, const SurfacePair& added,
              const std::vector<SurfaceTarget>& targets, double force_regularization);
  double Value(const NlpPoint& at) const;
  void Gradient(const NlpPoint& at, Eigen::Ref<Eigen::VectorXd> grad) const;

 private:
  // x - target, with each quaternion measured to the goal's nearer sign (dOffset/dx = I).
  Eigen::VectorXd Offset(const NlpPoint& at) const;

  const RobotSystem& system_;
  const NlpLayout& layout_;
  Eigen::VectorXd target_;  // per variable, where the quadratic term pulls
  Eigen::VectorXd weight_;  // per variable
  // Surface terms: surface, where its origin is pulled (at q_goal, or that brought within the
  // pull limit of the warm start's).
  std::vector<std::pair<int, Vector3>> surfaces_;
  double surface_weight_;
};

}  // namespace mcsp

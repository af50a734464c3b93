#include "core/reach.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/kinematics.h"

namespace mcsp {
namespace {

// Weighed error (position; rotation_scale times the rotation vector), world frame.
Eigen::VectorXd Error(const RobotData& d, const ReachTarget& t) {
  const Isometry3& X = d.X_WB[static_cast<size_t>(t.body)];
  Eigen::VectorXd e(t.R_WB ? 6 : 3);
  e.head<3>() = t.p_WQ - X * t.p_BQ;
  if (t.R_WB) {
    const Eigen::AngleAxisd aa(*t.R_WB * X.linear().transpose());
    e.tail<3>() = t.rotation_scale * aa.angle() * aa.axis();
  }
  return e;
}

// Damped least squares from q0 to a local minimum of the error; *error gets its norm.
Eigen::VectorXd Descend(const RobotModel& model, const Eigen::VectorXd& q0,
                        const ReachTarget& target, const ReachOptions& options, double* error) {
  Eigen::VectorXd q = q0;
  RobotData d = model.MakeData();
  ForwardKinematics(model, q, &d);
  Eigen::VectorXd e = Error(d, target);
  const std::vector<int>& joints = model.moving_joint_bodies();
  Matrix6X J;
  for (int it = 0; it < options.max_iterations && e.norm() > options.tolerance; ++it) {
    PointJacobian(model, d, target.body, target.p_BQ, &J);
    Eigen::MatrixXd A(e.size(), static_cast<Eigen::Index>(joints.size()));
    for (size_t k = 0; k < joints.size(); ++k) {
      const Joint& j = model.body(joints[k]).joint;
      const int v = j.v_index;
      A.col(static_cast<Eigen::Index>(k)).head<3>() = J.col(v).head<3>();
      if (target.R_WB)
        A.col(static_cast<Eigen::Index>(k)).tail<3>() = target.rotation_scale * J.col(v).tail<3>();
    }
    // A joint at a limit that the step would push further is left out and the step solved
    // again with the others, so the rest of the chain takes over (an elbow at its stop).
    const double lambda2 = options.damping * options.damping;
    Eigen::VectorXd dq;
    for (int pass = 0; pass <= static_cast<int>(joints.size()); ++pass) {
      const Eigen::MatrixXd M =
          A * A.transpose() + lambda2 * Eigen::MatrixXd::Identity(e.size(), e.size());
      dq = A.transpose() * M.ldlt().solve(e);
      bool dropped = false;
      for (size_t k = 0; k < joints.size(); ++k) {
        const Joint& j = model.body(joints[k]).joint;
        const double x = q[j.q_index];
        const double step = dq[static_cast<Eigen::Index>(k)];
        const bool at_lower = std::isfinite(j.limits.lower) && x <= j.limits.lower + 1e-9;
        const bool at_upper = std::isfinite(j.limits.upper) && x >= j.limits.upper - 1e-9;
        if ((at_lower && step < 0.0) || (at_upper && step > 0.0)) {
          A.col(static_cast<Eigen::Index>(k)).setZero();
          dropped = true;
        }
      }
      if (!dropped) break;
    }
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > options.max_step) dq *= options.max_step / largest;
    // Halve the step until it helps: a full step can overshoot or be cut by a joint limit.
    bool improved = false;
    for (int halving = 0; halving < 8 && !improved; ++halving, dq *= 0.5) {
      Eigen::VectorXd trial = q;
      for (size_t k = 0; k < joints.size(); ++k) {
        const Joint& j = model.body(joints[k]).joint;
        double& x = trial[j.q_index];
        x += dq[static_cast<Eigen::Index>(k)];
        if (std::isfinite(j.limits.lower)) x = std::max(x, j.limits.lower);
        if (std::isfinite(j.limits.upper)) x = std::min(x, j.limits.upper);
      }
      ForwardKinematics(model, trial, &d);
      const Eigen::VectorXd e_trial = Error(d, target);
      if (e_trial.norm() < e.norm()) {
        q = trial;
        e = e_trial;
        improved = true;
      }
    }
    if (!improved) break;  // blocked by the limits or at a local minimum
  }
  *error = e.norm();
  return q;
}

}  // namespace

Eigen::VectorXd SolveReach(const RobotModel& model, const Eigen::VectorXd& q0,
                           const ReachTarget& target, const ReachOptions& options) {
  if (model.moving_joint_bodies().empty()) return q0;
  double best_error = 0.0;
  Eigen::VectorXd best = Descend(model, q0, target, options, &best_error);
  // Joint limits leave local minima (an elbow that must bend the other way): start again from
  // seeded configurations spread within the limits. Of the postures that meet the target, the
  // one nearest q0 (the queries pull from q0's neighbourhood towards it); else the closest miss.
  if (best_error <= options.tolerance) return best;
  double best_move = std::numeric_limits<double>::infinity();
  std::mt19937 rng(7);
  for (int k = 0; k < options.restarts; ++k) {
    Eigen::VectorXd seed = q0;
    for (int b : model.moving_joint_bodies()) {
      const Joint& j = model.body(b).joint;
      const double lo = std::isfinite(j.limits.lower) ? j.limits.lower : -M_PI;
      const double hi = std::isfinite(j.limits.upper) ? j.limits.upper : M_PI;
      seed[j.q_index] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    double error = 0.0;
    Eigen::VectorXd q = Descend(model, seed, target, options, &error);
    const double move = (q - q0).norm();
    const bool meets = error <= options.tolerance;
    const bool best_meets = best_error <= options.tolerance;
    if ((meets && (!best_meets || move < best_move)) ||
        (!meets && !best_meets && error < best_error)) {
      best = q;
      best_error = error;
      best_move = move;
    }
  }
  return best;
}

}  // namespace mcsp

#include "core/configuration.h"

#include <cmath>

#include "core/error.h"

namespace mcsp {

void CheckConfiguration(const RobotModel& model, const Eigen::VectorXd& q) {
  MCSP_THROW_UNLESS(q.size() == model.nq(), "robot '" + model.name() + "': configuration has " +
                                                std::to_string(q.size()) + " entries, expected " +
                                                std::to_string(model.nq()));
  if (HasFreeFlyer(model.kind())) {
    MCSP_THROW_UNLESS(q.segment<4>(3).norm() > 1e-12,
                      "robot '" + model.name() + "': root quaternion is zero");
  }
}

Eigen::VectorXd Integrate(const RobotModel& model, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& v) {
  CheckConfiguration(model, q);
  MCSP_THROW_UNLESS(v.size() == model.nv(), "robot '" + model.name() + "': tangent has " +
                                                std::to_string(v.size()) + " entries, expected " +
                                                std::to_string(model.nv()));
  Eigen::VectorXd out = q;
  if (HasFreeFlyer(model.kind())) {
    out.head<3>() += v.head<3>();
    const Eigen::Quaterniond quat(q[6], q[3], q[4], q[5]);
    const Eigen::Quaterniond rotated(ExpSO3(v.segment<3>(3)) * quat.normalized());
    out.segment<4>(3) << rotated.x(), rotated.y(), rotated.z(), rotated.w();
  }
  const int qo = model.joint_q_offset();
  const int vo = model.joint_v_offset();
  out.segment(qo, model.num_joint_dofs()) += v.segment(vo, model.num_joint_dofs());
  return out;
}

Eigen::MatrixXd TangentMap(const RobotModel& model, const Eigen::VectorXd& q) {
  CheckConfiguration(model, q);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(model.nv(), model.nq());
  if (HasFreeFlyer(model.kind())) {
    M.block<3, 3>(0, 0).setIdentity();
    // World angular velocity of a unit quaternion u = (v, w): omega = 2 (w dv - dw v + v x dv).
    // With u = c / |c| the change of u is (I - u u^T) dc / |c|.
    const Eigen::Vector4d c = q.segment<4>(3);
    const double n = c.norm();
    const Eigen::Vector4d u = c / n;
    const Vector3 vec = u.head<3>();
    const double w = u[3];
    Eigen::Matrix<double, 3, 4> G;
    G.leftCols<3>() = w * Matrix3::Identity() + Skew(vec);
    G.col(3) = -vec;
    const Eigen::Matrix4d P = (Eigen::Matrix4d::Identity() - u * u.transpose()) / n;
    M.block<3, 4>(3, 3) = 2.0 * G * P;
  }
  const int qo = model.joint_q_offset();
  const int vo = model.joint_v_offset();
  for (int i = 0; i < model.num_joint_dofs(); ++i) M(vo + i, qo + i) = 1.0;
  return M;
}

Eigen::VectorXd RandomConfiguration(const RobotModel& model, std::mt19937* rng) {
  Eigen::VectorXd q = model.NeutralConfiguration();
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  if (HasFreeFlyer(model.kind())) {
    for (int i = 0; i < 3; ++i) q[i] = unit(*rng);
    std::normal_distribution<double> gauss(0.0, 1.0);
    Eigen::Vector4d c;
    for (int i = 0; i < 4; ++i) c[i] = gauss(*rng);
    q.segment<4>(3) = c.normalized();
  }
  for (int b : model.moving_joint_bodies()) {
    const JointLimits& l = model.body(b).joint.limits;
    const double lo = std::isfinite(l.lower) ? l.lower : -M_PI;
    const double hi = std::isfinite(l.upper) ? l.upper : M_PI;
    std::uniform_real_distribution<double> d(lo, hi);
    q[model.body(b).joint.q_index] = d(*rng);
  }
  return q;
}

}  // namespace mcsp

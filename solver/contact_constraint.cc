#include "solver/contact_constraint.h"

#include <algorithm>
#include <cmath>

namespace mcsp {

ContactConstraint::ContactConstraint(const RobotSystem& system, const NlpLayout& layout,
                                     const Contact& contact, bool placement_is_variable)
    : system_(system), contact_(contact), variable_placement_(placement_is_variable) {
  AppendRobotColumns(layout, system, contact.pair.r1, &cols_);
  if (contact.pair.r2 != contact.pair.r1)
    AppendRobotColumns(layout, system, contact.pair.r2, &cols_);
  if (variable_placement_) {
    for (int i = 0; i < 3; ++i) cols_.push_back(layout.placement_offset + i);
  }
  std::sort(cols_.begin(), cols_.end());
}

Placement ContactConstraint::PlacementAt(const NlpPoint& at) const {
  return variable_placement_ ? at.placement() : contact_.placement;
}

void ContactConstraint::Bounds(Eigen::Ref<Eigen::VectorXd> lower,
                               Eigen::Ref<Eigen::VectorXd> upper) const {
  const double inf = 2e19;  // Ipopt's infinity
  lower.head<6>().setZero();
  upper.head<6>().setZero();
  lower[6] = -inf;
  upper[6] = -0.5;
  lower[7] = 0.5;
  upper[7] = inf;
}

void ContactConstraint::Evaluate(const NlpPoint& at, Eigen::Ref<Eigen::VectorXd> g) const {
  const Placement p = PlacementAt(at);
  const SurfaceFrame f1 = at.frame(contact_.pair.s1), f2 = at.frame(contact_.pair.s2);
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  const Vector3 u = c * f2.x + s * f2.y;
  const Vector3 t = s * f2.x - c * f2.y;
  g.head<3>() = f1.o - f2.o - p.x * f2.x - p.y * f2.y;
  g[3] = f1.z.dot(f2.x);
  g[4] = f1.z.dot(f2.y);
  g[5] = f1.x.dot(t);
  g[6] = f1.z.dot(f2.z);
  g[7] = f1.x.dot(u);
}

void ContactConstraint::Jacobian(const NlpPoint& at, Eigen::Ref<Eigen::MatrixXd> J) const {
  J.setZero();
  const Placement p = PlacementAt(at);
  const SurfaceFrame f1 = at.frame(contact_.pair.s1), f2 = at.frame(contact_.pair.s2);
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  const Vector3 u = c * f2.x + s * f2.y;
  const Vector3 t = s * f2.x - c * f2.y;
  // d(a . b) for a on body 1 and b on body 2: w1 . (a x b) + w2 . (b x a).
  auto add_side = [&](int robot, int surface, double sign_pos, const Vector3& pos_turn,
                      const Eigen::Matrix<double, 8, 3>& ang_rows) {
    if (!at.layout().IsFree(robot)) return;
    Matrix6X Jp;
    at.PointJacobianOn(surface, system_.surface(surface).X_BS.translation(), &Jp);
    Eigen::Matrix<double, 8, Eigen::Dynamic> dv(8, Jp.cols());
    dv.topRows<3>() = sign_pos * Jp.topRows<3>() + Skew(pos_turn) * Jp.bottomRows<3>();
    dv.bottomRows<5>() = ang_rows.bottomRows<5>() * Jp.bottomRows<3>();
    const int col = ColumnOf(cols_, at.layout().q_offset[static_cast<size_t>(robot)]);
    const int nq = system_.robot(robot).nq();
    J.middleCols(col, nq) += dv * at.tangent_map(robot);
  };
  Eigen::Matrix<double, 8, 3> a1 = Eigen::Matrix<double, 8, 3>::Zero();
  a1.row(3) = f1.z.cross(f2.x).transpose();
  a1.row(4) = f1.z.cross(f2.y).transpose();
  a1.row(5) = f1.x.cross(t).transpose();
  a1.row(6) = f1.z.cross(f2.z).transpose();
  a1.row(7) = f1.x.cross(u).transpose();
  Eigen::Matrix<double, 8, 3> a2 = -a1;  // b x a = -(a x b)
  add_side(contact_.pair.r1, contact_.pair.s1, 1.0, Vector3::Zero(), a1);
  // -(o2 + x x2 + y y2) moves with body 2: -v_o2 + [x x2 + y y2]x w2.
  add_side(contact_.pair.r2, contact_.pair.s2, -1.0, p.x * f2.x + p.y * f2.y, a2);
  if (variable_placement_) {
    const int col = ColumnOf(cols_, at.layout().placement_offset);
    J.block<3, 1>(0, col) = -f2.x;
    J.block<3, 1>(0, col + 1) = -f2.y;
    J(5, col + 2) = f1.x.dot(u);   // dt/dtheta = u
    J(7, col + 2) = -f1.x.dot(t);  // du/dtheta = -t
  }
}

}  // namespace mcsp

#include "solver/contact_constraint.h"

#include <algorithm>
#include <cmath>

namespace mcsp {

ContactConstraint::ContactConstraint(const RobotSystem& system, const NlpLayout& layout,
                                     const Contact& contact,
                                     const ContactConstraintOptions& options)
    : system_(system),
      contact_(contact),
      variable_placement_(options.placement_is_variable),
      gap_(options.gap) {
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

namespace {

// A contact side in world: the frame and its derivatives by the placement.
struct WorldSide {
  SurfaceFrame f;
  Eigen::Matrix3d d_o, d_x, d_y, d_z;
  Vector3 p_B;  // frame origin in body coordinates, for the point Jacobian
};

WorldSide ToWorld(const Isometry3& X_WB, const ContactSide& side) {
  const Matrix3& R = X_WB.linear();
  WorldSide w;
  w.f = SurfaceFrame{X_WB * side.frame_B.o, R * side.frame_B.x, R * side.frame_B.y,
                     R * side.frame_B.z};
  w.d_o = R * side.d_o;
  w.d_x = R * side.d_x;
  w.d_y = R * side.d_y;
  w.d_z = R * side.d_z;
  w.p_B = side.frame_B.o;
  return w;
}

}  // namespace

void ContactConstraint::Evaluate(const NlpPoint& at, Eigen::Ref<Eigen::VectorXd> g) const {
  const ContactSides sides = ResolveContactSides(system_, contact_.pair, PlacementAt(at));
  const Surface& a = system_.surface(contact_.pair.s1);
  const Surface& b = system_.surface(contact_.pair.s2);
  const SurfaceFrame f1 = ToWorld(at.data(a.robot).X_WB[static_cast<size_t>(a.body)], sides.s1).f;
  const SurfaceFrame f2 = ToWorld(at.data(b.robot).X_WB[static_cast<size_t>(b.body)], sides.s2).f;
  const Placement& p = sides.effective;
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  const Vector3 u = c * f2.x + s * f2.y;
  const Vector3 t = s * f2.x - c * f2.y;
  g.head<3>() = f1.o - f2.o - p.x * f2.x - p.y * f2.y + gap_ * f2.z;
  g[3] = f1.z.dot(f2.x);
  g[4] = f1.z.dot(f2.y);
  g[5] = f1.x.dot(t);
  g[6] = f1.z.dot(f2.z);
  g[7] = f1.x.dot(u);
}

void ContactConstraint::Jacobian(const NlpPoint& at, Eigen::Ref<Eigen::MatrixXd> J) const {
  J.setZero();
  const ContactSides sides = ResolveContactSides(system_, contact_.pair, PlacementAt(at));
  const Surface& a = system_.surface(contact_.pair.s1);
  const Surface& b = system_.surface(contact_.pair.s2);
  const WorldSide w1 = ToWorld(at.data(a.robot).X_WB[static_cast<size_t>(a.body)], sides.s1);
  const WorldSide w2 = ToWorld(at.data(b.robot).X_WB[static_cast<size_t>(b.body)], sides.s2);
  const SurfaceFrame& f1 = w1.f;
  const SurfaceFrame& f2 = w2.f;
  const Placement& p = sides.effective;
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  const Vector3 u = c * f2.x + s * f2.y;
  const Vector3 t = s * f2.x - c * f2.y;
  // d(a . b) for a on body 1 and b on body 2: w1 . (a x b) + w2 . (b x a).
  auto add_side = [&](int robot, const Surface& surf, const Vector3& p_B, double sign_pos,
                      const Vector3& pos_turn, const Eigen::Matrix<double, 8, 3>& ang_rows) {
    if (!at.layout().IsFree(robot)) return;
    Matrix6X Jp;
    PointJacobian(system_.robot(robot), at.data(robot), surf.body, p_B, &Jp);
    Eigen::Matrix<double, 8, Eigen::Dynamic> dv(8, Jp.cols());
    dv.topRows<3>() = sign_pos * Jp.topRows<3>() + Skew(pos_turn) * Jp.bottomRows<3>();
    dv.bottomRows<5>() = ang_rows.bottomRows<5>() * Jp.bottomRows<3>();
    const int col = ColumnOf(cols_, at.layout().q_offset[static_cast<size_t>(robot)]);
    J.middleCols(col, system_.robot(robot).nq()) += dv * at.tangent_map(robot);
  };
  Eigen::Matrix<double, 8, 3> a1 = Eigen::Matrix<double, 8, 3>::Zero();
  a1.row(3) = f1.z.cross(f2.x).transpose();
  a1.row(4) = f1.z.cross(f2.y).transpose();
  a1.row(5) = f1.x.cross(t).transpose();
  a1.row(6) = f1.z.cross(f2.z).transpose();
  a1.row(7) = f1.x.cross(u).transpose();
  const Eigen::Matrix<double, 8, 3> a2 = -a1;  // b x a = -(a x b)
  add_side(contact_.pair.r1, a, w1.p_B, 1.0, Vector3::Zero(), a1);
  // -(o2 + x x2 + y y2 - g z2) moves with body 2: -v_o2 + [x x2 + y y2 - g z2]x w2.
  add_side(contact_.pair.r2, b, w2.p_B, -1.0, p.x * f2.x + p.y * f2.y - gap_ * f2.z, a2);
  if (variable_placement_) {
    // Columns x, y, theta: through the effective placement, and through the frames of a
    // curved side (zero derivatives for planar sides).
    Eigen::Matrix<double, 8, 3> d = Eigen::Matrix<double, 8, 3>::Zero();
    d.topRows<3>() = w1.d_o - w2.d_o + gap_ * w2.d_z;
    if (!sides.curved) {
      d.block<3, 1>(0, 0) -= f2.x;
      d.block<3, 1>(0, 1) -= f2.y;
    }
    d.row(3) = f2.x.transpose() * w1.d_z + f1.z.transpose() * w2.d_x;
    d.row(4) = f2.y.transpose() * w1.d_z + f1.z.transpose() * w2.d_y;
    d.row(5) = t.transpose() * w1.d_x + f1.x.transpose() * (s * w2.d_x - c * w2.d_y);
    d.row(6) = f2.z.transpose() * w1.d_z + f1.z.transpose() * w2.d_z;
    d.row(7) = u.transpose() * w1.d_x + f1.x.transpose() * (c * w2.d_x + s * w2.d_y);
    d(5, 2) += f1.x.dot(u);   // dt/dtheta = u
    d(7, 2) += -f1.x.dot(t);  // du/dtheta = -t
    const int col = ColumnOf(cols_, at.layout().placement_offset);
    J.middleCols<3>(col) += d;
  }
}

}  // namespace mcsp

#include "core/contact_equations.h"

#include <cmath>

namespace mcsp {

ContactResidual ContactEquations(const SurfaceFrame& f1, const SurfaceFrame& f2,
                                 const Placement& p) {
  const double c = std::cos(p.theta);
  const double s = std::sin(p.theta);
  ContactResidual r;
  r.segment<3>(0) = f1.z + f2.z;
  r.segment<3>(3) = f1.x - (c * f2.x + s * f2.y);
  r.segment<3>(6) = f1.y - (s * f2.x - c * f2.y);
  r.segment<3>(9) = f1.o - (f2.o + p.x * f2.x + p.y * f2.y);
  return r;
}

void ComputeContactEquationsJacobian(const SurfaceFrame& f1, const Matrix6X& J1,
                                     const SurfaceFrame& f2, const Matrix6X& J2, const Placement& p,
                                     ContactEquationsJacobian* out) {
  const double c = std::cos(p.theta);
  const double s = std::sin(p.theta);
  // A vector a fixed on a body turning at w changes by w x a = -[a]x w.
  const auto w1 = J1.bottomRows<3>();
  const auto w2 = J2.bottomRows<3>();
  const Vector3 u = c * f2.x + s * f2.y;  // target of x1
  const Vector3 t = s * f2.x - c * f2.y;  // target of y1
  out->d_v1.resize(12, J1.cols());
  out->d_v1.middleRows<3>(0) = -Skew(f1.z) * w1;
  out->d_v1.middleRows<3>(3) = -Skew(f1.x) * w1;
  out->d_v1.middleRows<3>(6) = -Skew(f1.y) * w1;
  out->d_v1.middleRows<3>(9) = J1.topRows<3>();
  out->d_v2.resize(12, J2.cols());
  out->d_v2.middleRows<3>(0) = -Skew(f2.z) * w2;
  out->d_v2.middleRows<3>(3) = Skew(u) * w2;
  out->d_v2.middleRows<3>(6) = Skew(t) * w2;
  out->d_v2.middleRows<3>(9) = -J2.topRows<3>() + Skew(p.x * f2.x + p.y * f2.y) * w2;
  out->d_placement.setZero();
  out->d_placement.block<3, 1>(3, 2) = t;   // d/dtheta of -(c x2 + s y2)
  out->d_placement.block<3, 1>(6, 2) = -u;  // d/dtheta of -(s x2 - c y2)
  out->d_placement.block<3, 1>(9, 0) = -f2.x;
  out->d_placement.block<3, 1>(9, 1) = -f2.y;
}

RecoveredPlacement RecoverPlacement(const SurfaceFrame& f1, const SurfaceFrame& f2) {
  RecoveredPlacement out;
  const Vector3 d = f1.o - f2.o;
  out.placement.x = d.dot(f2.x);
  out.placement.y = d.dot(f2.y);
  out.placement.theta = std::atan2(f1.x.dot(f2.y), f1.x.dot(f2.x));
  out.closure_error = ContactEquations(f1, f2, out.placement).norm();
  out.gap = -d.dot(f2.z);
  return out;
}

}  // namespace mcsp

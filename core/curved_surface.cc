#include "core/curved_surface.h"

#include "core/error.h"

namespace mcsp {

ProjectedFrame ProjectOntoSphere(const Surface& surface, double u, double v) {
  MCSP_THROW_UNLESS(surface.sphere_radius > 0.0, "surface '" + surface.name + "' is not curved");
  const double R = surface.sphere_radius;
  const Matrix3 A = surface.X_BS.linear();
  const Vector3 o = surface.X_BS.translation();
  const Vector3 ex = A.col(0), ey = A.col(1), ez = A.col(2);
  const Vector3 c = o + R * ez;
  const Vector3 d = u * ex + v * ey - R * ez;  // patch point minus centre
  const double nd = d.norm();
  const Vector3 n = d / nd;
  const Matrix3 Pn = (Matrix3::Identity() - n * n.transpose()) / nd;  // dn = Pn dd
  Eigen::Matrix<double, 3, 2> dd;
  dd << ex, ey;
  const Eigen::Matrix<double, 3, 2> dn = Pn * dd;

  ProjectedFrame out;
  const Vector3 z = -n;
  const Eigen::Matrix<double, 3, 2> dz = -dn;
  const Vector3 w = ex - ex.dot(z) * z;
  const double nw = w.norm();
  const Vector3 x = w / nw;
  Eigen::Matrix<double, 3, 2> dw, dx, dy;
  for (int k = 0; k < 2; ++k) {
    dw.col(k) = -(ex.dot(dz.col(k)) * z + ex.dot(z) * dz.col(k));
  }
  dx = (Matrix3::Identity() - x * x.transpose()) * dw / nw;
  const Vector3 y = z.cross(x);
  for (int k = 0; k < 2; ++k) dy.col(k) = dz.col(k).cross(x) + z.cross(dx.col(k));
  out.frame = SurfaceFrame{c + R * n, x, y, z};
  out.d_o = R * dn;
  out.d_x = dx;
  out.d_y = dy;
  out.d_z = dz;
  return out;
}

}  // namespace mcsp

#include "core/contact_patch.h"

#include <algorithm>
#include <cmath>

#include "core/contact_equations.h"
#include "core/curved_surface.h"
#include "core/error.h"

namespace mcsp {
namespace {

// Smaller polygon bears; s1 on a tie, so the choice is deterministic.
bool BearerIsS1(const RobotSystem& system, const SurfacePair& pair) {
  return PolygonArea(system.surface(pair.s1).polygon) <=
         PolygonArea(system.surface(pair.s2).polygon);
}

}  // namespace

BearerVerticesOnOther ComputeBearerVerticesOnOther(const RobotSystem& system,
                                                   const SurfacePair& pair, const Placement& p) {
  const bool s1_bears = BearerIsS1(system, pair);
  const Surface& bearer = system.surface(s1_bears ? pair.s1 : pair.s2);
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  // Placement of the bearer on the other surface, and its derivative by (x, y, theta).
  Eigen::Vector3d q(p.x, p.y, p.theta);
  Eigen::Matrix3d dq = Eigen::Matrix3d::Identity();
  if (!s1_bears) {
    const Placement sw = SwappedPlacement(p);
    q << sw.x, sw.y, sw.theta;
    dq << -c, -s, -(-p.x * s + p.y * c),  //
        -s, c, -(p.x * c + p.y * s),      //
        0, 0, 1;
  }
  BearerVerticesOnOther out;
  for (const Eigen::Vector2d& v : bearer.polygon) {
    // o_b = o_o + x x_o + y y_o, x_b = c x_o + s y_o, y_b = s x_o - c y_o (equations (2)-(4)).
    out.points.emplace_back(q[0] + c * v.x() + s * v.y(), q[1] + s * v.x() - c * v.y());
    Eigen::Matrix<double, 2, 3> d_q;
    d_q << 1, 0, -s * v.x() + c * v.y(),  //
        0, 1, c * v.x() + s * v.y();
    out.d_placement.push_back(d_q * dq);
  }
  return out;
}

ContactSides ResolveContactSides(const RobotSystem& system, const SurfacePair& pair,
                                 const Placement& p) {
  const Surface& a = system.surface(pair.s1);
  const Surface& b = system.surface(pair.s2);
  MCSP_THROW_UNLESS(a.sphere_radius <= 0.0 || b.sphere_radius <= 0.0,
                    system.PairName(pair) + ": two curved surfaces cannot touch");
  ContactSides out;
  auto planar = [](const Surface& s) {
    ContactSide side;
    side.frame_B = SurfaceFrame{s.X_BS.translation(), s.X_BS.linear().col(0),
                                s.X_BS.linear().col(1), s.X_BS.linear().col(2)};
    return side;
  };
  out.s1 = planar(a);
  out.s2 = planar(b);
  out.effective = p;
  const bool s1_bears = BearerIsS1(system, pair);
  const Surface& other = s1_bears ? b : a;
  if (other.sphere_radius <= 0.0) return out;
  // The bearer's origin in the other patch's coordinates, and its derivative by (x, y, theta).
  Eigen::Vector2d uv(p.x, p.y);
  Eigen::Matrix<double, 2, 3> duv;
  duv << 1, 0, 0, 0, 1, 0;
  if (!s1_bears) {
    const double c = std::cos(p.theta), s = std::sin(p.theta);
    const Placement sw = SwappedPlacement(p);
    uv << sw.x, sw.y;
    duv << -c, -s, -(-p.x * s + p.y * c), -s, c, -(p.x * c + p.y * s);
  }
  const ProjectedFrame pf = ProjectOntoSphere(other, uv.x(), uv.y());
  ContactSide& side = s1_bears ? out.s2 : out.s1;
  side.frame_B = pf.frame;
  side.d_o = pf.d_o * duv;
  side.d_x = pf.d_x * duv;
  side.d_y = pf.d_y * duv;
  side.d_z = pf.d_z * duv;
  out.effective = Placement{0.0, 0.0, p.theta};
  out.curved = true;
  return out;
}

Eigen::Matrix<double, 12, 1> ContactResidualOf(const RobotSystem& system, const Contact& contact,
                                               const Isometry3& X_WB1, const Isometry3& X_WB2) {
  const ContactSides sides = ResolveContactSides(system, contact.pair, contact.placement);
  auto world = [](const Isometry3& X, const SurfaceFrame& f) {
    const Matrix3& R = X.linear();
    return SurfaceFrame{X * f.o, R * f.x, R * f.y, R * f.z};
  };
  return ContactEquations(world(X_WB1, sides.s1.frame_B), world(X_WB2, sides.s2.frame_B),
                          sides.effective);
}

ContactPatch MakeContactPatch(const RobotSystem& system, const Contact& contact) {
  const SurfacePair& pair = contact.pair;
  const bool s1_bears = BearerIsS1(system, pair);
  ContactPatch patch;
  patch.bearer = s1_bears ? pair.s1 : pair.s2;
  patch.other = s1_bears ? pair.s2 : pair.s1;
  const Surface& b = system.surface(patch.bearer);
  const Surface& o = system.surface(patch.other);
  patch.type = (b.type == ContactType::kBilateral || o.type == ContactType::kBilateral)
                   ? ContactType::kBilateral
                   : ContactType::kUnilateral;
  patch.friction = std::min(b.friction, o.friction);
  const BearerVerticesOnOther on_other =
      ComputeBearerVerticesOnOther(system, pair, contact.placement);
  for (size_t i = 0; i < b.polygon.size(); ++i) {
    patch.p_bearer.push_back(b.X_BS * Vector3(b.polygon[i].x(), b.polygon[i].y(), 0.0));
    patch.p_other.push_back(o.X_BS * Vector3(on_other.points[i].x(), on_other.points[i].y(), 0.0));
  }
  patch.origin_bearer = b.X_BS.translation();
  const Placement bp = s1_bears ? contact.placement : SwappedPlacement(contact.placement);
  patch.origin_other = o.X_BS * Vector3(bp.x, bp.y, 0.0);
  if (o.sphere_radius > 0.0) {
    // On a curved surface the matching points sit in the tangent plane at the projected
    // contact point, where the bearer's axes are x_b = c x' + s y', y_b = s x' - c y'.
    const ContactSides sides = ResolveContactSides(system, pair, contact.placement);
    const SurfaceFrame& f = s1_bears ? sides.s2.frame_B : sides.s1.frame_B;
    const double c = std::cos(contact.placement.theta), s = std::sin(contact.placement.theta);
    const Vector3 xb = c * f.x + s * f.y, yb = s * f.x - c * f.y;
    patch.origin_other = f.o;
    for (size_t i = 0; i < b.polygon.size(); ++i) {
      patch.p_other[i] = f.o + b.polygon[i].x() * xb + b.polygon[i].y() * yb;
    }
  }
  return patch;
}

std::vector<double> PolygonInclusionMargins(const std::vector<Eigen::Vector2d>& polygon,
                                            const std::vector<Eigen::Vector2d>& points) {
  std::vector<double> out;
  for (const Eigen::Vector2d& p : points) {
    for (size_t i = 0; i < polygon.size(); ++i) {
      const Eigen::Vector2d a = polygon[i];
      const Eigen::Vector2d e = polygon[(i + 1) % polygon.size()] - a;
      const Eigen::Vector2d d = p - a;
      out.push_back((e.x() * d.y() - e.y() * d.x()) / e.norm());
    }
  }
  return out;
}

}  // namespace mcsp

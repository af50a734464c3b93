#include "core/collision_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/convex_hull.h"

namespace mcsp {
namespace {

// Signed distance to an axis-aligned box of half sides h centred at the origin.
double BoxDistance(const Vector3& h, const Vector3& p) {
  const Vector3 excess = p.cwiseAbs() - h;
  if ((excess.array() <= 0.0).all()) return excess.maxCoeff();
  return excess.cwiseMax(0.0).norm();
}

// Signed distance to a cylinder of radius r and length l along z, centred.
double CylinderDistance(double r, double l, const Vector3& p) {
  const double radial = std::hypot(p.x(), p.y()) - r;
  const double axial = std::abs(p.z()) - 0.5 * l;
  if (radial <= 0.0 && axial <= 0.0) return std::max(radial, axial);
  return std::hypot(std::max(radial, 0.0), std::max(axial, 0.0));
}

}  // namespace

double BoundingRadius(const CollisionGeometry& g) {
  switch (g.shape) {
    case CollisionGeometry::Shape::kBox:
      return 0.5 * g.size.norm();
    case CollisionGeometry::Shape::kCylinder:
      return std::hypot(g.size.x(), 0.5 * g.size.y());
    case CollisionGeometry::Shape::kSphere:
      return g.size.x();
    case CollisionGeometry::Shape::kConvex:
      return g.hull ? HullRadius(*g.hull) : 0.0;
  }
  return 0.0;
}

double SignedDistanceToGeometry(const CollisionGeometry& g, const Vector3& p_B) {
  const Vector3 p_G = g.X_BG.inverse() * p_B;
  switch (g.shape) {
    case CollisionGeometry::Shape::kBox:
      return BoxDistance(0.5 * g.size, p_G);
    case CollisionGeometry::Shape::kCylinder:
      return CylinderDistance(g.size.x(), g.size.y(), p_G);
    case CollisionGeometry::Shape::kSphere:
      return p_G.norm() - g.size.x();
    case CollisionGeometry::Shape::kConvex: {
      if (!g.hull) break;
      const HullSurfacePoint n = NearestHullSurfacePoint(*g.hull, p_G);
      return n.inside ? -n.distance : n.distance;
    }
  }
  return std::numeric_limits<double>::infinity();
}

double DistanceToGeometrySurface(const CollisionGeometry& g, const Vector3& p_B) {
  return std::abs(SignedDistanceToGeometry(g, p_B));
}

}  // namespace mcsp

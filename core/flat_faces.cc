#include "core/flat_faces.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mcsp {
namespace {

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// Two unit vectors spanning the plane of normal n, right-handed with n.
void PlaneBasis(const Vector3& n, Vector3* u, Vector3* v) {
  const Vector3 seed = std::abs(n.x()) < 0.9 ? Vector3::UnitX() : Vector3::UnitY();
  *u = (seed - seed.dot(n) * n).normalized();
  *v = n.cross(*u);
}

// A planar point set as a face: projected on the plane through `centre_guess` with normal n,
// convex hull, simplified; counter-clockwise seen from outside (from +n).
FlatFace MakeFace(const std::vector<Vector3>& points, const Vector3& n, const Vector3& on_plane,
                  const FlatFaceOptions& options) {
  Vector3 u, v;
  PlaneBasis(n, &u, &v);
  std::vector<Eigen::Vector2d> p2;
  for (const Vector3& p : points) p2.emplace_back((p - on_plane).dot(u), (p - on_plane).dot(v));
  std::vector<Eigen::Vector2d> poly =
      SimplifyPolygon(ConvexHull2d(std::move(p2)), options.max_polygon_vertices);
  FlatFace face;
  face.outward_normal = n;
  face.area = PolygonArea(poly);
  // Area centroid of the polygon.
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  if (face.area > 0.0) {
    for (size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector2d& a = poly[i];
      const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
      const double w = a.x() * b.y() - b.x() * a.y();
      c += w * (a + b);
    }
    c /= 6.0 * face.area;
  }
  face.centre = on_plane + c.x() * u + c.y() * v;
  for (const Eigen::Vector2d& q : poly) face.polygon.push_back(on_plane + q.x() * u + q.y() * v);
  return face;
}

void BoxFaces(const CollisionGeometry& g, const FlatFaceOptions& options,
              std::vector<FlatFace>* out) {
  const Vector3 h = 0.5 * g.size;
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      Vector3 n = Vector3::Zero();
      n[axis] = sign;
      const int i = (axis + 1) % 3;
      const int j = (axis + 2) % 3;
      std::vector<Vector3> corners;
      for (double a : {-1.0, 1.0}) {
        for (double b : {-1.0, 1.0}) {
          Vector3 p = Vector3::Zero();
          p[axis] = sign * h[axis];
          p[i] = a * h[i];
          p[j] = b * h[j];
          corners.push_back(g.X_BG * p);
        }
      }
      const Vector3 n_B = g.X_BG.linear() * n;
      out->push_back(MakeFace(corners, n_B, g.X_BG * (h[axis] * n), options));
    }
  }
}

void CylinderFaces(const CollisionGeometry& g, const FlatFaceOptions& options,
                   std::vector<FlatFace>* out) {
  const double r = g.size.x();
  const double half = 0.5 * g.size.y();
  const int sides = std::max(3, options.cylinder_cap_sides);
  for (double sign : {-1.0, 1.0}) {
    std::vector<Vector3> rim;
    for (int k = 0; k < sides; ++k) {
      const double t = 2.0 * M_PI * k / sides;
      rim.push_back(g.X_BG * Vector3(r * std::cos(t), r * std::sin(t), sign * half));
    }
    FlatFaceOptions keep_all = options;
    keep_all.max_polygon_vertices = std::max(options.max_polygon_vertices, sides);
    out->push_back(MakeFace(rim, g.X_BG.linear() * Vector3(0, 0, sign),
                            g.X_BG * Vector3(0, 0, sign * half), keep_all));
  }
}

void HullFaces(const CollisionGeometry& g, const FlatFaceOptions& options,
               std::vector<FlatFace>* out) {
  if (!g.hull) return;
  const ConvexHull& hull = *g.hull;
  struct Facet {
    Vector3 n;
    double offset;
    double area;
  };
  std::vector<Facet> facets;
  for (const auto& t : hull.triangles) {
    const Vector3& a = hull.vertices[static_cast<size_t>(t[0])];
    const Vector3& b = hull.vertices[static_cast<size_t>(t[1])];
    const Vector3& c = hull.vertices[static_cast<size_t>(t[2])];
    const Vector3 cross = (b - a).cross(c - a);
    const double norm = cross.norm();
    const Vector3 n = norm > 0.0 ? Vector3(cross / norm) : Vector3::UnitZ();
    facets.push_back({n, n.dot(a), 0.5 * norm});
  }
  // Greedy grouping, largest facet first, so each face's normal is its largest facet's.
  std::vector<size_t> order(facets.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t x, size_t y) { return facets[x].area > facets[y].area; });
  std::vector<bool> used(facets.size(), false);
  const double cos_tol = std::cos(options.angle_tolerance);
  for (size_t seed : order) {
    if (used[seed] || facets[seed].area <= 0.0) continue;
    const Facet& f = facets[seed];
    std::vector<Vector3> points;
    for (size_t k : order) {
      if (used[k] || facets[k].n.dot(f.n) < cos_tol) continue;
      const auto& t = hull.triangles[k];
      bool on_plane = true;
      for (int corner : t) {
        const double off = f.n.dot(hull.vertices[static_cast<size_t>(corner)]) - f.offset;
        on_plane = on_plane && std::abs(off) <= options.plane_tolerance;
      }
      if (!on_plane) continue;
      used[k] = true;
      for (int corner : t) points.push_back(hull.vertices[static_cast<size_t>(corner)]);
    }
    std::vector<Vector3> points_B;
    for (const Vector3& p : points) points_B.push_back(g.X_BG * p);
    const Vector3 n_B = g.X_BG.linear() * f.n;
    out->push_back(MakeFace(points_B, n_B, g.X_BG * (f.offset * f.n), options));
  }
}

}  // namespace

std::vector<Eigen::Vector2d> ConvexHull2d(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
  });
  if (points.size() < 3) return points;
  // Andrew's monotone chain; a turn smaller than this counts as straight.
  double extent = 0.0;
  for (const Eigen::Vector2d& p : points) extent = std::max(extent, p.cwiseAbs().maxCoeff());
  const double eps = 1e-12 * std::max(1.0, extent * extent);
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  size_t k = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], points[i]) <= eps) --k;
    hull[k++] = points[i];
  }
  for (size_t i = points.size() - 1, lower = k + 1; i > 0; --i) {
    while (k >= lower && Cross(hull[k - 2], hull[k - 1], points[i - 1]) <= eps) --k;
    hull[k++] = points[i - 1];
  }
  hull.resize(k > 0 ? k - 1 : 0);
  return hull;
}

std::vector<Eigen::Vector2d> SimplifyPolygon(std::vector<Eigen::Vector2d> polygon,
                                             int max_vertices) {
  const size_t limit = static_cast<size_t>(std::max(3, max_vertices));
  while (polygon.size() > limit) {
    size_t cheapest = 0;
    double least = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < polygon.size(); ++i) {
      const Eigen::Vector2d& prev = polygon[(i + polygon.size() - 1) % polygon.size()];
      const Eigen::Vector2d& next = polygon[(i + 1) % polygon.size()];
      const double lost = 0.5 * Cross(prev, polygon[i], next);  // the ear cut off
      if (lost < least) {
        least = lost;
        cheapest = i;
      }
    }
    polygon.erase(polygon.begin() + static_cast<long>(cheapest));
  }
  return polygon;
}

std::vector<FlatFace> FlatFaces(const CollisionGeometry& g, const FlatFaceOptions& options) {
  std::vector<FlatFace> out;
  switch (g.shape) {
    case CollisionGeometry::Shape::kBox:
      BoxFaces(g, options, &out);
      break;
    case CollisionGeometry::Shape::kCylinder:
      CylinderFaces(g, options, &out);
      break;
    case CollisionGeometry::Shape::kSphere:
      break;
    case CollisionGeometry::Shape::kConvex:
      HullFaces(g, options, &out);
      break;
  }
  out.erase(std::remove_if(out.begin(), out.end(),
                           [](const FlatFace& f) { return f.polygon.size() < 3; }),
            out.end());
  std::stable_sort(out.begin(), out.end(),
                   [](const FlatFace& a, const FlatFace& b) { return a.area > b.area; });
  return out;
}

}  // namespace mcsp

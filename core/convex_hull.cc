#include "core/convex_hull.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "core/error.h"

namespace mcsp {

void CheckConvexHull(const ConvexHull& hull, const std::string& where) {
  const int nv = static_cast<int>(hull.vertices.size());
  const int nt = static_cast<int>(hull.triangles.size());
  MCSP_THROW_UNLESS(nv >= 4,
                    where + ": a convex hull needs at least 4 vertices, has " + std::to_string(nv));
  MCSP_THROW_UNLESS(nv <= kMaxHullVertices, where + ": " + std::to_string(nv) +
                                                " hull vertices, more than the limit of " +
                                                std::to_string(kMaxHullVertices));
  MCSP_THROW_UNLESS(nt >= 4 && nt <= kMaxHullTriangles,
                    where + ": " + std::to_string(nt) + " hull triangles, outside [4, " +
                        std::to_string(kMaxHullTriangles) + "]");
  Vector3 lo = Vector3::Constant(std::numeric_limits<double>::infinity());
  Vector3 hi = -lo;
  for (const Vector3& v : hull.vertices) {
    MCSP_THROW_UNLESS(v.allFinite(), where + ": a hull vertex is not finite");
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double size = (hi - lo).norm();
  MCSP_THROW_UNLESS(size > 1e-9, where + ": the hull has no extent");
  const double tol = 1e-9 * std::max(1.0, size);
  for (int t = 0; t < nt; ++t) {
    const std::array<int, 3>& tri = hull.triangles[static_cast<size_t>(t)];
    for (int i : tri) {
      MCSP_THROW_UNLESS(i >= 0 && i < nv, where + ": hull triangle " + std::to_string(t) +
                                              " names vertex " + std::to_string(i) + " of " +
                                              std::to_string(nv));
    }
    const Vector3& a = hull.vertices[static_cast<size_t>(tri[0])];
    const Vector3 n = (hull.vertices[static_cast<size_t>(tri[1])] - a)
                          .cross(hull.vertices[static_cast<size_t>(tri[2])] - a);
    const double area2 = n.norm();
    MCSP_THROW_UNLESS(area2 > tol * tol,
                      where + ": hull triangle " + std::to_string(t) + " has no area");
    const Vector3 u = n / area2;
    for (const Vector3& v : hull.vertices) {
      MCSP_THROW_UNLESS(u.dot(v - a) <= tol, where + ": hull triangle " + std::to_string(t) +
                                                 " has a vertex outside its plane: not convex "
                                                 "or not facing outward");
    }
  }
  // Closed: every directed edge once, and its reverse once (FCL walks the edges of the faces).
  std::map<std::pair<int, int>, int> edges;
  for (const std::array<int, 3>& tri : hull.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int count =
          ++edges[{tri[static_cast<size_t>(k)], tri[static_cast<size_t>((k + 1) % 3)]}];
      MCSP_THROW_UNLESS(count == 1, where + ": a hull edge is used twice in one direction");
    }
  }
  for (const auto& [edge, count] : edges) {
    MCSP_THROW_UNLESS(edges.count({edge.second, edge.first}) == 1,
                      where + ": the hull is not closed (edge " + std::to_string(edge.first) + "-" +
                          std::to_string(edge.second) + " has one triangle)");
  }
}

double HullSupport(const ConvexHull& hull, const Vector3& u) {
  double best = -std::numeric_limits<double>::infinity();
  for (const Vector3& v : hull.vertices) best = std::max(best, u.dot(v));
  return best;
}

double HullRadius(const ConvexHull& hull) {
  double r = 0.0;
  for (const Vector3& v : hull.vertices) r = std::max(r, v.norm());
  return r;
}

namespace {

Vector3 ClosestOnSegment(const Vector3& p, const Vector3& a, const Vector3& b) {
  const Vector3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

Vector3 ClosestOnTriangle(const Vector3& p, const Vector3& a, const Vector3& b, const Vector3& c) {
  const Vector3 n = (b - a).cross(c - a);
  const double n2 = n.squaredNorm();
  if (n2 > 0.0 && n.dot((b - a).cross(p - a)) >= 0.0 && n.dot((c - b).cross(p - b)) >= 0.0 &&
      n.dot((a - c).cross(p - c)) >= 0.0) {
    return p - (n.dot(p - a) / n2) * n;
  }
  Vector3 best = ClosestOnSegment(p, a, b);
  for (const Vector3& q : {ClosestOnSegment(p, b, c), ClosestOnSegment(p, c, a)}) {
    if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
  }
  return best;
}

}  // namespace

HullSurfacePoint NearestHullSurfacePoint(const ConvexHull& hull, const Vector3& p) {
  HullSurfacePoint out;
  // Inside iff below every face plane; the least deep plane is the nearest surface then.
  double highest = -std::numeric_limits<double>::infinity();
  Vector3 highest_normal = Vector3::UnitZ();
  for (const std::array<int, 3>& t : hull.triangles) {
    const Vector3& a = hull.vertices[static_cast<size_t>(t[0])];
    const Vector3 n = (hull.vertices[static_cast<size_t>(t[1])] - a)
                          .cross(hull.vertices[static_cast<size_t>(t[2])] - a)
                          .normalized();
    const double h = n.dot(p - a);
    if (h > highest) {
      highest = h;
      highest_normal = n;
    }
  }
  if (highest <= 0.0) {
    out.inside = true;
    out.distance = -highest;
    out.normal = highest_normal;
    out.point = p - highest * highest_normal;
    return out;
  }
  double best = std::numeric_limits<double>::infinity();
  for (const std::array<int, 3>& t : hull.triangles) {
    const Vector3 q = ClosestOnTriangle(p, hull.vertices[static_cast<size_t>(t[0])],
                                        hull.vertices[static_cast<size_t>(t[1])],
                                        hull.vertices[static_cast<size_t>(t[2])]);
    const double d = (p - q).squaredNorm();
    if (d < best) {
      best = d;
      out.point = q;
    }
  }
  out.distance = std::sqrt(best);
  out.normal = out.distance > 0.0 ? Vector3((p - out.point) / out.distance) : highest_normal;
  return out;
}

}  // namespace mcsp

#include "core/surface.h"

#include <cmath>
#include <sstream>
#include <utility>

namespace mcsp {

SurfaceFrame ComputeSurfaceFrame(const Isometry3& X_WB, const Surface& surface) {
  const Isometry3 X_WS = X_WB * surface.X_BS;
  return SurfaceFrame{X_WS.translation(), X_WS.linear().col(0), X_WS.linear().col(1),
                      X_WS.linear().col(2)};
}

namespace {

PolygonCheck Invalid(PolygonStatus status, std::string message) {
  return PolygonCheck{status, std::move(message)};
}

}  // namespace

const char* ToString(PolygonStatus s) {
  switch (s) {
    case PolygonStatus::kValid:
      return "valid";
    case PolygonStatus::kTooFewVertices:
      return "too few vertices";
    case PolygonStatus::kCoincidentVertices:
      return "coincident vertices";
    case PolygonStatus::kClockwise:
      return "clockwise";
    case PolygonStatus::kNotConvex:
      return "not convex";
    case PolygonStatus::kSelfIntersecting:
      return "self-intersecting";
    case PolygonStatus::kNoArea:
      return "no area";
    case PolygonStatus::kNotPlanar:
      return "not planar";
  }
  return "unknown";
}

PolygonCheck CheckConvexPolygon(const std::vector<Eigen::Vector2d>& polygon) {
  const size_t n = polygon.size();
  if (n < 3) {
    return Invalid(PolygonStatus::kTooFewVertices,
                   "a polygon needs at least 3 vertices, got " + std::to_string(n));
  }
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e = polygon[(i + 1) % n] - polygon[i];
    if (e.norm() < 1e-9) {
      return Invalid(
          PolygonStatus::kCoincidentVertices,
          "vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % n) + " coincide");
    }
  }
  if (PolygonArea(polygon) < 0.0) {
    return Invalid(PolygonStatus::kClockwise,
                   "vertices are clockwise; list them counter-clockwise");
  }
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e1 = polygon[(i + 1) % n] - polygon[i];
    const Eigen::Vector2d e2 = polygon[(i + 2) % n] - polygon[(i + 1) % n];
    const double turn = e1.x() * e2.y() - e1.y() * e2.x();
    if (turn <= 1e-12 * e1.norm() * e2.norm()) {
      return Invalid(PolygonStatus::kNotConvex,
                     "polygon is not strictly convex at vertex " + std::to_string((i + 1) % n));
    }
  }
  // Strictly left turns everywhere with positive area can still wind twice (a pentagram).
  double winding = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e1 = polygon[(i + 1) % n] - polygon[i];
    const Eigen::Vector2d e2 = polygon[(i + 2) % n] - polygon[(i + 1) % n];
    winding += std::atan2(e1.x() * e2.y() - e1.y() * e2.x(), e1.dot(e2));
  }
  if (winding > 2.0 * M_PI + 1e-6) {
    return Invalid(PolygonStatus::kSelfIntersecting,
                   "polygon winds more than once (self-intersecting)");
  }
  return {};
}

PolygonCheck SurfaceFromPoints(const std::vector<Vector3>& points_B, double tol, Isometry3* X_BS,
                               std::vector<Eigen::Vector2d>* polygon) {
  const size_t n = points_B.size();
  if (n < 3) {
    return Invalid(PolygonStatus::kTooFewVertices,
                   "a polygon needs at least 3 vertices, got " + std::to_string(n));
  }
  Vector3 centroid = Vector3::Zero();
  for (const Vector3& p : points_B) centroid += p;
  centroid /= static_cast<double>(n);
  // Newell's method: robust area-weighted normal of a (near-)planar polygon.
  Vector3 normal = Vector3::Zero();
  for (size_t i = 0; i < n; ++i) {
    const Vector3& a = points_B[i];
    const Vector3& b = points_B[(i + 1) % n];
    normal += (a - centroid).cross(b - centroid);
  }
  if (normal.norm() < 1e-12) {
    return Invalid(PolygonStatus::kNoArea, "points are collinear or enclose no area");
  }
  normal.normalize();
  for (size_t i = 0; i < n; ++i) {
    const double off = std::abs((points_B[i] - centroid).dot(normal));
    if (off > tol) {
      std::ostringstream msg;
      msg << "polygon is not planar: vertex " << i << " is " << off
          << " m off the mean plane (tolerance " << tol << " m)";
      return Invalid(PolygonStatus::kNotPlanar, msg.str());
    }
  }
  const Vector3 z = -normal;  // inward
  Vector3 x = points_B[1] - points_B[0];
  x -= x.dot(z) * z;
  if (x.norm() < 1e-12) {
    return Invalid(PolygonStatus::kCoincidentVertices, "vertices 0 and 1 coincide");
  }
  x.normalize();
  const Vector3 y = z.cross(x);
  Matrix3 R;
  R << x, y, z;
  *X_BS = MakeIsometry(R, centroid);
  // In the frame with z inward, outward-counter-clockwise points appear clockwise in (x, y)
  // (we look from inside); reverse them so the stored polygon is counter-clockwise.
  polygon->clear();
  for (size_t k = 0; k < n; ++k) {
    const Vector3 d = points_B[n - 1 - k] - centroid;
    polygon->emplace_back(d.dot(x), d.dot(y));
  }
  return CheckConvexPolygon(*polygon);
}

bool GlobMatch(const std::string& pattern, const std::string& name) {
  size_t p = 0, s = 0, star = std::string::npos, mark = 0;
  while (s < name.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == name[s])) {
      ++p;
      ++s;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = s;
    } else if (star != std::string::npos) {
      p = star + 1;
      s = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

double PolygonArea(const std::vector<Eigen::Vector2d>& polygon) {
  double twice = 0.0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

}  // namespace mcsp

#include "io/convex_hull_builder.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "core/error.h"

namespace mcsp {
namespace {

// Triangulated hull of the points by qhull, with the facet planes (unit normal n, offset d:
// n . x + d is the signed distance, positive outside).
struct QhullOutput {
  ConvexHull hull;
  std::vector<Vector3> normals;
  std::vector<double> offsets;
};

QhullOutput RunQhull(const std::vector<Vector3>& points, const std::string& where) {
  std::vector<coordT> coords;
  coords.reserve(3 * points.size());
  for (const Vector3& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  char* messages = nullptr;
  size_t messages_size = 0;
  FILE* err = open_memstream(&messages, &messages_size);
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, err);
  // Qt: triangulated facets. Default merging in 3-d keeps the facets clearly convex.
  char command[] = "qhull Qt";
  const int code = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False,
                                command, nullptr, err);
  QhullOutput out;
  if (code == 0) {
    std::map<int, int> index;  // qhull point id -> hull vertex
    auto vertex_of = [&](vertexT* v) {
      const int id = qh_pointid(qh, v->point);
      auto [it, added] = index.emplace(id, static_cast<int>(out.hull.vertices.size()));
      if (added) out.hull.vertices.push_back(points[static_cast<size_t>(id)]);
      return it->second;
    };
    facetT* facet;
    FORALLfacets {
      if (facet->upperdelaunay || qh_setsize(qh, facet->vertices) != 3) continue;
      std::array<int, 3> tri{};
      int k = 0;
      vertexT* vertex;
      vertexT** vertexp;
      FOREACHvertex_(facet->vertices) tri[static_cast<size_t>(k++)] = vertex_of(vertex);
      const Vector3 n(facet->normal[0], facet->normal[1], facet->normal[2]);
      const Vector3& a = out.hull.vertices[static_cast<size_t>(tri[0])];
      const Vector3 cross = (out.hull.vertices[static_cast<size_t>(tri[1])] - a)
                                .cross(out.hull.vertices[static_cast<size_t>(tri[2])] - a);
      if (cross.dot(n) < 0.0) std::swap(tri[1], tri[2]);
      out.hull.triangles.push_back(tri);
      out.normals.push_back(n);
      out.offsets.push_back(facet->offset);
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0;
  int totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  std::fclose(err);
  std::string text = messages ? std::string(messages, messages_size) : std::string();
  std::free(messages);
  if (code != 0) {
    // qhull's first line says what went wrong ("QH6154 ... initial simplex is flat").
    const size_t eol = text.find('\n');
    throw InputError(where + ": qhull cannot make the convex hull: " +
                     (text.empty() ? "error " + std::to_string(code) : text.substr(0, eol)));
  }
  return out;
}

// Four points spanning the most volume that are quick to find: the two farthest apart along
// the widest axis, the farthest from their line, the farthest from their plane.
std::vector<int> StartingTetrahedron(const std::vector<Vector3>& p) {
  Vector3 lo = p[0], hi = p[0];
  for (const Vector3& x : p) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  int i0 = 0, i1 = 0;
  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    if (p[static_cast<size_t>(i)][axis] < p[static_cast<size_t>(i0)][axis]) i0 = i;
    if (p[static_cast<size_t>(i)][axis] > p[static_cast<size_t>(i1)][axis]) i1 = i;
  }
  const Vector3 a = p[static_cast<size_t>(i0)];
  const Vector3 d = (p[static_cast<size_t>(i1)] - a).normalized();
  int i2 = 0;
  double best = -1.0;
  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    const Vector3 w = p[static_cast<size_t>(i)] - a;
    const double dist = (w - w.dot(d) * d).norm();
    if (dist > best) {
      best = dist;
      i2 = i;
    }
  }
  const Vector3 n = d.cross(p[static_cast<size_t>(i2)] - a).normalized();
  int i3 = 0;
  best = -1.0;
  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    const double dist = std::abs(n.dot(p[static_cast<size_t>(i)] - a));
    if (dist > best) {
      best = dist;
      i3 = i;
    }
  }
  return {i0, i1, i2, i3};
}

}  // namespace

double DistanceOutsideHull(const ConvexHull& hull, const Vector3& p) {
  const HullSurfacePoint q = NearestHullSurfacePoint(hull, p);
  return q.inside ? 0.0 : q.distance;
}

HullResult BuildConvexHull(const std::vector<Vector3>& input, const HullOptions& options,
                           const std::string& where) {
  MCSP_THROW_UNLESS(options.max_vertices >= 4 && options.max_vertices <= kMaxHullVertices,
                    where + ": hull vertex limit " + std::to_string(options.max_vertices) +
                        " is outside [4, " + std::to_string(kMaxHullVertices) + "]");
  HullResult result;
  result.input_points = static_cast<int>(input.size());
  MCSP_THROW_UNLESS(input.size() >= 3, where + ": " + std::to_string(input.size()) +
                                           " points are too few for a convex shape");
  for (const Vector3& p : input) {
    MCSP_THROW_UNLESS(p.allFinite(), where + ": a mesh point is not finite");
  }
  // Principal axes of the points: a flat set (a plane, a sheet) gets a thickness behind it,
  // along the least spread axis, and a set with no area is an error.
  Vector3 mean = Vector3::Zero();
  for (const Vector3& p : input) mean += p;
  mean /= static_cast<double>(input.size());
  Matrix3 cov = Matrix3::Zero();
  for (const Vector3& p : input) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Matrix3> eig(cov / static_cast<double>(input.size()));
  const Vector3 spread = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();  // ascending
  MCSP_THROW_UNLESS(spread(1) > 1e-9 * std::max(1.0, spread(2)),
                    where + ": the mesh's points lie on a line or a point; no convex shape");
  std::vector<Vector3> points = input;
  if (spread(0) < 1e-7 * spread(2)) {
    result.flat = true;
    const Vector3 normal = eig.eigenvectors().col(0);
    for (const Vector3& p : input) points.push_back(p - options.flat_thickness * normal);
  }

  QhullOutput full = RunQhull(points, where);
  result.full_hull_vertices = static_cast<int>(full.hull.vertices.size());
  if (result.full_hull_vertices <= options.max_vertices) {
    result.hull = std::move(full.hull);
    CheckConvexHull(result.hull, where);
    return result;
  }
  // Greedy insertion over the full hull's vertices (every mesh point lies inside their hull).
  const std::vector<Vector3>& candidates = full.hull.vertices;
  std::vector<int> kept = StartingTetrahedron(candidates);
  std::sort(kept.begin(), kept.end());
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  QhullOutput current;
  while (true) {
    std::vector<Vector3> subset;
    for (int i : kept) subset.push_back(candidates[static_cast<size_t>(i)]);
    current = RunQhull(subset, where);
    if (static_cast<int>(kept.size()) >= options.max_vertices) break;
    int farthest = -1;
    double farthest_distance = 0.0;
    for (int i = 0; i < static_cast<int>(candidates.size()); ++i) {
      double d = -std::numeric_limits<double>::infinity();
      for (size_t f = 0; f < current.normals.size(); ++f) {
        d = std::max(
            d, current.normals[f].dot(candidates[static_cast<size_t>(i)]) + current.offsets[f]);
      }
      if (d > farthest_distance) {
        farthest_distance = d;
        farthest = i;
      }
    }
    if (farthest < 0 || farthest_distance <= 1e-12) break;
    kept.push_back(farthest);
  }
  result.hull = std::move(current.hull);
  CheckConvexHull(result.hull, where);
  // The distance to a convex set is convex, so over the mesh it peaks at a full-hull vertex.
  for (const Vector3& p : candidates) {
    result.max_deviation = std::max(result.max_deviation, DistanceOutsideHull(result.hull, p));
  }
  return result;
}

}  // namespace mcsp

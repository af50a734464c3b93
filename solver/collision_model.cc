#include "solver/collision_model.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/kinematics.h"

namespace mcsp {
namespace {

using Shape = CollisionGeometry::Shape;

// GJK stops when an iteration improves the distance by less than this. Polytopes converge
// exactly anyway; for cylinders the default 1e-6 leaves witness points up to a millimetre off,
// which spoils the gradient and fails certification, while 1e-12 costs about twice the time.
constexpr double kGjkTolerance = 1e-12;
// Below this separation FCL's witness points may coincide and give no direction.
constexpr double kDegenerateDistance = 1e-9;
// Largest accepted gap between FCL's distance and the lower bound that certifies it (m).
constexpr double kCertifyTolerance = 1e-8;
// |u . axis| below this counts as perpendicular when naming the supporting feature.
constexpr double kTie = 1e-9;

struct Geometry {
  Shape shape = Shape::kBox;
  Vector3 size = Vector3::Zero();
  Isometry3 X_BG = Isometry3::Identity();
  std::shared_ptr<const ConvexHull> hull;  // kConvex
  // kConvex: distinct unit face normals in G, seeds of the search for the deepest direction,
  // and distinct edge directions in G, across which the overlap has a crease.
  std::vector<Vector3> face_normals;
  std::vector<Vector3> edge_directions;
  // kConvex: each edge of its triangles once, as vertex indices (lower first).
  std::vector<std::array<int, 2>> edges;
  std::shared_ptr<const fcl::CollisionGeometryd> fcl_shape;
  double bounding_radius = 0.0;  // about the geometry origin
};

// A geometry at its world pose.
struct Placed {
  const Geometry* g;
  Isometry3 X_WG;
};

// h(u) = max over the shape of u . p, for a unit u in world axes.
double SupportValue(const Placed& s, const Vector3& u) {
  const Vector3 v = s.X_WG.linear().transpose() * u;
  const double centre = u.dot(s.X_WG.translation());
  const Vector3& size = s.g->size;
  switch (s.g->shape) {
    case Shape::kBox:
      return centre + 0.5 * (size.x() * std::abs(v.x()) + size.y() * std::abs(v.y()) +
                             size.z() * std::abs(v.z()));
    case Shape::kCylinder:
      return centre + 0.5 * size.y() * std::abs(v.z()) +
             size.x() * std::sqrt(v.x() * v.x() + v.y() * v.y());
    case Shape::kSphere:
      return centre + size.x();
    case Shape::kConvex:
      return centre + HullSupport(*s.g->hull, v);
  }
  return centre;
}

// The set of points where the support is reached: a point (dim 0), a segment [a, b] (dim 1) or
// a face with centre a (dim 2), in world.
struct Feature {
  int dim = 0;
  Vector3 a = Vector3::Zero();
  Vector3 b = Vector3::Zero();
  Vector3 Centre() const { return dim == 1 ? Vector3(0.5 * (a + b)) : a; }
};

double SignOrZero(double x) { return std::abs(x) <= kTie ? 0.0 : (x > 0.0 ? 1.0 : -1.0); }

Feature SupportFeature(const Placed& s, const Vector3& u) {
  const Vector3 v = s.X_WG.linear().transpose() * u;
  const Vector3& size = s.g->size;
  Feature f;
  switch (s.g->shape) {
    case Shape::kBox: {
      const Vector3 half = 0.5 * size;
      Vector3 p(SignOrZero(v.x()) * half.x(), SignOrZero(v.y()) * half.y(),
                SignOrZero(v.z()) * half.z());
      int free_axis = -1;
      for (int i = 0; i < 3; ++i) {
        if (std::abs(v[i]) <= kTie) {
          ++f.dim;
          free_axis = i;
        }
      }
      if (f.dim == 1) {
        Vector3 q = p;
        p[free_axis] = -half[free_axis];
        q[free_axis] = half[free_axis];
        f.b = s.X_WG * q;
      }
      f.dim = std::min(f.dim, 2);
      f.a = s.X_WG * p;
      return f;
    }
    case Shape::kCylinder: {
      const double radius = size.x();
      const double half_length = 0.5 * size.y();
      const double rho = std::sqrt(v.x() * v.x() + v.y() * v.y());
      const double z = SignOrZero(v.z()) * half_length;
      if (rho <= kTie) {
        f.dim = 2;
        f.a = s.X_WG * Vector3(0.0, 0.0, z);
        return f;
      }
      const double x = radius * v.x() / rho;
      const double y = radius * v.y() / rho;
      if (std::abs(v.z()) > kTie) {
        f.a = s.X_WG * Vector3(x, y, z);
        return f;
      }
      f.dim = 1;
      f.a = s.X_WG * Vector3(x, y, -half_length);
      f.b = s.X_WG * Vector3(x, y, half_length);
      return f;
    }
    case Shape::kSphere:
      f.a = s.X_WG.translation() + size.x() * u;
      return f;
    case Shape::kConvex: {
      // The vertices within a tie of the maximum: one is a point, two an edge, more a face.
      const std::vector<Vector3>& vs = s.g->hull->vertices;
      const double top = HullSupport(*s.g->hull, v);
      const double tie = kTie * std::max(1.0, s.g->bounding_radius);
      int count = 0;
      Vector3 sum = Vector3::Zero();
      for (const Vector3& p : vs) {
        if (v.dot(p) < top - tie) continue;
        if (count == 0) f.a = p;
        if (count == 1) f.b = p;
        sum += p;
        ++count;
      }
      if (count >= 3) {
        f.dim = 2;
        f.a = s.X_WG * Vector3(sum / count);
      } else {
        f.dim = count - 1;
        f.a = s.X_WG * f.a;
        f.b = s.X_WG * f.b;
      }
      return f;
    }
  }
  return f;
}

// Closest points between segments [p0, p1] and [q0, q1].
std::pair<Vector3, Vector3> ClosestPointsOfSegments(const Vector3& p0, const Vector3& p1,
                                                    const Vector3& q0, const Vector3& q1) {
  const Vector3 d1 = p1 - p0;
  const Vector3 d2 = q1 - q0;
  const Vector3 r = p0 - q0;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const double f = d2.dot(r);
  double s = 0.0;
  double t = 0.0;
  if (a <= 1e-300 && e <= 1e-300) return {p0, q0};
  if (a <= 1e-300) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-300) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;
      // Parallel segments: any s works; the middle keeps the witness away from the ends.
      s = denom > 1e-12 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.5;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return {p0 + s * d1, q0 + t * d2};
}

// Overlap of the projections of A and B on the axis u (pointing from A towards B),
// h_A(u) + h_B(-u). Translating B by it along u separates the shapes, so for every u it bounds
// the penetration depth from above and, negated, the distance of separated shapes from below.
double Overlap(const Placed& A, const Placed& B, const Vector3& u) {
  return SupportValue(A, u) + SupportValue(B, -u);
}

// Witness points for the axis u: on A's supporting plane and B's, on one line along u, taken
// through the supporting feature that is a point when there is one, since that is where the
// contact is and where the rotation lever arms must be measured.
CollisionDistance FromAxis(const Placed& A, const Placed& B, const Vector3& u) {
  const double h_A = SupportValue(A, u);
  const double h_B = SupportValue(B, -u);
  CollisionDistance r;
  r.distance = -(h_A + h_B);
  r.normal_W = u;
  const Feature fa = SupportFeature(A, u);
  const Feature fb = SupportFeature(B, -u);
  if (fa.dim == 0) {
    r.p_WA = fa.a;
    r.p_WB = r.p_WA + r.distance * u;
  } else if (fb.dim == 0) {
    r.p_WB = fb.a;
    r.p_WA = r.p_WB - r.distance * u;
  } else {
    Vector3 x;
    if (fa.dim == 1 && fb.dim == 1) {
      const auto [pa, pb] = ClosestPointsOfSegments(fa.a, fa.b, fb.a, fb.b);
      x = 0.5 * (pa + pb);
    } else {
      x = 0.5 * (fa.Centre() + fb.Centre());
    }
    const Vector3 lateral = x - u.dot(x) * u;
    r.p_WA = lateral + h_A * u;
    r.p_WB = lateral - h_B * u;
  }
  return r;
}

// Directions whose overlap is likely minimal: the SAT axes (face normals and edge-edge
// directions, complete for two boxes), the radial directions of cylinders and the centre line.
void AddShapeAxes(const Placed& s, std::vector<Vector3>* faces, std::vector<Vector3>* edges) {
  const Matrix3 R = s.X_WG.linear();
  switch (s.g->shape) {
    case Shape::kBox:
      for (int i = 0; i < 3; ++i) {
        faces->push_back(R.col(i));
        edges->push_back(R.col(i));
      }
      break;
    case Shape::kCylinder:
      faces->push_back(R.col(2));
      edges->push_back(R.col(2));
      break;
    case Shape::kSphere:
      break;
    case Shape::kConvex:
      for (const Vector3& n : s.g->face_normals) faces->push_back(R * n);
      for (const Vector3& e : s.g->edge_directions) edges->push_back(R * e);
      break;
  }
}

void AddIfDirection(const Vector3& v, std::vector<Vector3>* out) {
  const double n = v.norm();
  if (n > 1e-9) out->push_back(v / n);
}

// Unit axes across which the overlap has a crease: box axes (u perpendicular to an edge) and
// cylinder axes (u perpendicular to the side). Optima with edge or side contact lie on a crease.
void AddCreaseAxes(const Placed& s, std::vector<Vector3>* axes) {
  const Matrix3 R = s.X_WG.linear();
  if (s.g->shape == Shape::kBox) {
    for (int i = 0; i < 3; ++i) axes->push_back(R.col(i));
  } else if (s.g->shape == Shape::kCylinder) {
    axes->push_back(R.col(2));
  } else if (s.g->shape == Shape::kConvex) {
    // The support vertex changes where u is perpendicular to an edge.
    for (const Vector3& e : s.g->edge_directions) axes->push_back(R * e);
  }
}

// Local search on the sphere of directions from u: each accepted step lowers the overlap, so
// the result stays an upper bound of the depth and only gets tighter. A plain pattern search
// stalls in the valleys along creases, so each round also tries to snap onto nearby creases and
// to slide along them.
void RefineAxis(const Placed& A, const Placed& B, Vector3* u, double* overlap) {
  std::vector<Vector3> creases;
  AddCreaseAxes(A, &creases);
  AddCreaseAxes(B, &creases);
  double step = 0.05;
  double phase = 0.0;
  int evaluations = 0;
  std::vector<Vector3> candidates;
  while (step > 1e-7 && evaluations < 1500) {
    const Vector3 t1 = u->unitOrthogonal();
    const Vector3 t2 = u->cross(t1);
    candidates.clear();
    for (const Vector3& e : creases) {
      const double off = u->dot(e);
      if (std::abs(off) > 4.0 * step) continue;
      const Vector3 on = *u - off * e;  // nearest direction on the crease
      const Vector3 along = e.cross(on);
      candidates.push_back(on + step * along);
      candidates.push_back(on - step * along);
      candidates.push_back(on);
    }
    for (int k = 0; k < 8; ++k) {
      const double angle = phase + k * (M_PI / 4.0);
      candidates.push_back(*u + step * (std::cos(angle) * t1 + std::sin(angle) * t2));
    }
    bool moved = false;
    for (const Vector3& c : candidates) {
      const double n = c.norm();
      if (n < 1e-12) continue;
      const Vector3 cu = c / n;
      const double o = Overlap(A, B, cu);
      ++evaluations;
      if (o < *overlap) {
        *overlap = o;
        *u = cu;
        moved = true;
        break;
      }
    }
    if (moved) {
      step = std::min(2.0 * step, 0.2);
    } else {
      step *= 0.5;
      phase += 0.4;  // a turning pattern finds valleys that lie between the eight directions
    }
  }
}

// A hull against a rim of a cylinder (the circle where its side meets a cap): the deepest
// direction of a contact there is the direction from the origin to the nearest point of the
// matching patch of the Minkowski difference hull - cylinder, which is what this adds (up to
// sign) for each hull vertex (patch: the vertex minus the circle) and each hull edge (the edge
// minus the circle). Among the hull's many creases the local search alone stalls short of
// these optima, which left the depth's derivative wrong by up to 5 near a rim. A patch whose
// nearest point is farther than `bound` (an overlap already found) cannot hold the optimum.
void AddRimSeeds(const Placed& cyl, const Placed& hull, double bound, std::vector<Vector3>* seeds) {
  const Matrix3 R = cyl.X_WG.linear();
  const Vector3 axis = R.col(2);
  const double radius = cyl.g->size.x();
  const double half = 0.5 * cyl.g->size.y();
  constexpr int kSamples = 16;
  constexpr double kSpacing = 2.0 * M_PI / kSamples;
  // |x(theta)| changes at most radius per radian, so a sampled minimum lies within this of
  // the true one.
  const double sampling_slack = radius * 0.5 * kSpacing;
  std::vector<Vector3> v_W;
  v_W.reserve(hull.g->hull->vertices.size());
  for (const Vector3& v : hull.g->hull->vertices) v_W.push_back(hull.X_WG * v);
  auto rim_offset = [&](double theta) {
    return Vector3(radius * (std::cos(theta) * R.col(0) + std::sin(theta) * R.col(1)));
  };
  std::array<Vector3, kSamples> ring;
  for (int k = 0; k < kSamples; ++k) ring[static_cast<size_t>(k)] = rim_offset(k * kSpacing);
  for (const double side : {-1.0, 1.0}) {
    const Vector3 c = cyl.X_WG.translation() + side * half * axis;
    for (const Vector3& v : v_W) {
      // The circle's point nearest to v is radially towards v's projection on its plane.
      const Vector3 w = v - c;
      const Vector3 radial = w - w.dot(axis) * axis;
      if (radial.norm() > 1e-12) AddIfDirection(w - radius * radial.normalized(), seeds);
    }
    for (const std::array<int, 2>& edge : hull.g->edges) {
      const Vector3 w0 = v_W[static_cast<size_t>(edge[0])] - c;
      const Vector3 e = v_W[static_cast<size_t>(edge[1])] - v_W[static_cast<size_t>(edge[0])];
      const double ee = e.squaredNorm();
      if (!(ee > 1e-18)) continue;
      // |w0 + s e - rim(theta)|: nearest s in closed form, theta by sampling then golden
      // section (the function of theta is smooth and has few minima).
      auto gap = [&](const Vector3& on_rim, Vector3* x) {
        const Vector3 w = w0 - on_rim;
        *x = w + std::clamp(-w.dot(e) / ee, 0.0, 1.0) * e;
        return x->norm();
      };
      Vector3 x;
      double best = std::numeric_limits<double>::infinity();
      int best_k = 0;
      for (int k = 0; k < kSamples; ++k) {
        const double g = gap(ring[static_cast<size_t>(k)], &x);
        if (g < best) {
          best = g;
          best_k = k;
        }
      }
      if (best - sampling_slack > bound) continue;
      double lo = (best_k - 1) * kSpacing;
      double hi = (best_k + 1) * kSpacing;
      const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
      double m1 = hi - ratio * (hi - lo);
      double m2 = lo + ratio * (hi - lo);
      double g1 = gap(rim_offset(m1), &x);
      double g2 = gap(rim_offset(m2), &x);
      while (hi - lo > 1e-9) {
        if (g1 < g2) {
          hi = m2;
          m2 = m1;
          g2 = g1;
          m1 = hi - ratio * (hi - lo);
          g1 = gap(rim_offset(m1), &x);
        } else {
          lo = m1;
          m1 = m2;
          g1 = g2;
          m2 = lo + ratio * (hi - lo);
          g2 = gap(rim_offset(m2), &x);
        }
      }
      gap(rim_offset(0.5 * (lo + hi)), &x);
      AddIfDirection(x, seeds);
    }
  }
}

// Signed distance as minus the smallest overlap over directions: exact for penetration (the
// penetration depth is the smallest overlap) and for separation (the distance is the largest
// gap), up to how well the search finds that optimum. Used where FCL's distance is missing or
// uncertified: penetrating, touching, or when both of FCL's GJKs failed their check.
CollisionDistance SearchDistance(const Placed& A, const Placed& B,
                                 const std::vector<Vector3>& extra_seeds) {
  std::vector<Vector3> seeds = extra_seeds;
  seeds.reserve(seeds.size() + 32);
  bool exact_sphere_normal = false;
  {
    fcl::CollisionRequestd request(4, true);
    request.gjk_solver_type = fcl::GST_LIBCCD;
    fcl::CollisionResultd result;
    try {
      fcl::collide(A.g->fcl_shape.get(), A.X_WG, B.g->fcl_shape.get(), B.X_WG, request, result);
    } catch (const std::exception&) {
      result.clear();  // the geometric seeds below still give a conservative answer
    }
    for (size_t i = 0; i < result.numContacts(); ++i) {
      AddIfDirection(result.getContact(i).normal, &seeds);
    }
    // FCL's sphere routines are closed forms, so their contact normal is already the optimum.
    // (Not for a hull: FCL answers sphere-convex with a general GJK method.)
    exact_sphere_normal = result.numContacts() > 0 &&
                          (A.g->shape == Shape::kSphere || B.g->shape == Shape::kSphere) &&
                          A.g->shape != Shape::kConvex && B.g->shape != Shape::kConvex;
  }
  AddIfDirection(B.X_WG.translation() - A.X_WG.translation(), &seeds);
  std::vector<Vector3> faces_a, edges_a, faces_b, edges_b;
  AddShapeAxes(A, &faces_a, &edges_a);
  AddShapeAxes(B, &faces_b, &edges_b);
  seeds.insert(seeds.end(), faces_a.begin(), faces_a.end());
  seeds.insert(seeds.end(), faces_b.begin(), faces_b.end());
  for (const Vector3& ea : edges_a) {
    for (const Vector3& eb : edges_b) AddIfDirection(ea.cross(eb), &seeds);
  }
  for (const auto& [cyl, other] : {std::pair(&A, &B), std::pair(&B, &A)}) {
    if (cyl->g->shape != Shape::kCylinder) continue;
    const Vector3 axis = cyl->X_WG.linear().col(2);
    const Vector3 w = other->X_WG.translation() - cyl->X_WG.translation();
    AddIfDirection(w - w.dot(axis) * axis, &seeds);
    // A hull's vertex against the cylinder's side: radially out of the axis towards it.
    if (other->g->shape == Shape::kConvex) {
      for (const Vector3& v : other->g->hull->vertices) {
        const Vector3 wv = other->X_WG * v - cyl->X_WG.translation();
        AddIfDirection(wv - wv.dot(axis) * axis, &seeds);
      }
    }
  }

  Vector3 best = Vector3::UnitZ();
  double best_overlap = std::numeric_limits<double>::infinity();
  auto try_seeds = [&](size_t from) {
    for (size_t i = from; i < seeds.size(); ++i) {
      for (const Vector3& u : {Vector3(seeds[i]), Vector3(-seeds[i])}) {
        const double o = Overlap(A, B, u);
        if (o < best_overlap) {
          best_overlap = o;
          best = u;
        }
      }
    }
  };
  try_seeds(0);
  for (const auto& [cyl, other] : {std::pair(&A, &B), std::pair(&B, &A)}) {
    if (cyl->g->shape != Shape::kCylinder || other->g->shape != Shape::kConvex) continue;
    const size_t from = seeds.size();
    AddRimSeeds(*cyl, *other, best_overlap, &seeds);
    try_seeds(from);
  }
  // Two polytopes (boxes, hulls) that no SAT axis separates intersect, and then the SAT
  // minimum (face normals of both, cross products of their edges) is the exact depth;
  // separated ones have their distance along a direction that is no SAT axis.
  auto polytope = [](const Placed& s) {
    return s.g->shape == Shape::kBox || s.g->shape == Shape::kConvex;
  };
  const bool sat_exact = polytope(A) && polytope(B) && best_overlap >= 0.0;
  const bool two_spheres = A.g->shape == Shape::kSphere && B.g->shape == Shape::kSphere;
  if (!sat_exact && !two_spheres && !exact_sphere_normal) {
    const bool hull = A.g->shape == Shape::kConvex || B.g->shape == Shape::kConvex;
    if (!hull) {
      RefineAxis(A, B, &best, &best_overlap);
    } else {
      // A hull's overlap has many creases and so several local minima: refine from the three
      // best distinct seeds and keep the lowest.
      std::vector<std::pair<double, Vector3>> ranked;
      for (const Vector3& s : seeds) {
        for (const Vector3& u : {Vector3(s), Vector3(-s)}) ranked.push_back({Overlap(A, B, u), u});
      }
      std::sort(ranked.begin(), ranked.end(),
                [](const auto& x, const auto& y) { return x.first < y.first; });
      int started = 0;
      std::vector<Vector3> starts;
      for (const auto& entry : ranked) {
        const double o = entry.first;
        const Vector3& u = entry.second;  // captured below, so not a structured binding
        if (started == 3) break;
        const bool near = std::any_of(starts.begin(), starts.end(),
                                      [&](const Vector3& v) { return v.dot(u) > 0.999; });
        if (near) continue;
        starts.push_back(u);
        ++started;
        Vector3 axis = u;
        double overlap = o;
        RefineAxis(A, B, &axis, &overlap);
        if (overlap < best_overlap) {
          best_overlap = overlap;
          best = axis;
        }
      }
    }
  }
  return FromAxis(A, B, best);
}

// FCL's separated distance with one GJK, certified: the witness points bound the distance from
// above, the gap of the projections along their direction bounds it from below, and the answer
// is accepted only when the two agree. Either GJK of FCL 0.7 returns non-minimal distances in
// some poses (libccd: boxes turned by 45 degrees, axis-aligned cylinders, errors of centimetres;
// GST_INDEP: about 1 in 200 random box-box poses, sub-millimetre), always caught by this test.
enum class FclAnswer { kCertified, kIntersecting, kUncertified };

FclAnswer CertifiedFclDistance(const Placed& A, const Placed& B, fcl::GJKSolverType solver,
                               CollisionDistance* out, std::vector<Vector3>* directions) {
  fcl::DistanceRequestd request(true, false, 0.0, 0.0, kGjkTolerance, solver);
  fcl::DistanceResultd result;
  try {
    fcl::distance(A.g->fcl_shape.get(), A.X_WG, B.g->fcl_shape.get(), B.X_WG, request, result);
  } catch (const std::exception&) {
    return FclAnswer::kUncertified;
  }
  const double d = result.min_distance;
  if (d < 0.0) return FclAnswer::kIntersecting;  // FCL says -1, without witness points
  if (!(d > kDegenerateDistance)) return FclAnswer::kUncertified;
  const Vector3 p_WA = result.nearest_points[0];
  const Vector3 p_WB = result.nearest_points[1];
  const Vector3 w = p_WB - p_WA;
  const double n = w.norm();
  if (!(n > kDegenerateDistance)) return FclAnswer::kUncertified;
  const Vector3 u = w / n;
  directions->push_back(u);
  const double gap = -Overlap(A, B, u);
  if (n - gap > kCertifyTolerance * (1.0 + n) || std::abs(n - d) > kCertifyTolerance * (1.0 + d)) {
    return FclAnswer::kUncertified;
  }
  out->distance = n;
  out->p_WA = p_WA;
  out->p_WB = p_WB;
  out->normal_W = u;
  return FclAnswer::kCertified;
}

// A sphere and a hull, exactly: through the point of the hull's surface nearest to the centre.
// Separated or not, the distance is the signed distance of the centre from the hull's surface
// minus the radius, along the line through that point.
CollisionDistance SphereHullDistance(const Placed& sphere, const Placed& hull, bool sphere_is_a) {
  const Vector3 c_W = sphere.X_WG.translation();
  const double radius = sphere.g->size.x();
  const HullSurfacePoint q = NearestHullSurfacePoint(*hull.g->hull, hull.X_WG.inverse() * c_W);
  const Vector3 u = hull.X_WG.linear() * q.normal;  // from the hull towards the sphere
  const Vector3 on_hull = hull.X_WG * q.point;
  CollisionDistance r;
  r.distance = (q.inside ? -q.distance : q.distance) - radius;
  const Vector3 on_sphere = c_W - radius * u;
  r.normal_W = sphere_is_a ? Vector3(-u) : u;
  r.p_WA = sphere_is_a ? on_sphere : on_hull;
  r.p_WB = sphere_is_a ? on_hull : on_sphere;
  return r;
}

CollisionDistance GeometryDistance(const Placed& A, const Placed& B) {
  if (A.g->shape == Shape::kSphere && B.g->shape == Shape::kConvex) {
    return SphereHullDistance(A, B, true);
  }
  if (A.g->shape == Shape::kConvex && B.g->shape == Shape::kSphere) {
    return SphereHullDistance(B, A, false);
  }
  // Unsigned queries on purpose: with enable_signed_distance FCL would run libccd's EPA, and
  // would also lose its closed forms for spheres. GST_INDEP first: libccd fails more often on
  // the axis-aligned and symmetric poses robots are usually put in.
  // An intersection found by GJK is final: the search below is right either way.
  CollisionDistance r;
  std::vector<Vector3> directions;
  const FclAnswer indep = CertifiedFclDistance(A, B, fcl::GST_INDEP, &r, &directions);
  if (indep == FclAnswer::kCertified) return r;
  if (indep == FclAnswer::kUncertified &&
      CertifiedFclDistance(A, B, fcl::GST_LIBCCD, &r, &directions) == FclAnswer::kCertified) {
    return r;
  }
  return SearchDistance(A, B, directions);
}

Geometry MakeGeometry(const CollisionGeometry& cg, const std::string& where) {
  Geometry g;
  g.shape = cg.shape;
  g.size = cg.size;
  g.X_BG = cg.X_BG;
  switch (cg.shape) {
    case Shape::kBox:
      MCSP_THROW_UNLESS(cg.size.minCoeff() > 0.0, where + ": box sides must be positive");
      g.fcl_shape = std::make_shared<fcl::Boxd>(cg.size.x(), cg.size.y(), cg.size.z());
      g.bounding_radius = BoundingRadius(cg);
      break;
    case Shape::kCylinder:
      MCSP_THROW_UNLESS(cg.size.x() > 0.0 && cg.size.y() > 0.0,
                        where + ": cylinder radius and length must be positive");
      g.fcl_shape = std::make_shared<fcl::Cylinderd>(cg.size.x(), cg.size.y());
      g.bounding_radius = BoundingRadius(cg);
      break;
    case Shape::kSphere:
      MCSP_THROW_UNLESS(cg.size.x() > 0.0, where + ": sphere radius must be positive");
      g.fcl_shape = std::make_shared<fcl::Sphered>(cg.size.x());
      g.bounding_radius = BoundingRadius(cg);
      break;
    case Shape::kConvex: {
      MCSP_THROW_UNLESS(cg.hull != nullptr, where + ": convex geometry without a hull");
      const std::string name = where + (cg.mesh.empty() ? "" : ", mesh '" + cg.mesh + "'");
      CheckConvexHull(*cg.hull, name);
      g.hull = cg.hull;
      g.bounding_radius = BoundingRadius(cg);
      auto vertices = std::make_shared<std::vector<fcl::Vector3d>>(cg.hull->vertices.begin(),
                                                                   cg.hull->vertices.end());
      auto faces = std::make_shared<std::vector<int>>();
      faces->reserve(4 * cg.hull->triangles.size());
      for (const std::array<int, 3>& t : cg.hull->triangles) {
        faces->push_back(3);
        faces->insert(faces->end(), t.begin(), t.end());
        const Vector3& a = cg.hull->vertices[static_cast<size_t>(t[0])];
        const Vector3 n = (cg.hull->vertices[static_cast<size_t>(t[1])] - a)
                              .cross(cg.hull->vertices[static_cast<size_t>(t[2])] - a)
                              .normalized();
        const bool known = std::any_of(g.face_normals.begin(), g.face_normals.end(),
                                       [&](const Vector3& m) { return m.dot(n) > 1.0 - 1e-9; });
        if (!known) g.face_normals.push_back(n);
        for (size_t k = 0; k < 3; ++k) {
          const Vector3 e = (cg.hull->vertices[static_cast<size_t>(t[(k + 1) % 3])] -
                             cg.hull->vertices[static_cast<size_t>(t[k])])
                                .normalized();
          const bool seen =
              std::any_of(g.edge_directions.begin(), g.edge_directions.end(),
                          [&](const Vector3& m) { return std::abs(m.dot(e)) > 1.0 - 1e-9; });
          if (!seen) g.edge_directions.push_back(e);
          g.edges.push_back({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])});
        }
      }
      std::sort(g.edges.begin(), g.edges.end());
      g.edges.erase(std::unique(g.edges.begin(), g.edges.end()), g.edges.end());
      try {
        g.fcl_shape = std::make_shared<fcl::Convexd>(
            vertices, static_cast<int>(cg.hull->triangles.size()), faces, true);
      } catch (const std::exception& e) {
        throw InputError(name + ": FCL refuses the hull: " + e.what());
      }
      break;
    }
  }
  return g;
}

CollisionPair Ordered(const CollisionPair& p) {
  return p.b < p.a ? CollisionPair{p.b, p.a, p.geometry_b, p.geometry_a} : p;
}

bool Listed(const std::vector<BodyPair>& list, const BodyRef& a, const BodyRef& b) {
  return std::any_of(list.begin(), list.end(), [&](const BodyPair& p) {
    return SameBodies(p, BodyPair{a, b});
  });
}

// Whether an exclusion (ordered like p) covers geometry pair (i, j) of p's bodies.
bool Covers(const CollisionPair& e, int i, int j) {
  return (e.geometry_a < 0 || e.geometry_a == i) && (e.geometry_b < 0 || e.geometry_b == j);
}

// Whether any geometry of one body overlaps any of the other (FCL's boolean test).
bool BodiesOverlap(const std::vector<Geometry>& ga, const Isometry3& X_WA,
                   const std::vector<Geometry>& gb, const Isometry3& X_WB) {
  fcl::CollisionRequestd request;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  for (const Geometry& a : ga) {
    for (const Geometry& b : gb) {
      fcl::CollisionResultd result;
      try {
        fcl::collide(a.fcl_shape.get(), Isometry3(X_WA * a.X_BG), b.fcl_shape.get(),
                     Isometry3(X_WB * b.X_BG), request, result);
      } catch (const std::exception&) {
        return true;  // undecided: treat as touching, which only drops the pair
      }
      if (result.isCollision()) return true;
    }
  }
  return false;
}

// A deterministic configuration of the robot's joints, uniform within their limits (unbounded
// joints within one turn); the root stays at the origin, which self pairs do not see.
Eigen::VectorXd SampleJoints(const RobotModel& m, std::mt19937* rng) {
  Eigen::VectorXd q = m.NeutralConfiguration();
  for (int b : m.moving_joint_bodies()) {
    const Joint& j = m.body(b).joint;
    const double lo = std::isfinite(j.limits.lower) ? j.limits.lower : -M_PI;
    const double hi = std::isfinite(j.limits.upper) ? j.limits.upper : M_PI;
    q[j.q_index] = std::uniform_real_distribution<double>(lo, hi)(*rng);
  }
  return q;
}

}  // namespace

std::string CollisionPairName(const RobotSystem& system, const CollisionPair& pair) {
  auto side = [&](const BodyRef& b, int g) {
    const RobotModel& m = system.robot(b.robot);
    const Body& body = m.body(b.body);
    std::string out = m.name() + "/" + body.name;
    if (g >= 0 && g < static_cast<int>(body.geometries.size())) {
      const std::string& name = body.geometries[static_cast<size_t>(g)].name;
      out += "[" + (name.empty() ? std::to_string(g) : name) + "]";
    }
    return out;
  };
  return side(pair.a, pair.geometry_a) + " - " + side(pair.b, pair.geometry_b);
}

struct CollisionModel::Impl {
  // geometries[robot][body]
  std::vector<std::vector<std::vector<Geometry>>> geometries;
  std::vector<CollisionPair> all_pairs;  // sorted, before exclusions
  std::vector<TouchingPair> touching;    // self pairs left out of all_pairs

  const std::vector<Geometry>* Find(const BodyRef& b) const {
    if (b.robot < 0 || b.robot >= static_cast<int>(geometries.size())) return nullptr;
    const auto& bodies = geometries[static_cast<size_t>(b.robot)];
    if (b.body < 0 || b.body >= static_cast<int>(bodies.size())) return nullptr;
    return &bodies[static_cast<size_t>(b.body)];
  }

  const std::vector<Geometry>& Require(const BodyRef& b) const {
    const std::vector<Geometry>* g = Find(b);
    MCSP_THROW_UNLESS(g != nullptr, "collision model: no body " + std::to_string(b.body) +
                                        " in robot " + std::to_string(b.robot));
    MCSP_THROW_UNLESS(!g->empty(), "collision model: body " + std::to_string(b.body) +
                                       " of robot " + std::to_string(b.robot) +
                                       " has no collision geometry");
    return *g;
  }
};

CollisionModel::CollisionModel(const RobotSystem& system) {
  auto impl = std::make_shared<Impl>();
  const int num_robots = system.num_robots();
  impl->geometries.resize(static_cast<size_t>(num_robots));
  for (int r = 0; r < num_robots; ++r) {
    const RobotModel& model = system.robot(r);
    auto& bodies = impl->geometries[static_cast<size_t>(r)];
    bodies.resize(static_cast<size_t>(model.num_bodies()));
    for (int b = 0; b < model.num_bodies(); ++b) {
      const Body& body = model.body(b);
      for (const CollisionGeometry& cg : body.geometries) {
        bodies[static_cast<size_t>(b)].push_back(
            MakeGeometry(cg, "robot '" + model.name() + "', body '" + body.name + "'"));
      }
    }
  }
  const CollisionRules& rules = system.collision_rules();
  auto has = [&](int r, int b) {
    return !impl->geometries[static_cast<size_t>(r)][static_cast<size_t>(b)].empty();
  };
  // Loop order produces pairs already sorted by (a, b).
  for (int r = 0; r < num_robots; ++r) {
    const RobotModel& model = system.robot(r);
    const bool env_r = model.kind() == RobotKind::kEnvironment;
    for (int i = 0; i < model.num_bodies(); ++i) {
      if (!has(r, i)) continue;
      if (!env_r) {
        for (int j = i + 1; j < model.num_bodies(); ++j) {
          if (has(r, j) && (!model.AreAdjacent(i, j) || Listed(rules.check, {r, i}, {r, j}))) {
            impl->all_pairs.push_back({{r, i}, {r, j}});
          }
        }
      }
      for (int r2 = r + 1; r2 < num_robots; ++r2) {
        const RobotModel& other = system.robot(r2);
        if (env_r && other.kind() == RobotKind::kEnvironment) continue;
        for (int j = 0; j < other.num_bodies(); ++j) {
          if (has(r2, j)) impl->all_pairs.push_back({{r, i}, {r2, j}});
        }
      }
    }
  }
  // Self pairs that touch at the neutral configuration or in every sampled one are parts
  // that overlap by design (a motor housing inside the next link's shell): no posture can
  // separate them, so checking them would only make every posture infeasible.
  for (int r = 0; r < num_robots; ++r) {
    const RobotModel& model = system.robot(r);
    if (model.num_joint_dofs() == 0) continue;
    std::vector<size_t> self;
    for (size_t k = 0; k < impl->all_pairs.size(); ++k) {
      if (impl->all_pairs[k].a.robot == r && impl->all_pairs[k].b.robot == r) self.push_back(k);
    }
    if (self.empty()) continue;
    RobotData data = model.MakeData();
    std::mt19937 rng(12345);
    std::vector<int> touching(self.size(), 0);
    std::vector<bool> at_neutral(self.size(), false);
    for (int sample = 0; sample <= kTouchSamples; ++sample) {
      const Eigen::VectorXd q =
          sample == 0 ? model.NeutralConfiguration() : SampleJoints(model, &rng);
      ForwardKinematics(model, q, &data);
      for (size_t i = 0; i < self.size(); ++i) {
        const CollisionPair& p = impl->all_pairs[self[i]];
        const bool hit = BodiesOverlap(*impl->Find(p.a), data.X_WB[static_cast<size_t>(p.a.body)],
                                       *impl->Find(p.b), data.X_WB[static_cast<size_t>(p.b.body)]);
        if (sample == 0) at_neutral[i] = hit;
        if (hit && sample > 0) ++touching[i];
      }
    }
    for (size_t i = 0; i < self.size(); ++i) {
      const CollisionPair& p = impl->all_pairs[self[i]];
      if ((at_neutral[i] || touching[i] == kTouchSamples) && !Listed(rules.check, p.a, p.b)) {
        impl->touching.push_back({impl->all_pairs[self[i]], at_neutral[i]
                                                                ? TouchingReason::kAtNeutral
                                                                : TouchingReason::kAlways});
      }
    }
  }
  auto is_touching = [&](const CollisionPair& p) {
    return std::any_of(impl->touching.begin(), impl->touching.end(),
                       [&](const TouchingPair& t) { return t.pair.a == p.a && t.pair.b == p.b; });
  };
  auto is_ignored = [&](const CollisionPair& p) { return Listed(rules.ignore, p.a, p.b); };
  impl->all_pairs.erase(
      std::remove_if(impl->all_pairs.begin(), impl->all_pairs.end(),
                     [&](const CollisionPair& p) { return is_touching(p) || is_ignored(p); }),
      impl->all_pairs.end());
  impl_ = std::move(impl);
}

const std::vector<TouchingPair>& CollisionModel::TouchingPairs() const { return impl_->touching; }

std::vector<CollisionPair> CollisionModel::Pairs(const CollisionPairOptions& options) const {
  std::vector<CollisionPair> excluded;
  excluded.reserve(options.excluded.size());
  for (const CollisionPair& p : options.excluded) excluded.push_back(Ordered(p));
  std::vector<CollisionPair> pairs;
  pairs.reserve(impl_->all_pairs.size());
  std::vector<const CollisionPair*> partial;
  for (const CollisionPair& p : impl_->all_pairs) {
    partial.clear();
    bool whole = false;
    for (const CollisionPair& e : excluded) {
      if (e.a != p.a || e.b != p.b) continue;
      if (e.geometry_a < 0 && e.geometry_b < 0) whole = true;
      partial.push_back(&e);
    }
    if (whole) continue;
    if (partial.empty()) {
      pairs.push_back(p);
      continue;
    }
    const int na = NumGeometries(p.a);
    const int nb = NumGeometries(p.b);
    for (int i = 0; i < na; ++i) {
      for (int j = 0; j < nb; ++j) {
        const bool skip = std::any_of(partial.begin(), partial.end(),
                                      [&](const CollisionPair* e) { return Covers(*e, i, j); });
        if (!skip) pairs.push_back({p.a, p.b, i, j});
      }
    }
  }
  return pairs;
}

CollisionDistance CollisionModel::Distance(const CollisionPair& pair, const Isometry3& X_WA,
                                           const Isometry3& X_WB) const {
  const std::vector<Geometry>& ga = impl_->Require(pair.a);
  const std::vector<Geometry>& gb = impl_->Require(pair.b);
  // Debian's FCL keeps its asserts, and a NaN pose trips one: whatever let it through, the
  // answer is a NaN distance, which every caller treats as a failed evaluation.
  if (!X_WA.matrix().allFinite() || !X_WB.matrix().allFinite()) {
    CollisionDistance nan;
    nan.distance = std::numeric_limits<double>::quiet_NaN();
    return nan;
  }
  auto in_range = [](int g, const std::vector<Geometry>& all) {
    return g < static_cast<int>(all.size());
  };
  MCSP_THROW_UNLESS(in_range(pair.geometry_a, ga) && in_range(pair.geometry_b, gb),
                    "collision model: pair names a geometry its body does not have");
  // The geometries of each side the pair covers: [begin, end).
  const size_t ia0 = pair.geometry_a < 0 ? 0 : static_cast<size_t>(pair.geometry_a);
  const size_t ia1 = pair.geometry_a < 0 ? ga.size() : ia0 + 1;
  const size_t ib0 = pair.geometry_b < 0 ? 0 : static_cast<size_t>(pair.geometry_b);
  const size_t ib1 = pair.geometry_b < 0 ? gb.size() : ib0 + 1;
  auto placed_a = [&](size_t i) { return Placed{&ga[i], X_WA * ga[i].X_BG}; };
  auto placed_b = [&](size_t j) { return Placed{&gb[j], X_WB * gb[j].X_BG}; };
  if (ia1 - ia0 == 1 && ib1 - ib0 == 1) return GeometryDistance(placed_a(ia0), placed_b(ib0));

  // Bounding spheres give a lower bound per geometry pair: start with the most promising pair,
  // then skip every pair whose bound cannot beat the best distance so far.
  auto lower_bound = [&](size_t i, size_t j) {
    const Vector3 c_a = X_WA * ga[i].X_BG.translation();
    const Vector3 c_b = X_WB * gb[j].X_BG.translation();
    return (c_b - c_a).norm() - ga[i].bounding_radius - gb[j].bounding_radius;
  };
  size_t first_i = ia0;
  size_t first_j = ib0;
  double first_bound = std::numeric_limits<double>::infinity();
  for (size_t i = ia0; i < ia1; ++i) {
    for (size_t j = ib0; j < ib1; ++j) {
      const double lb = lower_bound(i, j);
      if (lb < first_bound) {
        first_bound = lb;
        first_i = i;
        first_j = j;
      }
    }
  }
  CollisionDistance best = GeometryDistance(placed_a(first_i), placed_b(first_j));
  for (size_t i = ia0; i < ia1; ++i) {
    for (size_t j = ib0; j < ib1; ++j) {
      if ((i == first_i && j == first_j) || lower_bound(i, j) >= best.distance) continue;
      const CollisionDistance d = GeometryDistance(placed_a(i), placed_b(j));
      if (d.distance < best.distance) best = d;
    }
  }
  return best;
}

// What LowerBound leaves below the bounding spheres' gap, against rounding.
constexpr double kBoundSlack = 1e-9;

double CollisionModel::LowerBound(const CollisionPair& pair, const Isometry3& X_WA,
                                  const Isometry3& X_WB) const {
  const std::vector<Geometry>& ga = impl_->Require(pair.a);
  const std::vector<Geometry>& gb = impl_->Require(pair.b);
  if (!X_WA.matrix().allFinite() || !X_WB.matrix().allFinite())
    return std::numeric_limits<double>::quiet_NaN();
  const size_t ia0 = pair.geometry_a < 0 ? 0 : static_cast<size_t>(pair.geometry_a);
  const size_t ia1 = pair.geometry_a < 0 ? ga.size() : std::min(ga.size(), ia0 + 1);
  const size_t ib0 = pair.geometry_b < 0 ? 0 : static_cast<size_t>(pair.geometry_b);
  const size_t ib1 = pair.geometry_b < 0 ? gb.size() : std::min(gb.size(), ib0 + 1);
  double bound = std::numeric_limits<double>::infinity();
  for (size_t i = ia0; i < ia1; ++i) {
    const Vector3 c_a = X_WA * ga[i].X_BG.translation();
    for (size_t j = ib0; j < ib1; ++j) {
      const Vector3 c_b = X_WB * gb[j].X_BG.translation();
      bound = std::min(bound, (c_b - c_a).norm() - ga[i].bounding_radius - gb[j].bounding_radius);
    }
  }
  // Less a nanometre: for spheres the bound is the distance, and the two round differently.
  return bound - kBoundSlack;
}

bool CollisionModel::HasGeometry(const BodyRef& b) const { return NumGeometries(b) > 0; }

int CollisionModel::NumGeometries(const BodyRef& b) const {
  const std::vector<Geometry>* g = impl_->Find(b);
  return g == nullptr ? 0 : static_cast<int>(g->size());
}

}  // namespace mcsp

#include "core/surface_index.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mcsp {
namespace {

// Leaves hold at most this many surfaces: below it a scan is cheaper than more nodes.
constexpr int kLeafSize = 8;

}  // namespace

void Aabb::Extend(const Vector3& p) {
  if (lo.x() > hi.x()) {
    lo = hi = p;
    return;
  }
  lo = lo.cwiseMin(p);
  hi = hi.cwiseMax(p);
}

void Aabb::Extend(const Aabb& b) {
  if (b.lo.x() > b.hi.x()) return;
  Extend(b.lo);
  Extend(b.hi);
}

double Aabb::Distance(const Vector3& p) const {
  if (lo.x() > hi.x()) return std::numeric_limits<double>::infinity();
  const Vector3 outside = (lo - p).cwiseMax(p - hi).cwiseMax(Vector3::Zero());
  return outside.norm();
}

Aabb SurfaceBounds(const RobotSystem& system, int s, const SystemConfiguration& q) {
  const SurfaceFrame f = system.ComputeSurfaceFrameAt(s, q);
  Aabb box;
  box.Extend(f.o);
  for (const Eigen::Vector2d& v : system.surface(s).polygon)
    box.Extend(f.o + v.x() * f.x + v.y() * f.y);
  return box;
}

SurfaceIndex::SurfaceIndex(const RobotSystem& system) {
  bounds_.resize(static_cast<size_t>(system.num_surfaces()));
  // Environment robots have no joints: any configuration places their surfaces the same.
  SystemConfiguration q;
  for (int r = 0; r < system.num_robots(); ++r) q.push_back(system.robot(r).NeutralConfiguration());
  for (int s = 0; s < system.num_surfaces(); ++s) {
    if (system.robot(system.surface(s).robot).kind() != RobotKind::kEnvironment) continue;
    bounds_[static_cast<size_t>(s)] = SurfaceBounds(system, s, q);
    surfaces_.push_back(s);
  }
  order_ = surfaces_;
  if (!order_.empty()) Build(0, static_cast<int>(order_.size()));
}

// Splits at the median of the boxes' centres along the box's longest side: a balanced tree
// whatever the layout, built in O(n log^2 n).
int SurfaceIndex::Build(int begin, int end) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Aabb box;
  for (int i = begin; i < end; ++i)
    box.Extend(bounds_[static_cast<size_t>(order_[static_cast<size_t>(i)])]);
  nodes_[static_cast<size_t>(id)].box = box;
  if (end - begin <= kLeafSize) {
    nodes_[static_cast<size_t>(id)].begin = begin;
    nodes_[static_cast<size_t>(id)].end = end;
    return id;
  }
  int axis = 0;
  (box.hi - box.lo).maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  auto centre = [&](int s) {
    const Aabb& b = bounds_[static_cast<size_t>(s)];
    return b.lo[axis] + b.hi[axis];
  };
  // Ties broken by surface index, so that the tree does not depend on the library's sort.
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](int a, int b) {
                     const double ca = centre(a), cb = centre(b);
                     return ca < cb || (ca == cb && a < b);
                   });
  const int left = Build(begin, mid);
  const int right = Build(mid, end);
  nodes_[static_cast<size_t>(id)].left = left;
  nodes_[static_cast<size_t>(id)].right = right;
  return id;
}

std::vector<int> SurfaceIndex::Near(const Vector3& centre, double radius) const {
  if (nodes_.empty()) return {};
  // A NaN centre or radius bounds nothing: every surface stays a candidate.
  if (!centre.allFinite() || std::isnan(radius)) return surfaces_;
  std::vector<int> out;
  std::vector<int> stack = {0};
  while (!stack.empty()) {
    const Node& n = nodes_[static_cast<size_t>(stack.back())];
    stack.pop_back();
    if (n.box.Distance(centre) > radius) continue;
    if (n.left < 0) {
      for (int i = n.begin; i < n.end; ++i) {
        const int s = order_[static_cast<size_t>(i)];
        if (bounds_[static_cast<size_t>(s)].Distance(centre) <= radius) out.push_back(s);
      }
      continue;
    }
    stack.push_back(n.left);
    stack.push_back(n.right);
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool SurfaceIndex::Indexed(int surface) const {
  return std::binary_search(surfaces_.begin(), surfaces_.end(), surface);
}

const Aabb& SurfaceIndex::Bounds(int surface) const {
  static const Aabb kEmpty;
  if (surface < 0 || surface >= static_cast<int>(bounds_.size())) return kEmpty;
  return bounds_[static_cast<size_t>(surface)];
}

}  // namespace mcsp

// The environment's surfaces by where they are in the world: a tree of axis-aligned boxes around
// their contact polygons, so that "which surfaces could a contact reach from here" costs the
// logarithm of the environment's size plus the answer, not a test of every surface. A terrain of
// a thousand stepping stones offers each sole a thousand candidate pairs; the search asks this
// index for the few within a chain's length before it makes any query (issue 19).
//
// Environment robots have no joints, so their surfaces' world poses are fixed: the index is
// built once per system and is immutable (safe to share between threads).
#pragma once

#include <vector>

#include "core/robot_system.h"
#include "core/spatial.h"

namespace mcsp {

// An axis-aligned box; an empty one has lo > hi.
struct Aabb {
  Vector3 lo = Vector3::Constant(1.0);
  Vector3 hi = Vector3::Constant(-1.0);

  void Extend(const Vector3& p);
  void Extend(const Aabb& b);
  // Euclidean distance from p to the box: 0 inside it, +inf for an empty box. Never more than
  // the distance from p to anything inside the box.
  double Distance(const Vector3& p) const;
};

// The world box around surface s's polygon (its vertices on its plane) and its frame's origin
// at configuration q: a reach test may measure from either.
Aabb SurfaceBounds(const RobotSystem& system, int s, const SystemConfiguration& q);

class SurfaceIndex {
 public:
  // Every surface of the system's environment robots.
  explicit SurfaceIndex(const RobotSystem& system);

  // The indexed surfaces whose boxes come within radius of centre: every surface whose polygon
  // or origin does, maybe a few more; ascending surface index. All of them for a NaN radius or
  // a centre that is not finite.
  std::vector<int> Near(const Vector3& centre, double radius) const;

  bool Indexed(int surface) const;
  int size() const { return static_cast<int>(surfaces_.size()); }
  // The box of an indexed surface (an empty box otherwise).
  const Aabb& Bounds(int surface) const;

 private:
  struct Node {
    Aabb box;
    int left = -1, right = -1;  // children, or -1 for a leaf
    int begin = 0, end = 0;     // a leaf's range of order_
  };
  int Build(int begin, int end);

  std::vector<int> surfaces_;  // indexed surfaces, ascending
  std::vector<Aabb> bounds_;   // per system surface; empty for the unindexed ones
  std::vector<int> order_;     // surfaces_ permuted so that every node holds a range
  std::vector<Node> nodes_;    // nodes_[0] is the root when there are surfaces
};

}  // namespace mcsp

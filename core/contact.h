// Contact (r1, s1, r2, s2, x, y, theta), Definition 1 of the paper. Surfaces are identified by
// their index in RobotSystem::surfaces(); the ordering rules of Definition 1 make every contact
// situation have exactly one representation:
//   r1 is not an environment robot, r2 <= r1, and s2 < s1 when r1 == r2 (then the two surfaces
//   must be on different bodies).
// Environment robots are numbered before all others (the paper's robot 0 generalised to several
// environment pieces), so r2 <= r1 also keeps the environment in second place.
#pragma once

#include <ostream>
#include <tuple>

namespace mcsp {

// p_N4 of a contact: the pair of surfaces, without the placement.
struct SurfacePair {
  int r1 = -1, s1 = -1, r2 = -1, s2 = -1;

  friend bool operator<(const SurfacePair& a, const SurfacePair& b) {
    return std::tie(a.r1, a.s1, a.r2, a.s2) < std::tie(b.r1, b.s1, b.r2, b.s2);
  }
  friend bool operator==(const SurfacePair& a, const SurfacePair& b) {
    return std::tie(a.r1, a.s1, a.r2, a.s2) == std::tie(b.r1, b.s1, b.r2, b.s2);
  }
  friend bool operator!=(const SurfacePair& a, const SurfacePair& b) { return !(a == b); }
};

// Relative placement of surface s1's frame on surface s2's frame (Fig. 2): o1 sits at
// o2 + x x2 + y y2, x1 = cos(theta) x2 + sin(theta) y2 (equations (1)-(4) in
// contact_equations.h).
struct Placement {
  double x = 0.0, y = 0.0, theta = 0.0;
};

// The placement of s2 on s1 when s1 sits on s2 with placement p (used when a contact is given
// with its surfaces in the other order). theta is unchanged.
Placement SwappedPlacement(const Placement& p);

struct Contact {
  SurfacePair pair;
  Placement placement;
};

std::ostream& operator<<(std::ostream& os, const SurfacePair& p);

}  // namespace mcsp

#include "core/contact.h"

#include <cmath>

namespace mcsp {

Placement SwappedPlacement(const Placement& p) {
  // From (2)-(4): x1 = c x2 + s y2, y1 = s x2 - c y2, o1 - o2 = x x2 + y y2. Then
  // o2 - o1 = -(x x2 + y y2) has coordinates (-(x c + y s), -(x s - y c)) on (x1, y1), and
  // x2 = c x1 + s y1: the same angle (the in-plane map is a reflection, its own inverse).
  const double c = std::cos(p.theta);
  const double s = std::sin(p.theta);
  return Placement{-(p.x * c + p.y * s), -(p.x * s - p.y * c), p.theta};
}

std::ostream& operator<<(std::ostream& os, const SurfacePair& p) {
  return os << "(" << p.r1 << "," << p.s1 << "," << p.r2 << "," << p.s2 << ")";
}

}  // namespace mcsp

#include "coordinator/stance_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mcsp {

double StanceDistance(const Stance& a, const Stance& b, double rotation_scale) {
  if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    const Contact& ca = a.contacts()[i];
    const Contact& cb = b.contacts()[i];  // both sorted by pair
    if (ca.pair != cb.pair) return std::numeric_limits<double>::infinity();
    const double dtheta = std::remainder(ca.placement.theta - cb.placement.theta, 2.0 * M_PI);
    const double d = std::hypot(ca.placement.x - cb.placement.x, ca.placement.y - cb.placement.y) +
                     rotation_scale * std::abs(dtheta);
    worst = std::max(worst, d);
  }
  return worst;
}

}  // namespace mcsp

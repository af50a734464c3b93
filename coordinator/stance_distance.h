// DISTANCE on stances, which the paper leaves open (Algorithm 2). mcsp's choice:
//   DISTANCE(a, b) = +inf when a and b do not have the same surface pairs; otherwise the largest,
//   over their contacts, of |(x, y) - (x', y')| + rho |theta - theta'| (angle wrapped to
//   (-pi, pi]), with rho = PlannerOptions::rotation_scale (0.1 m/rad by default).
// A new stance is kept only if DISTANCE(sigma', V) > epsilon; the goal is reached when
// DISTANCE(sigma_goal, V) < delta.
#pragma once

#include "core/stance.h"

namespace mcsp {

double StanceDistance(const Stance& a, const Stance& b, double rotation_scale);

}  // namespace mcsp

#include "coordinator/query_fingerprint.h"

#include <cstring>

namespace mcsp {
namespace {

template <class T>
void Put(std::string* out, const T& v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out->append(b, sizeof(T));
}

void PutPair(std::string* out, const SurfacePair& p) {
  for (int v : {p.r1, p.s1, p.r2, p.s2}) Put(out, v);
}

void PutConfiguration(std::string* out, const SystemConfiguration& q) {
  Put(out, q.size());
  for (const Eigen::VectorXd& v : q) {
    Put(out, v.size());
    out->append(reinterpret_cast<const char*>(v.data()),
                static_cast<size_t>(v.size()) * sizeof(double));
  }
}

}  // namespace

std::string QueryFingerprint(const InverseStanceQuery& q) {
  std::string out;
  Put(&out, static_cast<int>(q.type));
  Put(&out, q.stance.size());
  for (const Contact& c : q.stance.contacts()) {
    PutPair(&out, c.pair);
    for (double v : {c.placement.x, c.placement.y, c.placement.theta}) Put(&out, v);
  }
  PutPair(&out, q.removed);
  PutPair(&out, q.added);
  Put(&out, q.persistent.size());
  for (const SurfacePair& p : q.persistent) PutPair(&out, p);
  Put(&out, q.component.size());
  for (int r : q.component) Put(&out, r);
  PutConfiguration(&out, q.warm_start);
  PutConfiguration(&out, q.goal);
  for (double v :
       {q.weights.joint, q.weights.base_position, q.weights.base_orientation,
        q.weights.surface_position, q.weights.surface_pull_limit, q.weights.surface_pull_reach})
    Put(&out, v);
  Put(&out, q.clearance.has_value());
  if (q.clearance) {
    PutPair(&out, q.clearance->pair);
    const Placement& p = q.clearance->placement;
    for (double v : {p.x, p.y, p.theta, q.clearance->gap}) Put(&out, v);
  }
  Put(&out, q.to_convergence);
  Put(&out, q.surface_targets.size());
  for (const SurfaceTarget& t : q.surface_targets) {
    Put(&out, t.surface);
    for (int i = 0; i < 3; ++i) Put(&out, t.point_W[i]);
  }
  return out;
}

}  // namespace mcsp

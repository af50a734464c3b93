#include "core/contact_component.h"

#include <algorithm>
#include <numeric>

namespace mcsp {

std::vector<std::vector<int>> ContactComponents(const RobotSystem& system, const Stance& stance) {
  std::vector<int> parent(static_cast<size_t>(system.num_robots()));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int r) {
    while (parent[static_cast<size_t>(r)] != r) r = parent[static_cast<size_t>(r)];
    return r;
  };
  for (const Contact& c : stance.contacts()) {
    if (system.robot(c.pair.r2).kind() == RobotKind::kEnvironment) continue;
    const int a = find(c.pair.r1), b = find(c.pair.r2);
    parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
  }
  std::vector<std::vector<int>> out;
  std::vector<int> slot(parent.size(), -1);
  for (int r = 0; r < system.num_robots(); ++r) {
    if (system.robot(r).kind() == RobotKind::kEnvironment) continue;
    const size_t root = static_cast<size_t>(find(r));
    if (slot[root] < 0) {
      slot[root] = static_cast<int>(out.size());
      out.emplace_back();
    }
    out[static_cast<size_t>(slot[root])].push_back(r);
  }
  return out;
}

std::vector<int> ComponentOf(const RobotSystem& system, const Stance& stance, int r) {
  for (auto& c : ContactComponents(system, stance)) {
    if (std::find(c.begin(), c.end(), r) != c.end()) return c;
  }
  return {};
}

}  // namespace mcsp

#include "core/adjacency.h"

#include <algorithm>

namespace mcsp {

Adjacency::Adjacency(std::vector<SurfacePair> candidates, std::vector<SurfacePair> persistent)
    : candidates_(std::move(candidates)), persistent_(std::move(persistent)) {
  std::sort(candidates_.begin(), candidates_.end());
  candidates_.erase(std::unique(candidates_.begin(), candidates_.end()), candidates_.end());
  std::sort(persistent_.begin(), persistent_.end());
}

bool Adjacency::IsPersistent(const SurfacePair& pair) const {
  return std::binary_search(persistent_.begin(), persistent_.end(), pair);
}

std::vector<SurfacePair> Adjacency::RemovableContacts(const Stance& sigma) const {
  std::vector<SurfacePair> out;
  for (const Contact& c : sigma.contacts()) {
    if (!IsPersistent(c.pair)) out.push_back(c.pair);
  }
  return out;
}

std::vector<Stance> Adjacency::Removals(const Stance& sigma) const {
  std::vector<Stance> out;
  for (const SurfacePair& p : RemovableContacts(sigma)) out.push_back(sigma.Without(p));
  return out;
}

std::vector<SurfacePair> Adjacency::AdditionClasses(const Stance& sigma) const {
  std::vector<SurfacePair> out;
  for (const SurfacePair& p : candidates_) {
    if (!sigma.Contains(p)) out.push_back(p);
  }
  return out;
}

}  // namespace mcsp

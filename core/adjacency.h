// Adjacency (Definition 3). Adj-(sigma): the stances with one contact of sigma removed.
// Adj+(sigma)/~sigma: one equivalence class cl_sigma(r1, s1, r2, s2) per candidate surface pair
// not yet in sigma; the placement (x, y, theta) inside a class is left to the solver.
#pragma once

#include <vector>

#include "core/stance.h"

namespace mcsp {

class Adjacency {
 public:
  // candidates: the surface pairs that may ever be in contact (RobotSystem::CandidatePairs()).
  // persistent: pairs that must never be removed once in contact (held grasps).
  Adjacency(std::vector<SurfacePair> candidates, std::vector<SurfacePair> persistent);

  // Contacts of sigma that may be removed: all but the persistent ones, in stance order.
  std::vector<SurfacePair> RemovableContacts(const Stance& sigma) const;
  // Adj-(sigma) restricted to removable contacts, in the same order.
  std::vector<Stance> Removals(const Stance& sigma) const;
  // Adj+(sigma)/~sigma: candidate pairs not in sigma, in candidate order.
  std::vector<SurfacePair> AdditionClasses(const Stance& sigma) const;

  bool IsPersistent(const SurfacePair& pair) const;
  const std::vector<SurfacePair>& candidates() const { return candidates_; }

 private:
  std::vector<SurfacePair> candidates_;  // sorted
  std::vector<SurfacePair> persistent_;  // sorted
};

}  // namespace mcsp

// Stance (Definition 2): a set of contacts in which every surface pair appears at most once.
// Contacts are kept sorted by surface pair, so two equal stances have equal contact lists and
// iteration order is deterministic.
#pragma once

#include <optional>
#include <vector>

#include "core/contact.h"

namespace mcsp {

class Stance {
 public:
  Stance() = default;
  // Throws InputError if two contacts share a surface pair.
  explicit Stance(std::vector<Contact> contacts);

  const std::vector<Contact>& contacts() const { return contacts_; }
  size_t size() const { return contacts_.size(); }
  bool empty() const { return contacts_.empty(); }

  bool Contains(const SurfacePair& pair) const;
  const Contact* Find(const SurfacePair& pair) const;
  // sigma ∪ {c}; throws InputError if c's pair is already in the stance.
  Stance With(const Contact& c) const;
  // sigma \ {c} for the contact with this pair; throws InputError if absent.
  Stance Without(const SurfacePair& pair) const;
  std::vector<SurfacePair> pairs() const;

 private:
  std::vector<Contact> contacts_;
};

}  // namespace mcsp

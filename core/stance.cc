#include "core/stance.h"

#include <algorithm>
#include <sstream>

#include "core/error.h"

namespace mcsp {
namespace {
bool ByPair(const Contact& a, const Contact& b) { return a.pair < b.pair; }
}  // namespace

Stance::Stance(std::vector<Contact> contacts) : contacts_(std::move(contacts)) {
  std::sort(contacts_.begin(), contacts_.end(), ByPair);
  for (size_t i = 1; i < contacts_.size(); ++i) {
    if (contacts_[i].pair == contacts_[i - 1].pair) {
      std::ostringstream msg;
      msg << "surface pair " << contacts_[i].pair << " appears twice in one stance";
      throw InputError(msg.str());
    }
  }
}

bool Stance::Contains(const SurfacePair& pair) const { return Find(pair) != nullptr; }

const Contact* Stance::Find(const SurfacePair& pair) const {
  auto it = std::lower_bound(contacts_.begin(), contacts_.end(), Contact{pair, {}}, ByPair);
  return (it != contacts_.end() && it->pair == pair) ? &*it : nullptr;
}

Stance Stance::With(const Contact& c) const {
  if (Contains(c.pair)) {
    std::ostringstream msg;
    msg << "surface pair " << c.pair << " is already in the stance";
    throw InputError(msg.str());
  }
  Stance out = *this;
  out.contacts_.insert(std::upper_bound(out.contacts_.begin(), out.contacts_.end(), c, ByPair), c);
  return out;
}

Stance Stance::Without(const SurfacePair& pair) const {
  Stance out = *this;
  auto it = std::lower_bound(out.contacts_.begin(), out.contacts_.end(), Contact{pair, {}}, ByPair);
  if (it == out.contacts_.end() || it->pair != pair) {
    std::ostringstream msg;
    msg << "surface pair " << pair << " is not in the stance";
    throw InputError(msg.str());
  }
  out.contacts_.erase(it);
  return out;
}

std::vector<SurfacePair> Stance::pairs() const {
  std::vector<SurfacePair> out;
  out.reserve(contacts_.size());
  for (const Contact& c : contacts_) out.push_back(c.pair);
  return out;
}

}  // namespace mcsp

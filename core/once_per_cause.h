// Saying a refusal once per cause: what a peer floods is logged the first time only. The memory
// of causes is bounded like everything a peer can grow: past the bound it starts again, and a
// cause may be said once more, which costs a line, not memory.
#pragma once

#include <cstddef>
#include <set>
#include <string>

namespace mcsp {

class OncePerCause {
 public:
  explicit OncePerCause(size_t max_causes = 1024) : max_causes_(max_causes) {}

  // True the first time `cause` is seen.
  bool First(const std::string& cause) {
    if (seen_.count(cause) > 0) return false;
    if (seen_.size() >= max_causes_) seen_.clear();
    seen_.insert(cause);
    return true;
  }

 private:
  size_t max_causes_;
  std::set<std::string> seen_;
};

}  // namespace mcsp

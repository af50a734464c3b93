#include "transport/recording/topic_selection.h"

#include <fnmatch.h>

namespace mcsp::transport {

bool TopicSelected(const std::vector<std::string>& globs, const std::string& topic) {
  if (globs.empty()) return true;
  for (const std::string& g : globs)
    if (fnmatch(g.c_str(), topic.c_str(), 0) == 0) return true;
  return false;
}

}  // namespace mcsp::transport

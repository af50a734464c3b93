// What mcsp-record and mcsp-replay share in reading their arguments: numbers (seconds, rates,
// ids) that must be whole and non-negative and the list of patterns after --topics.
#pragma once

#include <cstdlib>
#include <string>
#include <vector>

namespace mcsp::transport {

// True if `s` is a complete non-negative number.
inline bool ParseNonNegative(const std::string& s, double* out) {
  char* end = nullptr;
  *out = std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == '\0' && *out >= 0;
}

// The arguments after args[*i] up to the next option; *i ends on the last one taken.
inline std::vector<std::string> TakeValues(const std::vector<std::string>& args, size_t* i) {
  std::vector<std::string> out;
  while (*i + 1 < args.size() && args[*i + 1].rfind("-", 0) != 0) out.push_back(args[++*i]);
  return out;
}

}  // namespace mcsp::transport

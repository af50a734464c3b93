// What mcsp-record and mcsp-replay share in reading their arguments: numbers (seconds, rates,
// ids) that must be whole and non-negative, the list of patterns after --topics, and the check
// of the domain they join (tag and CYCLONEDDS_URI) before any DDS call.
#pragma once

#include <cstdlib>
#include <string>
#include <vector>

#include "transport/dds_configuration.h"
#include "transport/fleet_participant.h"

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

// Empty when the tag and the environment's Cyclone configuration are ones mcsp accepts, else
// what is wrong, as the commands report it.
inline std::string DomainProblem(const DomainOptions& domain) {
  if (std::string problem = TagProblem(domain.tag); !problem.empty()) return "--tag: " + problem;
  return EnvironmentConfigurationProblem();
}

}  // namespace mcsp::transport

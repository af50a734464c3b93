#include "transport/dds_domain.h"

#include <cstdlib>

#include "transport/dds_configuration.h"

namespace mcsp::transport {

DomainParticipant CreateDomainParticipant(const DomainOptions& options) {
  DomainParticipant dp;
  if (const std::string problem = TagProblem(options.tag); !problem.empty()) {
    throw TransportError("--tag: " + problem);  // the flag parsers say so first; this holds
  }
  if (const std::string problem = EnvironmentConfigurationProblem(); !problem.empty())
    throw TransportError(problem);  // the commands say so first, with their flags; this holds
  if (options.domain_id > 232) {
    throw TransportError("domain id " + std::to_string(options.domain_id) + " is not in 0..232");
  }
  if (!options.tag.empty()) {
    std::string config;
    if (const char* uri = std::getenv("CYCLONEDDS_URI"); uri && *uri) config = uri;
    if (!config.empty()) config += ",";
    config += "<Discovery><Tag>" + options.tag + "</Tag></Discovery>";
    dp.domain = dds_create_domain(options.domain_id, config.c_str());
    if (dp.domain < 0)
      throw TransportError(std::string("dds_create_domain: ") + dds_strretcode(dp.domain));
  }
  dp.participant = dds_create_participant(options.domain_id, nullptr, nullptr);
  if (dp.participant < 0) {
    const dds_return_t rc = dp.participant;
    if (dp.domain > 0) dds_delete(dp.domain);
    throw TransportError(std::string("dds_create_participant (check CYCLONEDDS_URI): ") +
                         dds_strretcode(rc));
  }
  return dp;
}

void DeleteDomainParticipant(const DomainParticipant& dp) {
  if (dp.participant > 0) dds_delete(dp.participant);
  if (dp.domain > 0) dds_delete(dp.domain);
}

std::string TagProblem(const std::string& tag) {
  if (tag.size() > kMaxTagLength) {
    return "a tag of " + std::to_string(tag.size()) + " characters; at most " +
           std::to_string(kMaxTagLength) + " are accepted";
  }
  for (const char c : tag) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    if (!ok) {
      return "a tag may hold only letters, digits, '.', '_' and '-' (it goes into Cyclone's "
             "XML configuration), not '" +
             std::string(1, c) + "'";
    }
  }
  return "";
}

}  // namespace mcsp::transport

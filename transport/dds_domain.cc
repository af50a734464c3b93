#include "transport/dds_domain.h"

#include <cstdlib>

namespace mcsp::transport {

DomainParticipant CreateDomainParticipant(const DomainOptions& options) {
  DomainParticipant dp;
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

}  // namespace mcsp::transport

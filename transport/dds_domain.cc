#include "transport/dds_domain.h"

#include <cstdlib>
#include <map>
#include <mutex>

#include "transport/dds_configuration.h"

namespace mcsp::transport {
namespace {

// Cyclone allows one domain entity per domain id in a process. Participants of one process on
// the same domain (tests, tools holding a reader and a writer side) share it, and it is
// deleted with the last of them; a second tag for a domain id already joined is an error, not
// a silent change of tag.
struct SharedDomain {
  dds_entity_t entity = 0;
  std::string tag;
  int users = 0;
};
std::mutex domains_mutex;
std::map<uint32_t, SharedDomain>& Domains() {
  static auto* domains = new std::map<uint32_t, SharedDomain>();  // never destroyed: exit-safe
  return *domains;
}

// One participant fewer on dp's domain; with domains_mutex held.
void ReleaseDomain(const DomainParticipant& dp) {
  if (dp.domain <= 0) return;
  auto it = Domains().find(dp.domain_id);
  if (it == Domains().end() || it->second.entity != dp.domain) return;
  if (--it->second.users == 0) {
    dds_delete(it->second.entity);
    Domains().erase(it);
  }
}

}  // namespace

DomainParticipant CreateDomainParticipant(const DomainOptions& options) {
  DomainParticipant dp;
  // The commands say so first, with their flags; this holds whoever calls.
  if (const ConfigurationCheck check = CheckDomain(options); !check.accepted())
    throw TransportError(check.message);
  if (options.domain_id > 232) {
    throw TransportError("domain id " + std::to_string(options.domain_id) + " is not in 0..232");
  }
  std::lock_guard<std::mutex> lock(domains_mutex);
  if (!options.tag.empty()) {
    SharedDomain& shared = Domains()[options.domain_id];
    if (shared.users == 0) {
      std::string config;
      if (const char* uri = std::getenv("CYCLONEDDS_URI"); uri && *uri) config = uri;
      if (!config.empty()) config += ",";
      config += "<Discovery><Tag>" + options.tag + "</Tag></Discovery>";
      const dds_entity_t domain = dds_create_domain(options.domain_id, config.c_str());
      if (domain < 0) {
        Domains().erase(options.domain_id);
        throw TransportError(std::string("dds_create_domain: ") + dds_strretcode(domain));
      }
      shared.entity = domain;
      shared.tag = options.tag;
    } else if (shared.tag != options.tag) {
      throw TransportError("domain " + std::to_string(options.domain_id) +
                           " is joined under the tag " + shared.tag +
                           " in this process already; one tag per domain id per process");
    }
    ++shared.users;
    dp.domain = shared.entity;
    dp.domain_id = options.domain_id;
  }
  dp.participant = dds_create_participant(options.domain_id, nullptr, nullptr);
  if (dp.participant < 0) {
    const dds_return_t rc = dp.participant;
    dp.participant = 0;
    ReleaseDomain(dp);
    throw TransportError(std::string("dds_create_participant (check CYCLONEDDS_URI): ") +
                         dds_strretcode(rc));
  }
  return dp;
}

void DeleteDomainParticipant(const DomainParticipant& dp) {
  if (dp.participant > 0) dds_delete(dp.participant);
  std::lock_guard<std::mutex> lock(domains_mutex);
  ReleaseDomain(dp);
}

}  // namespace mcsp::transport

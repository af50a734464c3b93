// What the test's stand-alone DDS applications share: joining domain 0 under the test's
// discovery tag (on top of CYCLONEDDS_URI) and waiting for a reader to match a writer.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

#include "dds/dds.h"

namespace probe {

inline int Fail(const char* program, const char* what, dds_return_t rc) {
  std::fprintf(stderr, "%s: %s: %s\n", program, what, dds_strretcode(rc));
  return 1;
}

// The domain (its handle in *domain, to delete last) and a participant in it; negative on error.
inline dds_entity_t JoinTagged(const char* tag, dds_entity_t* domain) {
  std::string config;
  if (const char* uri = std::getenv("CYCLONEDDS_URI")) config = std::string(uri) + ",";
  config += std::string("<Discovery><Tag>") + tag + "</Tag></Discovery>";
  *domain = dds_create_domain(0, config.c_str());
  if (*domain < 0) return *domain;
  return dds_create_participant(0, nullptr, nullptr);
}

// Up to 10 s for a reader: the tests' readiness is a matched status, never a sleep.
inline bool WaitMatched(dds_entity_t writer) {
  for (int i = 0; i < 1000; ++i) {
    dds_publication_matched_status_t st;
    if (dds_get_publication_matched_status(writer, &st) == DDS_RETCODE_OK && st.current_count > 0)
      return true;
    dds_sleepfor(DDS_MSECS(10));
  }
  return false;
}

}  // namespace probe

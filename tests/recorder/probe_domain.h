// What the test's stand-alone DDS applications share: their arguments, joining domain 0 under
// the test's discovery tag, and waiting for a reader to match a writer.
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

struct Session {
  dds_entity_t domain = 0, participant = 0;  // delete the participant, then the domain
  int count = 0;
};

// Takes the arguments `TAG COUNT` and joins domain 0 under that tag (on top of CYCLONEDDS_URI).
// 0 on success, otherwise the exit code, after saying why on stderr.
inline int Start(int argc, char** argv, const char* program, Session* s) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s TAG COUNT\n", program);
    return 2;
  }
  s->count = std::atoi(argv[2]);
  std::string config;
  if (const char* uri = std::getenv("CYCLONEDDS_URI")) config = std::string(uri) + ",";
  config += std::string("<Discovery><Tag>") + argv[1] + "</Tag></Discovery>";
  s->domain = dds_create_domain(0, config.c_str());
  if (s->domain < 0) return Fail(program, "dds_create_domain", s->domain);
  s->participant = dds_create_participant(0, nullptr, nullptr);
  if (s->participant < 0) return Fail(program, "dds_create_participant", s->participant);
  return 0;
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

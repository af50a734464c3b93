// A DDS application whose samples no exclusive-ownership reader can all keep: two writers of
// probe/owned with EXCLUSIVE ownership, strengths 2 and 1, write the same instance. The stronger
// writes once, so it owns the instance in every reader; then the weaker writes COUNT samples,
// which each reader drops on arrival and counts as lost (SAMPLE_LOST). mcsp-record's reader of
// exclusive writers is one such reader, so the test can see it report the loss.
//   rival_writers TAG COUNT
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "dds/dds.h"
#include "probe_domain.h"
#include "probe_types.h"

namespace {

int Fail(const char* what, dds_return_t rc) { return probe::Fail("rival_writers", what, rc); }
using probe::WaitMatched;

dds_entity_t Writer(dds_entity_t pp, dds_entity_t topic, int32_t strength) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_ownership(q, DDS_OWNERSHIP_EXCLUSIVE);
  dds_qset_ownership_strength(q, strength);
  const dds_entity_t w = dds_create_writer(pp, topic, q, nullptr);
  dds_delete_qos(q);
  return w;
}

}  // namespace

int main(int argc, char** argv) {
  probe::Session session;
  if (const int rc = probe::Start(argc, argv, "rival_writers", &session)) return rc;
  const dds_entity_t domain = session.domain, pp = session.participant;
  const int count = session.count;
  const dds_entity_t topic =
      dds_create_topic(pp, &probe_Settings_desc, "probe/owned", nullptr, nullptr);
  if (topic < 0) return Fail("dds_create_topic", topic);
  const dds_entity_t strong = Writer(pp, topic, 2), weak = Writer(pp, topic, 1);
  for (dds_entity_t w : {strong, weak})
    if (w < 0) return Fail("dds_create_writer", w);
  if (!WaitMatched(strong) || !WaitMatched(weak)) {
    std::fprintf(stderr, "rival_writers: no reader within 10 s\n");
    return 1;
  }
  char owner[] = "owner";
  probe_Settings s{7, owner, 1.0};
  if (const dds_return_t rc = dds_write(strong, &s); rc < 0) return Fail("dds_write", rc);
  // Acknowledged: every reader holds the strong writer's sample before the weak one's arrive.
  if (const dds_return_t rc = dds_wait_for_acks(strong, DDS_SECS(10)); rc < 0)
    return Fail("dds_wait_for_acks", rc);
  char rival[] = "rival";
  for (int i = 0; i < count; ++i) {
    probe_Settings r{7, rival, 0.5 * i};
    if (const dds_return_t rc = dds_write(weak, &r); rc < 0) return Fail("dds_write", rc);
  }
  dds_wait_for_acks(weak, DDS_SECS(10));
  dds_delete(pp);
  dds_delete(domain);
  return 0;
}

// A DDS application that is not mcsp: publishes samples of tests/recorder/probe_types.idl on
// topics probe/reading, probe/settings, probe/camera and probe/health, disposes one instance,
// and exits once its readers have acknowledged everything. Its only reader in the tests is
// mcsp-record, which knows none of these types and learns them through type discovery.
//   probe_publisher TAG COUNT
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "dds/dds.h"
#include "probe_domain.h"
#include "probe_types.h"

namespace {

int Fail(const char* what, dds_return_t rc) { return probe::Fail("probe_publisher", what, rc); }
using probe::WaitMatched;

}  // namespace

int main(int argc, char** argv) {
  probe::Session session;
  if (const int rc = probe::Start(argc, argv, "probe_publisher", &session)) return rc;
  const dds_entity_t domain = session.domain, pp = session.participant;
  const int count = session.count;
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
  const dds_entity_t rt = dds_create_topic(pp, &probe_Reading_desc, "probe/reading", q, nullptr);
  const dds_entity_t st = dds_create_topic(pp, &probe_Settings_desc, "probe/settings", q, nullptr);
  const dds_entity_t ct = dds_create_topic(pp, &probe_Camera_desc, "probe/camera", q, nullptr);
  const dds_entity_t ht = dds_create_topic(pp, &probe_Health_desc, "probe/health", q, nullptr);
  for (dds_entity_t t : {rt, st, ct, ht})
    if (t < 0) return Fail("dds_create_topic", t);
  const dds_entity_t rw = dds_create_writer(pp, rt, nullptr, nullptr);
  const dds_entity_t sw = dds_create_writer(pp, st, nullptr, nullptr);
  const dds_entity_t cw = dds_create_writer(pp, ct, nullptr, nullptr);
  const dds_entity_t hw = dds_create_writer(pp, ht, nullptr, nullptr);
  for (dds_entity_t w : {rw, sw, cw, hw})
    if (w < 0) return Fail("dds_create_writer", w);
  dds_delete_qos(q);
  if (!WaitMatched(rw) || !WaitMatched(sw) || !WaitMatched(cw) || !WaitMatched(hw)) {
    std::fprintf(stderr, "probe_publisher: no reader within 10 s\n");
    return 1;
  }

  char site[] = "lab-7";
  char name[] = "warming up";
  char note1[] = "first";
  char note2[] = "second, longer note";
  char* notes[] = {note1, note2};
  probe_geometry_Point points[5] = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {0, 0, 1}, {2, 2, 2}};
  for (int i = 0; i < count; ++i) {
    probe_Reading r;
    std::memset(&r, 0, sizeof r);
    r.sensor = static_cast<uint32_t>(i % 3);
    r.site = site;
    std::snprintf(r.label, sizeof r.label, "label %d", i);
    r.phase = static_cast<probe_Mode>(i % 3);
    r.body._d = r.phase;
    if (r.phase == probe_IDLE)
      r.body._u.count = i;
    else if (r.phase == probe_RUNNING)
      r.body._u.name = name;
    else
      r.body._u.code = -0.5 * i;
    r.route._length = r.route._maximum = static_cast<uint32_t>(i % 4);
    r.route._buffer = points;
    int32_t ids[] = {i, i + 1};
    r.ids._length = r.ids._maximum = 2;
    r.ids._buffer = ids;
    for (int k = 0; k < 3; ++k) r.offset[k] = 0.1 * k + i;
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 3; ++b) r.matrix[a][b] = a * 10 + b + i;
    r.notes._length = r.notes._maximum = static_cast<uint32_t>(i % 3);
    r.notes._buffer = notes;
    r.ok = i % 2 == 0;
    for (int k = 0; k < 4; ++k) r.raw[k] = static_cast<uint8_t>(i + k);
    r.s = static_cast<int16_t>(-i);
    r.us = static_cast<uint16_t>(i);
    r.ll = -1000000000000LL * i;
    r.ull = 1000000000000ULL * i;
    r.f = 1.5f * i;
    r.c = static_cast<char>('a' + i % 26);
    if (const dds_return_t rc = dds_write(rw, &r); rc < 0) return Fail("dds_write reading", rc);

    char label[32];
    std::snprintf(label, sizeof label, "setting %d", i);
    probe_Settings s{i % 2, label, 0.25 * i};
    if (const dds_return_t rc = dds_write(sw, &s); rc < 0) return Fail("dds_write settings", rc);

    char model[] = "pinhole";
    probe_Camera c;
    std::memset(&c, 0, sizeof c);
    c.parent.serial = i;
    c.parent.model = model;
    c.frustum._length = c.frustum._maximum = static_cast<uint32_t>(i % 5);
    c.frustum._buffer = points;
    c.fps = 30.0f;
    if (const dds_return_t rc = dds_write(cw, &c); rc < 0) return Fail("dds_write camera", rc);

    probe_Health h{i % 2,
                   static_cast<probe_Flags>(i % 2 ? probe_READY : probe_BUSY | probe_BROKEN)};
    if (const dds_return_t rc = dds_write(hw, &h); rc < 0) return Fail("dds_write health", rc);
    dds_sleepfor(DDS_MSECS(5));
  }
  probe_Reading key;
  std::memset(&key, 0, sizeof key);
  key.sensor = 1;
  key.site = site;
  if (const dds_return_t rc = dds_dispose(rw, &key); rc < 0) return Fail("dds_dispose", rc);
  for (dds_entity_t w : {rw, sw, cw, hw}) dds_wait_for_acks(w, DDS_SECS(10));
  dds_delete(pp);
  dds_delete(domain);
  return 0;
}

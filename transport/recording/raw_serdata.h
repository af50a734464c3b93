// The one file that touches Cyclone's ddsi serdata/sertype interfaces (dds/ddsi/*, which changed
// after 0.10): the bytes of a sample taken with dds_takecdr, and the reverse, publishing
// recorded bytes unchanged through dds_forwardcdr with the recorded source timestamp.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "dds/dds.h"

struct ddsi_serdata;

namespace mcsp::transport {

// The serialized sample as received: the RTPS SerializedPayload with its 4-byte encapsulation
// header (the MCAP "cdr" encoding). Does not release the sample.
std::string SerializedBytes(const ddsi_serdata* sample);
bool IsKeyOnly(const ddsi_serdata* sample);
// The serialized key of the sample's instance, in the form of a key-only sample.
std::string KeyBytes(const ddsi_serdata* sample);

void ReleaseSample(ddsi_serdata* sample);

enum class ForwardKind {
  kWrite,
  kWriteDispose,  // a sample and a dispose of its instance (dds_writedispose)
  // A key-only dispose, sent as dispose and unregister together: a reader cannot tell a plain
  // dispose from the dispose an autodisposing writer sends when it unregisters, and the latter
  // is what ends an instance on the reader's side (a later dispose by another writer then shows
  // as a new sample, as it did when recorded).
  kDispose,
  kUnregister,
};

// Publishes `bytes` (a full sample, or only the key for kDispose and kUnregister) on `writer`
// with `source_time_ns` as its source timestamp. Cyclone converts the bytes to the writer's
// type and checks them on the way (corrupt CDR is refused with an error code).
dds_return_t ForwardSerialized(dds_entity_t writer, std::string_view bytes, ForwardKind kind,
                               int64_t source_time_ns);

}  // namespace mcsp::transport

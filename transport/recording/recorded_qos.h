// A DDS writer's QoS as MCAP channel metadata ("dds.qos.*" keys, readable text), and back, so
// that a replay publishes with the QoS that was recorded. Also how the recorder subscribes to a
// writer: a reader whose QoS matches that writer and no other kind of writer.
#pragma once

#include <string>
#include <tuple>
#include <vector>

#include "dds/dds.h"
#include "transport/mcap/records.h"

namespace mcsp::transport {

// Every policy the QoS sets (Cyclone's DCPSPublication QoS sets all of a writer's).
mcap::StringMap QosToMetadata(const dds_qos_t* qos);

// A writer QoS (for dds_delete_qos) and the publisher's partitions from channel metadata.
// Keys it does not know are ignored; a known key with a bad value throws std::runtime_error
// naming the key.
struct ReplayQos {
  dds_qos_t* writer = nullptr;
  std::vector<std::string> partitions;
};
ReplayQos QosFromMetadata(const mcap::StringMap& metadata);

// The recorder reads each writer with a reader of its kind: reliable for reliable writers and
// best-effort for best-effort ones (a reliable reader does not match a best-effort writer),
// transient-local for durable writers (to get their history), and the writer's ownership kind
// (readers only match writers of equal ownership). Readers of different kinds overlap (a
// best-effort reader also matches reliable writers), so each sample is kept only from the
// reader of its writer's kind.
struct ReaderKind {
  dds_reliability_kind_t reliability = DDS_RELIABILITY_RELIABLE;
  bool durable = false;
  dds_ownership_kind_t ownership = DDS_OWNERSHIP_SHARED;
  friend bool operator<(const ReaderKind& a, const ReaderKind& b) {
    return std::tie(a.reliability, a.durable, a.ownership) <
           std::tie(b.reliability, b.durable, b.ownership);
  }
  friend bool operator==(const ReaderKind& a, const ReaderKind& b) { return !(a < b) && !(b < a); }
  std::string Name() const;
};
ReaderKind ReaderKindFor(const dds_qos_t* writer_qos);
// Keep-all, unlimited, infinite deadline and lease, any latency budget, the representations
// its type allows: nothing about it can refuse a writer of its kind.
dds_qos_t* RecorderReaderQos(const ReaderKind& kind);

}  // namespace mcsp::transport

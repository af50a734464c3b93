// mcsp-record's engine: joins a domain, learns every writer through the DCPSPublication built-in
// topic, subscribes to each with a reader of its kind (recorded_qos.h) and writes every sample
// as it was received (serialized CDR, byte for byte) into an MCAP file: one schema per type
// (omgidl text), one channel per topic, type and writer QoS, a sample-info record after each
// message (writer, instance state), key-only samples (dispose, unregister) as private records,
// losses as they are reported, and metadata about the run and every participant and writer.
// mcsp's own types come compiled in; other types are learnt through type discovery.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "transport/fleet_participant.h"  // DomainOptions

namespace mcsp::transport {

struct RecorderOptions {
  std::string output;
  DomainOptions domain;
  std::vector<std::string> topic_globs;  // shell patterns on topic names; empty: every topic
  double duration_s = 0;                 // 0: until stopped
  double flush_interval_s = 1.0;  // a hard kill loses at most about this much of the recording
  uint64_t chunk_size = 1u << 20;
};

struct RecorderTotals {
  uint64_t messages = 0;
  uint64_t key_samples = 0;
  uint64_t lost = 0;
  uint64_t rejected = 0;
  uint64_t writers = 0;
  uint64_t topics = 0;
};

class Recorder {
 public:
  // Creates the file and joins the domain; throws TransportError or mcap::McapError.
  Recorder(const RecorderOptions& options, std::ostream& log);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Records until *stop becomes true or the duration has passed, then writes the summary.
  RecorderTotals Run(const std::atomic<bool>* stop);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mcsp::transport

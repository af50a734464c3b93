// mcsp-replay's engine: publishes the samples of a recording into a domain and tag (by default
// the recorded domain with a tag of its own, never the recorded one), with the QoS recorded in
// each channel's metadata, one writer per recorded writer, each sample's bytes unchanged and
// its recorded source timestamp, at the recorded pace scaled by a rate. Disposes and
// unregistrations are replayed as such. Types come from mcsp's compiled-in descriptors or from
// the descriptors the recording carries.
#pragma once

#include <atomic>
#include <limits>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "transport/fleet_participant.h"  // DomainOptions

namespace mcsp::transport {

struct ReplayOptions {
  std::string input;
  DomainOptions domain;
  bool domain_given = false, tag_given = false;  // otherwise: recorded domain, "<tag>-replay"
  double rate = 1.0;                             // 2: twice as fast
  double start_s = 0;  // window, in seconds from the recording's first sample
  double end_s = std::numeric_limits<double>::infinity();
  std::vector<std::string> topic_globs;  // empty: every topic
  // Before the first sample, up to this long for every writer to have min_readers readers.
  double wait_for_readers_s = 2.0;
  int min_readers = 1;
  // Publish even where a live fleet runs (a participant other than ours writes worker status,
  // scenarios, requests or results on the domain and tag): its workers would solve the
  // recorded requests again. Without it such a replay is refused.
  bool force = false;
};

struct ReplayTotals {
  uint64_t samples = 0;  // published (data, disposes, unregistrations)
  uint64_t refused = 0;  // that Cyclone would not publish (logged)
  uint64_t writers = 0;
  double max_late_s = 0;  // the worst delay behind the schedule
};

class Replayer {
 public:
  // Reads the recording and prepares topics and writers; throws mcap::McapError for a bad
  // file, TransportError for DDS failures, std::runtime_error for a recording it cannot play.
  Replayer(const ReplayOptions& options, std::ostream& log);
  ~Replayer();
  Replayer(const Replayer&) = delete;
  Replayer& operator=(const Replayer&) = delete;

  ReplayTotals Run(const std::atomic<bool>* stop);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mcsp::transport

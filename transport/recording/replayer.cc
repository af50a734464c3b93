#include "transport/recording/replayer.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>

#include "dds/dds.h"
#include "transport/dds_domain.h"
#include "transport/fleet_types.h"
#include "transport/mcap/recording_file.h"
#include "transport/recording/descriptor_codec.h"
#include "transport/recording/raw_serdata.h"
#include "transport/recording/recorded_qos.h"
#include "transport/recording/topic_selection.h"

namespace mcsp::transport {
namespace {

// Whether an encapsulation identifier (the first two bytes of a serialized sample) is one of
// XCDR2's: CDR2, D_CDR2 or PL_CDR2, either byte order (DDS-XTypes 7.6.3.1.2).
bool IsXcdr2(std::string_view encapsulation) {
  return encapsulation.size() >= 2 && encapsulation[0] == 0 &&
         static_cast<unsigned char>(encapsulation[1]) >= 0x06 &&
         static_cast<unsigned char>(encapsulation[1]) <= 0x0b;
}

void Check(dds_return_t rc, const std::string& what) {
  if (rc < 0) throw TransportError(what + ": " + dds_strretcode(rc));
}

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

}  // namespace

struct Replayer::Impl {
  struct Topic {
    dds_entity_t topic = 0;
    std::unique_ptr<OwnedDescriptor> descriptor;  // when not compiled in
  };
  struct Writer {
    dds_entity_t writer = 0;
    std::string topic;
    bool delivered_once = false;  // its first sample acknowledged by the matched readers
  };

  ReplayOptions options;
  std::ostream& log;
  mcap::Recording rec;
  DomainParticipant dp;
  std::map<std::pair<std::string, std::string>, Topic> topics;  // name, type
  std::map<std::string, dds_entity_t> publishers;               // by partitions
  std::map<std::pair<uint16_t, std::array<uint8_t, 16>>, Writer> writers;
  std::vector<std::pair<const mcap::RecordedSample*, Writer*>> plan;  // what to send, in order
  // The encapsulation identifier (first 2 bytes) of each channel's data samples.
  std::map<uint16_t, std::string> data_encoding;
  std::set<std::string> reencoded_keys;  // topics, said once

  Impl(const ReplayOptions& o, std::ostream& l) : options(o), log(l) {}

  bool Wanted(const std::string& topic) const { return TopicSelected(options.topic_globs, topic); }

  std::string TypeOf(const mcap::Channel& c) const {
    if (auto it = c.metadata.find("dds.type_name"); it != c.metadata.end()) return it->second;
    if (auto it = rec.schemas.find(c.schema_id); it != rec.schemas.end()) return it->second.name;
    return "";
  }

  Topic& TopicFor(const mcap::Channel& c) {
    const std::string type = TypeOf(c);
    auto [it, fresh] = topics.try_emplace({c.topic, type});
    Topic& t = it->second;
    if (!fresh) return t;
    const dds_topic_descriptor_t* desc = FleetDescriptor(type);
    if (!desc) {
      auto a = rec.attachments.find(type + ".descriptor");
      if (type.empty() || a == rec.attachments.end())
        throw std::runtime_error(options.input + ": channel " + std::to_string(c.id) + " (" +
                                 c.topic + ", type '" + type +
                                 "') cannot be replayed: the recording has no descriptor of its "
                                 "type and mcsp was not built with it");
      t.descriptor =
          std::make_unique<OwnedDescriptor>(a->second, options.input + ": attachment " + a->first);
      desc = t.descriptor->get();
    }
    t.topic = dds_create_topic(dp.participant, desc, c.topic.c_str(), nullptr, nullptr);
    Check(t.topic, "dds_create_topic " + c.topic + " (" + type + ")");
    return t;
  }

  dds_entity_t PublisherFor(const std::vector<std::string>& partitions) {
    const std::string key = Join(partitions);
    auto [it, fresh] = publishers.try_emplace(key, 0);
    if (!fresh) return it->second;
    dds_qos_t* q = dds_create_qos();
    if (!partitions.empty()) {
      std::vector<const char*> names;
      for (const std::string& p : partitions) names.push_back(p.c_str());
      dds_qset_partition(q, static_cast<uint32_t>(names.size()), names.data());
    }
    it->second = dds_create_publisher(dp.participant, q, nullptr);
    dds_delete_qos(q);
    Check(it->second, "dds_create_publisher");
    return it->second;
  }

  Writer* WriterFor(const mcap::RecordedSample& s) {
    const std::array<uint8_t, 16> guid =
        s.has_info ? s.info.writer_guid : std::array<uint8_t, 16>{};
    auto [it, fresh] = writers.try_emplace({s.channel_id, guid});
    Writer& w = it->second;
    if (!fresh) return &w;
    const mcap::Channel& c = rec.channels.at(s.channel_id);
    Topic& t = TopicFor(c);
    ReplayQos q;
    try {
      q = QosFromMetadata(c.metadata);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(options.input + ": channel " + std::to_string(c.id) + " (" +
                               c.topic + "): " + e.what());
    }
    w.topic = c.topic;
    w.writer = dds_create_writer(PublisherFor(q.partitions), t.topic, q.writer, nullptr);
    dds_delete_qos(q.writer);
    Check(w.writer, "dds_create_writer " + c.topic);
    return &w;
  }

  void Prepare() {
    rec = mcap::LoadRecording(options.input);
    const mcap::StringMap* run = rec.FindMetadata("mcsp.recording");
    auto recorded = [&](const char* key) -> std::string {
      if (!run) return "";
      auto it = run->find(key);
      return it == run->end() ? "" : it->second;
    };
    if (!options.domain_given && !recorded("domain").empty())
      options.domain.domain_id = static_cast<uint32_t>(std::stoul(recorded("domain")));
    if (!options.tag_given)
      options.domain.tag = (recorded("tag").empty() ? "mcsp" : recorded("tag")) + "-replay";
    dp = CreateDomainParticipant(options.domain);

    if (rec.samples.empty()) return;
    const uint64_t t0 = rec.samples.front().log_time;
    const double start = options.start_s, end = options.end_s;
    for (const mcap::RecordedSample& s : rec.samples) {
      const double at = static_cast<double>(s.log_time - t0) * 1e-9;
      if (at < start || at > end) continue;
      const mcap::Channel& c = rec.channels.at(s.channel_id);
      if (!Wanted(c.topic)) continue;
      if (c.message_encoding != "cdr")
        throw std::runtime_error(options.input + ": channel " + std::to_string(c.id) + " (" +
                                 c.topic + ") has message encoding '" + c.message_encoding +
                                 "', not cdr");
      // A key-only sample of an alive instance says nothing to replay.
      if (s.key_only && s.info.instance_state == DDS_IST_ALIVE) continue;
      if (!s.key_only && s.data.size() >= 4)
        data_encoding.try_emplace(s.channel_id, std::string(s.data.substr(0, 2)));
      plan.emplace_back(&s, WriterFor(s));
    }
  }

  // A participant other than ours that writes one of the fleet's own topics: a coordinator or
  // a worker, live on this domain and tag. Watches discovery for `seconds` (and no longer than
  // it takes to find one); empty if none showed up.
  std::string LiveFleetWriter(double seconds, const std::atomic<bool>* stop) {
    const dds_entity_t reader =
        dds_create_reader(dp.participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
    Check(reader, "dds_create_reader DCPSPublication");
    dds_guid_t own;
    Check(dds_get_guid(dp.participant, &own), "dds_get_guid");
    const std::set<std::string> fleet = {"mcsp/scenario", "mcsp/solve_request", "mcsp/solve_result",
                                         "mcsp/worker_status"};
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    std::string found;
    while (found.empty() && std::chrono::steady_clock::now() < until && !(stop && *stop)) {
      void* buf[16] = {nullptr};
      dds_sample_info_t info[16];
      const dds_return_t n = dds_take(reader, buf, info, 16, 16);
      for (int i = 0; i < n; ++i) {
        const auto* ep = static_cast<const dds_builtintopic_endpoint_t*>(buf[i]);
        if (!info[i].valid_data || !ep->topic_name || fleet.count(ep->topic_name) == 0) continue;
        // Our own participant's prefix: the replay's writers are not a fleet.
        if (std::memcmp(ep->participant_key.v, own.v, 12) == 0) continue;
        found = ep->topic_name;
      }
      if (n > 0) dds_return_loan(reader, buf, n);
      if (found.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    dds_delete(reader);
    return found;
  }

  void WaitForReaders(const std::atomic<bool>* stop) {
    const auto until = std::chrono::steady_clock::now() +
                       std::chrono::duration<double>(options.wait_for_readers_s);
    for (;;) {
      int unmatched = 0;
      for (auto& [k, w] : writers) {
        dds_publication_matched_status_t st{};
        dds_get_publication_matched_status(w.writer, &st);
        if (st.current_count < static_cast<uint32_t>(options.min_readers)) ++unmatched;
      }
      if (unmatched == 0) return;
      if (std::chrono::steady_clock::now() >= until || (stop && *stop)) {
        log << "mcsp-replay: " << unmatched << " of " << writers.size()
            << " writers have fewer than " << options.min_readers << " readers; replaying anyway\n";
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
};

Replayer::Replayer(const ReplayOptions& options, std::ostream& log)
    : impl_(std::make_unique<Impl>(options, log)) {
  if (!(options.rate > 0) || !std::isfinite(options.rate))
    throw std::runtime_error("the rate must be a positive number");
  try {
    impl_->Prepare();
  } catch (...) {
    DeleteDomainParticipant(impl_->dp);
    throw;
  }
}

Replayer::~Replayer() { DeleteDomainParticipant(impl_->dp); }

ReplayTotals Replayer::Run(const std::atomic<bool>* stop) {
  Impl& m = *impl_;
  ReplayTotals totals;
  totals.writers = m.writers.size();
  m.log << "mcsp-replay: " << m.plan.size() << " samples on " << m.writers.size()
        << " writers into domain " << m.options.domain.domain_id << " tag '" << m.options.domain.tag
        << "' at rate " << m.options.rate << "\n";
  m.log.flush();
  if (m.plan.empty()) return totals;
  m.WaitForReaders(stop);
  // Discovery has had the readers' wait, and has half a second more, to show a live fleet.
  if (!m.options.force) {
    const std::string topic = m.LiveFleetWriter(0.5, stop);
    if (!topic.empty())
      throw std::runtime_error(
          "domain " + std::to_string(m.options.domain.domain_id) + " tag '" + m.options.domain.tag +
          "' has a live fleet (another participant writes " + topic +
          "): its workers would solve the recorded requests again; replay into it with "
          "--force, or under another --tag");
  }

  using Clock = std::chrono::steady_clock;
  auto start = Clock::now();
  const uint64_t base = m.plan.front().first->log_time;
  for (const auto& [s, w] : m.plan) {
    if (stop && *stop) break;
    const auto due =
        start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                    static_cast<double>(s->log_time - base) * 1e-9 / m.options.rate));
    // Sleep in short steps so that a stop request is seen promptly.
    for (auto now = Clock::now(); now < due && !(stop && *stop); now = Clock::now())
      std::this_thread::sleep_for(
          std::min<Clock::duration>(due - now, std::chrono::milliseconds(50)));
    if (stop && *stop) break;
    totals.max_late_s =
        std::max(totals.max_late_s, std::chrono::duration<double>(Clock::now() - due).count());
    ForwardKind kind = ForwardKind::kWrite;
    if (s->key_only)
      kind = s->info.instance_state == DDS_IST_NOT_ALIVE_DISPOSED ? ForwardKind::kDispose
                                                                  : ForwardKind::kUnregister;
    else if (s->has_info && s->info.dispose_follows)
      kind = ForwardKind::kWriteDispose;
    dds_return_t rc =
        ForwardSerialized(w->writer, s->data, kind, static_cast<int64_t>(s->publish_time));
    // Cyclone 0.10 sends the key-only samples of a derived @appendable type under another
    // encapsulation identifier than its data (CDR2 or PL_CDR2 instead of D_CDR2) and then
    // refuses to take such a key back; the key's bytes are the same under the identifier of the
    // type's data samples when both are XCDR2. An XCDR1 type's keys (CDR2 beside CDR data) are
    // laid out differently (8-byte members align to 8, not 4), so they are never relabelled.
    if (rc < 0 && s->key_only) {
      auto enc = m.data_encoding.find(s->channel_id);
      if (enc != m.data_encoding.end() && s->data.size() >= 4 &&
          s->data.substr(0, 2) != enc->second && IsXcdr2(s->data) && IsXcdr2(enc->second)) {
        std::string key(s->data);
        key.replace(0, 2, enc->second);
        rc = ForwardSerialized(w->writer, key, kind, static_cast<int64_t>(s->publish_time));
        if (rc >= 0 && m.reencoded_keys.insert(w->topic).second)
          m.log << "mcsp-replay: " << w->topic
                << ": key-only samples re-sent under the encapsulation of its data samples\n";
      }
    }
    if (rc < 0) {
      if (++totals.refused <= 10)
        m.log << "mcsp-replay: " << w->topic << " sample " << s->sequence
              << " refused: " << dds_strretcode(rc) << "\n";
    } else {
      ++totals.samples;
      // A writer matched to a reader is not yet known to that reader: what it writes before
      // then reaches the reader only by repair, and a keep-last history may already have
      // replaced it. Waiting once, on each writer's first sample, for the readers' acks closes
      // that window; the schedule moves by the wait, keeping the recorded spacing.
      if (!w->delivered_once) {
        w->delivered_once = true;
        const auto before = Clock::now();
        dds_wait_for_acks(w->writer, DDS_SECS(2));
        start += Clock::now() - before;
      }
    }
  }
  // Reliable writers hand over what readers have not acknowledged yet before they go.
  for (auto& [k, w] : m.writers) dds_wait_for_acks(w.writer, DDS_SECS(5));
  m.log << "mcsp-replay: published " << totals.samples << " samples, " << totals.refused
        << " refused, at most " << totals.max_late_s * 1e3 << " ms behind schedule\n";
  return totals;
}

}  // namespace mcsp::transport

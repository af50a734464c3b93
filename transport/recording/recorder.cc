#include "transport/recording/recorder.h"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <map>
#include <memory>
#include <set>

#include "dds/dds.h"
#include "dds/version.h"
#include "transport/dds_domain.h"
#include "transport/fleet_types.h"
#include "transport/mcap/private_records.h"
#include "transport/mcap/writer.h"
#include "transport/recording/descriptor_codec.h"
#include "transport/recording/fleet_idl_text.h"
#include "transport/recording/idl_from_types.h"
#include "transport/recording/raw_serdata.h"
#include "transport/recording/recorded_qos.h"
#include "transport/recording/topic_selection.h"

namespace mcsp::transport {
namespace {

void Check(dds_return_t rc, const std::string& what) {
  if (rc < 0) throw TransportError(what + ": " + dds_strretcode(rc));
}

std::string GuidText(const dds_guid_t& g) {
  static const char* d = "0123456789abcdef";
  std::string s;
  for (int i = 0; i < 16; ++i) {
    if (i == 4 || i == 8 || i == 12) s += ':';
    s += d[g.v[i] >> 4];
    s += d[g.v[i] & 15];
  }
  return s;
}

std::string Prop(const dds_qos_t* q, const char* name) {
  char* v = nullptr;
  std::string out;
  if (q && dds_qget_prop(q, name, &v) && v) out = v;
  dds_free(v);
  return out;
}

std::string HostName() {
  char buf[256] = {0};
  gethostname(buf, sizeof buf - 1);
  return buf;
}

const char* RejectReason(dds_sample_rejected_status_kind k) {
  switch (k) {
    case DDS_REJECTED_BY_INSTANCES_LIMIT:
      return "instances limit";
    case DDS_REJECTED_BY_SAMPLES_LIMIT:
      return "samples limit";
    case DDS_REJECTED_BY_SAMPLES_PER_INSTANCE_LIMIT:
      return "samples per instance limit";
    default:
      return "";
  }
}

}  // namespace

struct Recorder::Impl {
  struct Reader;
  struct Topic {
    std::string name, type_name;
    dds_entity_t topic = 0;
    // Schema and descriptor go into the file with the topic's first writer, so that topics
    // subscribed in advance but never written leave no trace.
    std::string idl;  // empty: no IDL text could be made
    std::string descriptor;
    bool announced = false;
    uint16_t schema_id = 0;  // 0: no schema
    std::map<ReaderKind, Reader*> readers;
  };
  struct Reader {
    Topic* topic = nullptr;
    ReaderKind kind;
    dds_entity_t reader = 0, readcond = 0;
  };
  struct Writer {
    std::string guid_text;
    std::array<uint8_t, 16> guid{};
    Topic* topic = nullptr;
    ReaderKind kind;
    uint16_t channel = 0;
    bool left = false;
  };

  RecorderOptions options;
  std::ostream& log;
  std::unique_ptr<mcap::Writer> file;
  DomainParticipant dp;
  dds_guid_t self{};
  dds_entity_t subscriber = 0, waitset = 0;
  dds_entity_t publications = 0, publications_cond = 0;
  dds_entity_t participants = 0, participants_cond = 0;
  std::map<std::pair<std::string, std::string>, std::unique_ptr<Topic>> topics;  // name, type
  std::vector<std::unique_ptr<Reader>> readers;
  std::map<std::string, Writer> writers;               // by GUID
  std::map<dds_instance_handle_t, Writer*> by_handle;  // publication handles seen
  std::set<std::pair<std::string, std::string>> unrecordable;
  std::map<uint16_t, uint32_t> sequence;  // per channel
  RecorderTotals totals;

  Impl(const RecorderOptions& o, std::ostream& l) : options(o), log(l) {}

  bool Wanted(const std::string& topic) const { return TopicSelected(options.topic_globs, topic); }

  void Open() {
    mcap::WriterOptions wo;
    wo.profile = "";  // no well-known MCAP profile describes DDS
    wo.library = std::string("mcsp-record ") + MCSP_VERSION + " (Cyclone DDS " DDS_VERSION ")";
    wo.chunk_size = options.chunk_size;
    file = std::make_unique<mcap::Writer>(options.output, wo);

    dp = CreateDomainParticipant(options.domain);
    Check(dds_get_guid(dp.participant, &self), "dds_get_guid");
    // Partition "*" matches writers in every partition, the default one included.
    dds_qos_t* sq = dds_create_qos();
    dds_qset_partition1(sq, "*");
    subscriber = dds_create_subscriber(dp.participant, sq, nullptr);
    dds_delete_qos(sq);
    Check(subscriber, "dds_create_subscriber");
    waitset = dds_create_waitset(dp.participant);
    Check(waitset, "dds_create_waitset");
    publications =
        dds_create_reader(dp.participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
    Check(publications, "DCPSPublication reader");
    participants =
        dds_create_reader(dp.participant, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr);
    Check(participants, "DCPSParticipant reader");
    publications_cond = dds_create_readcondition(publications, DDS_ANY_STATE);
    participants_cond = dds_create_readcondition(participants, DDS_ANY_STATE);
    Check(dds_waitset_attach(waitset, publications_cond, 0), "dds_waitset_attach");
    Check(dds_waitset_attach(waitset, participants_cond, 0), "dds_waitset_attach");

    const char* uri = std::getenv("CYCLONEDDS_URI");
    file->WriteMetadata({"mcsp.recording",
                         {{"domain", std::to_string(options.domain.domain_id)},
                          {"tag", options.domain.tag},
                          {"host", HostName()},
                          {"pid", std::to_string(getpid())},
                          {"recorder", std::string("mcsp-record ") + MCSP_VERSION},
                          {"mcsp_version", MCSP_VERSION},
                          {"cyclonedds_version", DDS_VERSION},
                          {"cyclonedds_uri", uri ? uri : ""},
                          {"participant", GuidText(self)},
                          {"topics", Join(options.topic_globs)},
                          {"start_time_ns", std::to_string(dds_time())}}});

    // mcsp's own topics are subscribed before any writer appears, with the QoS of the fleet's
    // topics, so that a fleet started after the recorder matches it as early as its workers.
    for (const FleetTopic& t : FleetTopics()) {
      if (!Wanted(t.topic)) continue;
      Topic* topic = OwnTopic(t.topic, t.type_name, t.descriptor);
      ReaderKind k;
      k.durable = t.transient_local;
      ReaderFor(topic, k);
    }
  }

  static std::string Join(const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : " ") + x;
    return s;
  }

  void Announce(Topic* t) {
    if (t->announced) return;
    t->announced = true;
    ++totals.topics;  // topics with writers, not those subscribed in advance
    if (!t->idl.empty()) t->schema_id = file->AddSchema(t->type_name, "omgidl", t->idl);
    // One descriptor per type is enough for a replay.
    for (const auto& [key, other] : topics)
      if (other.get() != t && other->announced && other->type_name == t->type_name) return;
    const uint64_t now = static_cast<uint64_t>(dds_time());
    file->WriteAttachment(
        {now, now, t->type_name + ".descriptor", kDescriptorMediaType, t->descriptor});
  }

  Topic* OwnTopic(const std::string& name, const std::string& type,
                  const dds_topic_descriptor_t* desc) {
    auto& slot = topics[{name, type}];
    if (slot) return slot.get();
    auto t = std::make_unique<Topic>();
    t->name = name;
    t->type_name = type;
    t->topic = dds_create_topic(dp.participant, desc, name.c_str(), nullptr, nullptr);
    Check(t->topic, "dds_create_topic " + name);
    t->idl = FleetIdlText();
    t->descriptor = EncodeDescriptor(*desc);
    slot = std::move(t);
    return slot.get();
  }

  // A topic of a type mcsp does not know: its descriptor through type discovery, its IDL text
  // from the type objects. nullptr (and said once) if the type cannot be learnt.
  Topic* ForeignTopic(const dds_builtintopic_endpoint_t* ep) {
    const std::pair<std::string, std::string> key{ep->topic_name, ep->type_name};
    if (auto it = topics.find(key); it != topics.end()) return it->second.get();
    if (unrecordable.count(key)) return nullptr;
    auto refuse = [&](const std::string& why) -> Topic* {
      unrecordable.insert(key);
      log << "mcsp-record: not recording " << key.first << " (type " << key.second << "): " << why
          << "\n";
      file->WriteMetadata(
          {"mcsp.unrecorded_topic", {{"topic", key.first}, {"type", key.second}, {"reason", why}}});
      return nullptr;
    };
    const dds_typeinfo_t* ti = nullptr;
    if (dds_builtintopic_get_endpoint_type_info(const_cast<dds_builtintopic_endpoint_t*>(ep),
                                                &ti) != DDS_RETCODE_OK ||
        !ti)
      return refuse("its writer sends no type information (XTypes type discovery)");
    dds_topic_descriptor_t* desc = nullptr;
    const dds_return_t rc =
        dds_create_topic_descriptor(DDS_FIND_SCOPE_GLOBAL, dp.participant, ti, DDS_SECS(10), &desc);
    if (rc != DDS_RETCODE_OK)
      return refuse(std::string("type lookup failed: ") + dds_strretcode(rc));
    auto t = std::make_unique<Topic>();
    t->name = key.first;
    t->type_name = key.second;
    t->topic = dds_create_topic(dp.participant, desc, key.first.c_str(), nullptr, nullptr);
    if (t->topic < 0) {
      dds_delete_topic_descriptor(desc);
      return refuse(std::string("dds_create_topic: ") + dds_strretcode(t->topic));
    }
    std::string why;
    if (auto idl = IdlFromTypeInformation(dp.participant, ti, DDS_SECS(5), &why)) {
      t->idl = *idl;
    } else {
      log << "mcsp-record: " << key.first << " (type " << key.second
          << ") is recorded without a schema: " << why
          << "; its type information is in the attachment " << key.second << ".descriptor\n";
      file->WriteMetadata(
          {"mcsp.schemaless_topic", {{"topic", key.first}, {"type", key.second}, {"reason", why}}});
    }
    t->descriptor = EncodeDescriptor(*desc);
    dds_delete_topic_descriptor(desc);
    auto& slot = topics[key];
    slot = std::move(t);
    return slot.get();
  }

  Reader* ReaderFor(Topic* topic, const ReaderKind& kind) {
    if (auto it = topic->readers.find(kind); it != topic->readers.end()) return it->second;
    auto r = std::make_unique<Reader>();
    r->topic = topic;
    r->kind = kind;
    dds_qos_t* q = RecorderReaderQos(kind);
    r->reader = dds_create_reader(subscriber, topic->topic, q, nullptr);
    dds_delete_qos(q);
    Check(r->reader, "recorder reader for " + topic->name);
    r->readcond = dds_create_readcondition(r->reader, DDS_ANY_STATE);
    Check(r->readcond, "dds_create_readcondition");
    Check(dds_waitset_attach(waitset, r->readcond, 0), "dds_waitset_attach");
    topic->readers[kind] = r.get();
    readers.push_back(std::move(r));
    return readers.back().get();
  }

  // Registers a writer met in DCPSPublication or in a sample's publication handle.
  Writer* AddWriter(dds_instance_handle_t handle, const dds_builtintopic_endpoint_t* ep,
                    Topic* topic) {
    auto [it, fresh] = writers.emplace(GuidText(ep->key), Writer{});
    Writer& w = it->second;
    by_handle[handle] = &w;
    if (!fresh) return &w;
    w.guid_text = it->first;
    std::copy(ep->key.v, ep->key.v + 16, w.guid.begin());
    Announce(topic);
    w.topic = topic;
    w.kind = ReaderKindFor(ep->qos);
    mcap::StringMap meta = QosToMetadata(ep->qos);
    meta["dds.type_name"] = topic->type_name;
    w.channel = file->AddChannel(topic->schema_id, topic->name, "cdr", meta);
    file->WriteMetadata({"dds.writer",
                         {{"guid", w.guid_text},
                          {"participant", GuidText(ep->participant_key)},
                          {"topic", topic->name},
                          {"type", topic->type_name},
                          {"channel", std::to_string(w.channel)},
                          {"reader_kind", w.kind.Name()}}});
    ++totals.writers;
    log << "mcsp-record: + " << topic->name << " (" << topic->type_name << ") writer "
        << w.guid_text << ", " << w.kind.Name() << ", channel " << w.channel << "\n";
    return &w;
  }

  // Said once per writer, so that whoever stops the recorder can first wait until every writer
  // it cares about is gone: a deleted writer's last samples (the disposes of its instances) reach
  // our readers before its DCPSPublication dispose does.
  void WriterLeft(dds_instance_handle_t handle) {
    auto it = by_handle.find(handle);
    if (it == by_handle.end() || it->second->left) return;
    Writer& w = *it->second;
    w.left = true;
    log << "mcsp-record: - " << w.topic->name << " writer " << w.guid_text << " left\n";
  }

  void TakePublications() {
    for (;;) {
      void* buf[16] = {nullptr};
      dds_sample_info_t si[16];
      const dds_return_t n = dds_take(publications, buf, si, 16, 16);
      Check(n, "DCPSPublication take");
      for (int i = 0; i < n; ++i) {
        if (si[i].instance_state != DDS_IST_ALIVE) {
          WriterLeft(si[i].instance_handle);
          continue;
        }
        if (!si[i].valid_data) continue;
        const auto* ep = static_cast<const dds_builtintopic_endpoint_t*>(buf[i]);
        if (std::equal(ep->participant_key.v, ep->participant_key.v + 16, self.v)) continue;
        if (!Wanted(ep->topic_name)) continue;
        Topic* topic = nullptr;
        if (const dds_topic_descriptor_t* own = FleetDescriptor(ep->type_name))
          topic = OwnTopic(ep->topic_name, ep->type_name, own);
        else
          topic = ForeignTopic(ep);
        if (!topic) continue;
        Writer* w = AddWriter(si[i].instance_handle, ep, topic);
        ReaderFor(topic, w->kind);
      }
      if (n > 0) dds_return_loan(publications, buf, n);
      if (n < 16) break;
    }
  }

  void TakeParticipants() {
    for (;;) {
      void* buf[16] = {nullptr};
      dds_sample_info_t si[16];
      const dds_return_t n = dds_take(participants, buf, si, 16, 16);
      Check(n, "DCPSParticipant take");
      for (int i = 0; i < n; ++i) {
        if (!si[i].valid_data || si[i].instance_state != DDS_IST_ALIVE) continue;
        const auto* p = static_cast<const dds_builtintopic_participant_t*>(buf[i]);
        if (std::equal(p->key.v, p->key.v + 16, self.v)) continue;
        const std::string host = Prop(p->qos, "__Hostname"), pid = Prop(p->qos, "__Pid"),
                          process = Prop(p->qos, "__ProcessName");
        file->WriteMetadata(
            {"dds.participant",
             {{"guid", GuidText(p->key)}, {"host", host}, {"pid", pid}, {"process", process}}});
        log << "mcsp-record: participant " << GuidText(p->key) << " " << process << " pid " << pid
            << " on " << host << "\n";
      }
      if (n > 0) dds_return_loan(participants, buf, n);
      if (n < 16) break;
    }
  }

  // The writer of a sample; nullptr if it cannot be learnt any more (then the sample is kept
  // on a channel of its reader's kind).
  Writer* WriterOf(Reader* r, dds_instance_handle_t handle) {
    if (auto it = by_handle.find(handle); it != by_handle.end()) return it->second;
    dds_builtintopic_endpoint_t* ep = dds_get_matched_publication_data(r->reader, handle);
    if (!ep) return nullptr;
    Writer* w = AddWriter(handle, ep, r->topic);
    dds_builtintopic_free_endpoint(ep);
    return w;
  }

  struct Taken {
    ddsi_serdata* sample;
    dds_sample_info_t info;
  };

  void TakeSamples(Reader* r) {
    std::vector<Taken> batch;
    for (;;) {
      ddsi_serdata* sd[64];
      dds_sample_info_t si[64];
      const dds_return_t n = dds_takecdr(r->reader, sd, 64, si, DDS_ANY_STATE);
      Check(n, "dds_takecdr " + r->topic->name);
      for (int i = 0; i < n; ++i) batch.push_back({sd[i], si[i]});
      if (n < 64) break;
    }
    if (batch.empty()) return;
    const uint64_t log_time = static_cast<uint64_t>(dds_time());
    // A dispose coalesced into an unread sample shows as the instance state of the samples
    // taken with it; only the last one of the instance carries it on, and only if no key-only
    // sample of that instance follows.
    std::map<dds_instance_handle_t, size_t> last_of_instance;
    for (size_t i = 0; i < batch.size(); ++i) last_of_instance[batch[i].info.instance_handle] = i;
    for (size_t i = 0; i < batch.size(); ++i) {
      Taken& t = batch[i];
      Write(r, t, log_time, last_of_instance[t.info.instance_handle] == i);
      ReleaseSample(t.sample);
    }
  }

  void Write(Reader* r, const Taken& t, uint64_t log_time, bool last_of_instance) {
    Writer* w = WriterOf(r, t.info.publication_handle);
    // Readers of other kinds also hear this writer; its own kind's reader records it.
    if (w && !(w->kind == r->kind)) return;
    uint16_t channel = 0;
    mcap::SampleInfo info;
    if (w) {
      channel = w->channel;
      info.writer_guid = w->guid;
    } else {
      Announce(r->topic);
      mcap::StringMap meta{{"dds.type_name", r->topic->type_name},
                           {"dds.writer", "unknown (gone before its QoS was learnt)"}};
      channel = file->AddChannel(r->topic->schema_id, r->topic->name, "cdr", meta);
    }
    info.channel_id = channel;
    info.sequence = ++sequence[channel];
    info.instance_state = static_cast<uint8_t>(t.info.instance_state);
    const std::string bytes = SerializedBytes(t.sample);
    const uint64_t publish_time =
        t.info.source_timestamp > 0 ? static_cast<uint64_t>(t.info.source_timestamp) : log_time;
    if (t.info.valid_data && !IsKeyOnly(t.sample)) {
      const std::string key = KeyBytes(t.sample);
      info.key = key;
      info.dispose_follows =
          last_of_instance && t.info.instance_state == DDS_IST_NOT_ALIVE_DISPOSED;
      file->WriteMessage({channel, info.sequence, log_time, publish_time, bytes});
      file->WritePrivate(static_cast<uint8_t>(mcap::PrivateOp::kSampleInfo), channel,
                         mcap::EncodeSampleInfo(info), false);
      ++totals.messages;
    } else {
      mcap::KeySample k;
      k.info = info;
      k.log_time = log_time;
      k.publish_time = publish_time;
      k.key = bytes;
      file->WritePrivate(static_cast<uint8_t>(mcap::PrivateOp::kKeySample), channel,
                         mcap::EncodeKeySample(k), true);
      ++totals.key_samples;
    }
  }

  void CheckLosses(Reader* r) {
    dds_sample_lost_status_t lost{};
    dds_sample_rejected_status_t rejected{};
    dds_get_sample_lost_status(r->reader, &lost);
    dds_get_sample_rejected_status(r->reader, &rejected);
    if (lost.total_count_change <= 0 && rejected.total_count_change <= 0) return;
    mcap::Loss l;
    l.log_time = static_cast<uint64_t>(dds_time());
    l.topic = r->topic->name;
    l.lost = static_cast<uint64_t>(std::max(0, lost.total_count_change));
    l.rejected = static_cast<uint64_t>(std::max(0, rejected.total_count_change));
    l.reason = RejectReason(rejected.last_reason);
    totals.lost += l.lost;
    totals.rejected += l.rejected;
    file->WritePrivate(static_cast<uint8_t>(mcap::PrivateOp::kLoss), 0, mcap::EncodeLoss(l), true);
    log << "mcsp-record: " << r->topic->name << " (" << r->kind.Name() << " reader): " << l.lost
        << " samples lost, " << l.rejected << " rejected"
        << (l.reason.empty() ? "" : " (" + l.reason + ")") << "\n";
  }

  void Poll() {
    TakeParticipants();
    TakePublications();
    for (size_t i = 0; i < readers.size(); ++i) {  // readers may grow while taking
      TakeSamples(readers[i].get());
      CheckLosses(readers[i].get());
    }
  }
};

Recorder::Recorder(const RecorderOptions& options, std::ostream& log)
    : impl_(std::make_unique<Impl>(options, log)) {
  impl_->Open();
}

Recorder::~Recorder() { DeleteDomainParticipant(impl_->dp); }

RecorderTotals Recorder::Run(const std::atomic<bool>* stop) {
  Impl& m = *impl_;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last_flush = start;
  m.log << "mcsp-record: recording domain " << m.options.domain.domain_id << " tag '"
        << m.options.domain.tag << "' into " << m.options.output << "\n";
  m.log.flush();
  for (;;) {
    const bool stopping = stop && stop->load();
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const bool timed_out = m.options.duration_s > 0 && elapsed >= m.options.duration_s;
    m.Poll();
    if (stopping || timed_out) break;
    if (std::chrono::duration<double>(Clock::now() - last_flush).count() >=
        m.options.flush_interval_s) {
      m.file->FlushChunk();
      last_flush = Clock::now();
    }
    double wait = std::min(0.2, m.options.flush_interval_s);
    if (m.options.duration_s > 0)
      wait = std::min(wait, std::max(0.0, m.options.duration_s - elapsed));
    dds_waitset_wait(m.waitset, nullptr, 0, static_cast<dds_duration_t>(wait * 1e9));
    m.log.flush();
  }
  const RecorderTotals& t = m.totals;
  m.file->WriteMetadata({"mcsp.recording_end",
                         {{"end_time_ns", std::to_string(dds_time())},
                          {"messages", std::to_string(t.messages)},
                          {"key_samples", std::to_string(t.key_samples)},
                          {"lost", std::to_string(t.lost)},
                          {"rejected", std::to_string(t.rejected)},
                          {"writers", std::to_string(t.writers)},
                          {"topics", std::to_string(t.topics)}}});
  m.file->Close();
  m.log << "mcsp-record: wrote " << m.options.output << ": " << t.messages << " messages, "
        << t.key_samples << " key-only samples, " << t.topics << " topics, " << t.writers
        << " writers, " << t.lost << " lost, " << t.rejected << " rejected\n";
  return t;
}

}  // namespace mcsp::transport

#include "transport/fleet_participant.h"

#include <cstring>
#include <iostream>
#include <map>

#include "dds/dds.h"
#include "transport/dds_domain.h"
#include "transport/wire_conversion.h"

namespace mcsp::transport {
namespace {

void Check(dds_return_t rc, const char* what) {
  if (rc < 0) throw TransportError(std::string(what) + ": " + dds_strretcode(rc));
}

PeerKey KeyOf(const dds_guid_t& g) {
  PeerKey k;
  std::memcpy(k.bytes.data(), g.v, k.bytes.size());
  return k;
}

// The key fields of a key-only sample (dispose, unregister, lost writers).
ScenarioMessage KeyFromWire(const mcsp_wire_Scenario& w) {
  ScenarioMessage m;
  m.plan_id = w.plan_id ? w.plan_id : "";
  return m;
}
SolveRequestMessage KeyFromWire(const mcsp_wire_SolveRequest& w) {
  SolveRequestMessage m;
  m.plan_id = w.plan_id ? w.plan_id : "";
  m.request_id = w.request_id;
  return m;
}
SolveResultMessage KeyFromWire(const mcsp_wire_SolveResult& w) {
  SolveResultMessage m;
  m.plan_id = w.plan_id ? w.plan_id : "";
  m.request_id = w.request_id;
  return m;
}
WorkerStatusMessage KeyFromWire(const mcsp_wire_WorkerStatus& w) {
  WorkerStatusMessage m;
  m.worker_id = w.worker_id ? w.worker_id : "";
  return m;
}
PlanProgressMessage KeyFromWire(const mcsp_wire_PlanProgress& w) {
  PlanProgressMessage m;
  m.plan_id = w.plan_id ? w.plan_id : "";
  return m;
}

struct TopicQos {
  bool transient_local = false;
  bool keep_all = false;
  // Keep-last topics: samples our reader keeps per instance until taken. More than the
  // writers' one, so that a second writer of an instance (a stranger reusing a plan id or a
  // worker id) cannot overwrite the first's sample before we take it.
  int32_t reader_depth = 8;
};

dds_qos_t* MakeTopicQos(const TopicQos& t) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(q,
                      t.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  if (t.keep_all) {
    dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
  } else {
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
  }
  if (t.transient_local)
    dds_qset_durability_service(q, 0, DDS_HISTORY_KEEP_LAST, 1, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  return q;
}

// One topic with its optional reader and writer.
template <class W, class M>
struct Endpoint {
  const dds_topic_descriptor_t* desc = nullptr;
  dds_entity_t topic = 0, reader = 0, writer = 0, readcond = 0;
  std::map<dds_instance_handle_t, PeerKey> publishers;  // publication handle -> participant

  void Create(dds_entity_t pp, dds_entity_t waitset, const dds_topic_descriptor_t* d,
              const char* name, const TopicQos& tq, bool read, bool write) {
    desc = d;
    if (!read && !write) return;
    dds_qos_t* q = MakeTopicQos(tq);
    topic = dds_create_topic(pp, d, name, q, nullptr);
    dds_delete_qos(q);
    Check(topic, name);
    if (write) {
      // XCDR1 only (the topic would offer XCDR2 too, and a writer sends the first it offers):
      // the encoding Foxglove's decoder reads (idl/fleet.idl). Readers keep both, so they
      // match any writer of these types; creating a writer fails if a type stops being @final.
      dds_qos_t* wq = dds_create_qos();
      const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
      dds_qset_data_representation(wq, 1, &xcdr1);
      writer = dds_create_writer(pp, topic, wq, nullptr);
      dds_delete_qos(wq);
      Check(writer, name);
    }
    if (read) {
      dds_qos_t* rq = MakeTopicQos(tq);
      if (!tq.keep_all) dds_qset_history(rq, DDS_HISTORY_KEEP_LAST, tq.reader_depth);
      reader = dds_create_reader(pp, topic, rq, nullptr);
      dds_delete_qos(rq);
      Check(reader, name);
      readcond = dds_create_readcondition(reader, DDS_ANY_STATE);
      Check(readcond, name);
      Check(dds_waitset_attach(waitset, readcond, reader), name);
    }
  }

  void Write(const M& m) {
    if (writer == 0) throw TransportError("this participant does not write that topic");
    WireSample<W> w(desc);
    ToWire(m, w.get());
    Check(dds_write(writer, w.get()), "dds_write");
  }

  // Disposes (or unregisters) the instance whose key fields key_fill sets.
  template <class Fill>
  void EndInstance(Fill key_fill, bool dispose) {
    if (writer == 0) return;
    WireSample<W> w(desc);
    key_fill(w.get());
    const dds_return_t rc =
        dispose ? dds_dispose(writer, w.get()) : dds_unregister_instance(writer, w.get());
    // An instance never written is not an error worth more than ignoring.
    if (rc < 0 && rc != DDS_RETCODE_PRECONDITION_NOT_MET && rc != DDS_RETCODE_BAD_PARAMETER)
      Check(rc, dispose ? "dds_dispose" : "dds_unregister_instance");
  }

  PeerKey Publisher(dds_instance_handle_t h) {
    auto it = publishers.find(h);
    if (it != publishers.end()) return it->second;
    PeerKey k;
    if (dds_builtintopic_endpoint_t* ep = dds_get_matched_publication_data(reader, h)) {
      k = KeyOf(ep->participant_key);
      dds_builtintopic_free_endpoint(ep);
      publishers.emplace(h, k);
    }
    return k;
  }

  std::vector<Received<M>> Take(const std::function<void(const std::string&)>& reject,
                                const char* name) {
    std::vector<Received<M>> out;
    if (reader == 0) return out;
    constexpr int kBatch = 64;
    for (;;) {
      void* buf[kBatch] = {nullptr};
      dds_sample_info_t info[kBatch];
      const dds_return_t n = dds_take(reader, buf, info, kBatch, kBatch);
      Check(n, "dds_take");
      for (int i = 0; i < n; ++i) {
        const W& w = *static_cast<const W*>(buf[i]);
        Received<M> r;
        r.valid_data = info[i].valid_data;
        r.publisher = Publisher(info[i].publication_handle);
        switch (info[i].instance_state) {
          case DDS_IST_ALIVE:
            r.state = InstanceState::kAlive;
            break;
          case DDS_IST_NOT_ALIVE_DISPOSED:
            r.state = InstanceState::kDisposed;
            break;
          default:
            r.state = InstanceState::kNoWriters;
        }
        try {
          r.value = r.valid_data ? FromWire(w) : KeyFromWire(w);
          out.push_back(std::move(r));
        } catch (const WireError& e) {
          reject(std::string(name) + ": rejected a malformed sample: " + e.what());
        }
      }
      if (n > 0) dds_return_loan(reader, buf, n);
      if (n < kBatch) break;
    }
    return out;
  }
};

}  // namespace

FleetEndpoints FleetEndpoints::Coordinator() {
  FleetEndpoints e;
  e.write_scenario = e.write_requests = e.read_results = e.read_status = true;
  e.write_progress = e.write_plan = true;
  return e;
}

FleetEndpoints FleetEndpoints::Worker() {
  FleetEndpoints e;
  e.read_scenario = e.read_requests = e.write_results = e.write_status = true;
  return e;
}

FleetEndpoints FleetEndpoints::Everything() {
  FleetEndpoints e;
  e.write_scenario = e.read_scenario = e.write_requests = e.read_requests = true;
  e.write_results = e.read_results = e.write_status = e.read_status = true;
  e.write_progress = e.read_progress = e.write_plan = true;
  return e;
}

struct FleetParticipant::Impl {
  DomainParticipant dp;
  dds_entity_t waitset = 0;
  Endpoint<mcsp_wire_Scenario, ScenarioMessage> scenario;
  Endpoint<mcsp_wire_SolveRequest, SolveRequestMessage> request;
  Endpoint<mcsp_wire_SolveResult, SolveResultMessage> result;
  Endpoint<mcsp_wire_WorkerStatus, WorkerStatusMessage> status;
  Endpoint<mcsp_wire_PlanProgress, PlanProgressMessage> progress;
  Endpoint<mcsp_wire_Plan, PlanMessage> plan;
  std::map<dds_instance_handle_t, PeerKey> request_readers;
  std::function<void(const std::string&)> reject = [](const std::string& s) {
    std::cerr << s << "\n";
  };
};

FleetParticipant::FleetParticipant(const DomainOptions& domain, const FleetEndpoints& e)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.dp = CreateDomainParticipant(domain);
  try {
    m.waitset = dds_create_waitset(m.dp.participant);
    Check(m.waitset, "dds_create_waitset");
    const dds_entity_t pp = m.dp.participant, ws = m.waitset;
    m.scenario.Create(pp, ws, &mcsp_wire_Scenario_desc, "mcsp/scenario", {true, false},
                      e.read_scenario, e.write_scenario);
    m.request.Create(pp, ws, &mcsp_wire_SolveRequest_desc, "mcsp/solve_request", {false, true},
                     e.read_requests, e.write_requests);
    m.result.Create(pp, ws, &mcsp_wire_SolveResult_desc, "mcsp/solve_result", {false, true},
                    e.read_results, e.write_results);
    m.status.Create(pp, ws, &mcsp_wire_WorkerStatus_desc, "mcsp/worker_status", {true, false},
                    e.read_status, e.write_status);
    m.progress.Create(pp, ws, &mcsp_wire_PlanProgress_desc, "mcsp/plan_progress", {false, false},
                      e.read_progress, e.write_progress);
    m.plan.Create(pp, ws, &mcsp_wire_Plan_desc, "mcsp/plan", {true, false}, /*read=*/false,
                  e.write_plan);
  } catch (...) {
    DeleteDomainParticipant(m.dp);
    throw;
  }
}

FleetParticipant::~FleetParticipant() {
  // Deleting the participant deletes its writers, which dispose their instances (a clean
  // exit, as opposed to a lost lease).
  DeleteDomainParticipant(impl_->dp);
}

PeerKey FleetParticipant::key() const {
  dds_guid_t g;
  Check(dds_get_guid(impl_->dp.participant, &g), "dds_get_guid");
  return KeyOf(g);
}

void FleetParticipant::SetRejectHandler(std::function<void(const std::string&)> on_reject) {
  impl_->reject = std::move(on_reject);
}

void FleetParticipant::Write(const ScenarioMessage& m) { impl_->scenario.Write(m); }
void FleetParticipant::DisposeScenario(const std::string& plan_id) {
  impl_->scenario.EndInstance(
      [&](mcsp_wire_Scenario* w) { w->plan_id = dds_string_dup(plan_id.c_str()); }, true);
}
void FleetParticipant::Write(const SolveRequestMessage& m) { impl_->request.Write(m); }
void FleetParticipant::DisposeRequest(const std::string& plan_id, uint64_t request_id) {
  impl_->request.EndInstance(
      [&](mcsp_wire_SolveRequest* w) {
        w->plan_id = dds_string_dup(plan_id.c_str());
        w->request_id = request_id;
      },
      true);
}
void FleetParticipant::Write(const SolveResultMessage& m) { impl_->result.Write(m); }
void FleetParticipant::UnregisterResult(const std::string& plan_id, uint64_t request_id) {
  impl_->result.EndInstance(
      [&](mcsp_wire_SolveResult* w) {
        w->plan_id = dds_string_dup(plan_id.c_str());
        w->request_id = request_id;
      },
      false);
}
void FleetParticipant::Write(const WorkerStatusMessage& m) { impl_->status.Write(m); }
void FleetParticipant::DisposeStatus(const std::string& worker_id) {
  impl_->status.EndInstance(
      [&](mcsp_wire_WorkerStatus* w) { w->worker_id = dds_string_dup(worker_id.c_str()); }, true);
}
void FleetParticipant::Write(const PlanProgressMessage& m) { impl_->progress.Write(m); }
void FleetParticipant::Write(const PlanMessage& m) { impl_->plan.Write(m); }

std::vector<Received<ScenarioMessage>> FleetParticipant::TakeScenarios() {
  return impl_->scenario.Take(impl_->reject, "mcsp/scenario");
}
std::vector<Received<SolveRequestMessage>> FleetParticipant::TakeRequests() {
  return impl_->request.Take(impl_->reject, "mcsp/solve_request");
}
std::vector<Received<SolveResultMessage>> FleetParticipant::TakeResults() {
  return impl_->result.Take(impl_->reject, "mcsp/solve_result");
}
std::vector<Received<WorkerStatusMessage>> FleetParticipant::TakeStatuses() {
  return impl_->status.Take(impl_->reject, "mcsp/worker_status");
}
std::vector<Received<PlanProgressMessage>> FleetParticipant::TakeProgress() {
  return impl_->progress.Take(impl_->reject, "mcsp/plan_progress");
}

bool FleetParticipant::Wait(double timeout_s) {
  const dds_duration_t t = timeout_s <= 0 ? 0 : static_cast<dds_duration_t>(timeout_s * 1e9);
  const dds_return_t n = dds_waitset_wait(impl_->waitset, nullptr, 0, t);
  Check(n, "dds_waitset_wait");
  return n > 0;
}

bool FleetParticipant::PeerReadsRequests(const PeerKey& peer) {
  Impl& m = *impl_;
  if (m.request.writer == 0) return false;
  dds_instance_handle_t handles[256];
  const dds_return_t n = dds_get_matched_subscriptions(m.request.writer, handles, 256);
  if (n < 0) return false;
  for (int i = 0; i < n && i < 256; ++i) {
    auto it = m.request_readers.find(handles[i]);
    if (it == m.request_readers.end()) {
      dds_builtintopic_endpoint_t* ep =
          dds_get_matched_subscription_data(m.request.writer, handles[i]);
      if (!ep) continue;
      it = m.request_readers.emplace(handles[i], KeyOf(ep->participant_key)).first;
      dds_builtintopic_free_endpoint(ep);
    }
    if (it->second == peer) return true;
  }
  return false;
}

void FleetParticipant::Flush(double timeout_s) {
  const dds_duration_t t = static_cast<dds_duration_t>(timeout_s * 1e9);
  for (dds_entity_t w : {impl_->scenario.writer, impl_->request.writer, impl_->result.writer,
                         impl_->status.writer, impl_->progress.writer, impl_->plan.writer})
    if (w != 0) dds_wait_for_acks(w, t);
}

}  // namespace mcsp::transport

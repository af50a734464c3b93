// Writes the seed inputs that are not files in the tree already: a small MCAP file by mcsp's
// own writer, biped_flat's plan (planned in process) as .pbtxt and .pb, and every fleet message
// of that run as DDS samples (framed as tests/fuzz/wire_frame.h says): the scenario, the first
// request and result of each query type, a worker status, progress and the plan.
// Usage: fuzz_seeds OUT_DIR (OUT_DIR/mcap, OUT_DIR/plan and OUT_DIR/wire must exist).
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "coordinator/best_first_stance_planner.h"
#include "coordinator/in_process_evaluator.h"
#include "dds/ddsi/ddsi_cdrstream.h"
#include "dds/ddsi/q_protocol.h"
#include "io/plan_io.h"
#include "io/scenario_loader.h"
#include "tests/fuzz/wire_frame.h"
#include "transport/mcap/writer.h"
#include "transport/wire_conversion.h"

namespace {

using mcsp::fuzz::WireKind;

// Keeps the first query of each type and its result, as the coordinator would send and get them.
class RecordingEvaluator : public mcsp::Evaluator {
 public:
  explicit RecordingEvaluator(mcsp::Evaluator* inner) : inner_(inner) {}
  using Evaluator::Evaluate;
  std::vector<mcsp::InverseStanceResult> Evaluate(
      const std::vector<mcsp::InverseStanceQuery>& queries,
      const mcsp::EvaluationHints& hints) override {
    std::vector<mcsp::InverseStanceResult> results = inner_->Evaluate(queries, hints);
    for (size_t i = 0; i < queries.size(); ++i)
      seen.emplace(static_cast<int>(queries[i].type), std::make_pair(queries[i], results[i]));
    return results;
  }
  std::map<int, std::pair<mcsp::InverseStanceQuery, mcsp::InverseStanceResult>> seen;

 private:
  mcsp::Evaluator* inner_;
};

// Serializes a domain message as the fleet's writers send it (XCDR1, little-endian) behind the
// frame byte.
template <class W, class M>
void WriteSample(const std::string& path, WireKind kind, const M& message) {
  const dds_topic_descriptor_t* desc = mcsp::fuzz::DescriptorOf(kind);
  mcsp::transport::WireSample<W> sample(desc);
  mcsp::transport::ToWire(message, sample.get());
  dds_ostream_t os;
  dds_ostream_init(&os, 0, CDR_ENC_VERSION_1);
  dds_stream_write(&os, reinterpret_cast<const char*>(sample.get()), desc->m_ops);
  std::ofstream out(path, std::ios::binary);
  const char frame[5] = {static_cast<char>(kind), 0, static_cast<char>(mcsp::fuzz::kCdrLe), 0, 0};
  out.write(frame, sizeof(frame));
  out.write(reinterpret_cast<const char*>(os.m_buffer), os.m_index);
  dds_ostream_fini(&os);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_seeds OUT_DIR\n");
    return 2;
  }
  const std::string out = argv[1];
  {
    mcsp::mcap::WriterOptions o;
    o.library = "fuzz_seeds";
    o.chunk_size = 256;
    mcsp::mcap::Writer w(out + "/mcap/seed.mcap", o);
    const uint16_t s = w.AddSchema("a::A", "omgidl", "module a { @final struct A { long x; }; };");
    const uint16_t c = w.AddChannel(s, "t/a", "cdr", {{"qos.reliability", "reliable"}});
    for (uint32_t i = 0; i < 20; ++i) {
      mcsp::mcap::Message m;
      m.channel_id = c;
      m.sequence = i;
      m.log_time = m.publish_time = 1000 + i;
      const std::string payload(8, static_cast<char>('a' + i));
      m.data = payload;
      w.WriteMessage(m);
    }
    w.Close();
  }
  mcsp::ScenarioSources sources;
  const mcsp::Scenario sc =
      mcsp::LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/biped_flat.pbtxt", &sources)
          .scenario;
  const mcsp::SolverOptions options = mcsp::SolverOptionsFor(sc.options);
  mcsp::InProcessEvaluator solving(sc.system, options);
  RecordingEvaluator evaluator(&solving);
  const mcsp::Plan plan = mcsp::BestFirstStancePlanner(sc, &evaluator, options).Run({});
  mcsp::WritePlanFile(out + "/plan/biped_flat.pbtxt", sc, plan);
  mcsp::WritePlanFile(out + "/plan/biped_flat.pb", sc, plan);

  namespace t = mcsp::transport;
  const std::string wire = out + "/wire/";
  t::ScenarioMessage scenario;
  scenario.plan_id = "seed";
  scenario.source = "biped_flat.pbtxt";
  scenario.text = sources.text;
  for (const auto& [path, text] : sources.urdfs) scenario.urdfs.push_back({path, text});
  WriteSample<mcsp_wire_Scenario>(wire + "scenario", WireKind::kScenario, scenario);
  for (const auto& [type, answered] : evaluator.seen) {
    t::SolveRequestMessage request;
    request.plan_id = "seed";
    request.request_id = static_cast<uint64_t>(type);
    request.worker_id = "solver-seed";
    request.query = answered.first;
    WriteSample<mcsp_wire_SolveRequest>(wire + "request_type" + std::to_string(type + 1),
                                        WireKind::kSolveRequest, request);
    t::SolveResultMessage result;
    result.plan_id = "seed";
    result.request_id = request.request_id;
    result.worker_id = request.worker_id;
    result.result = answered.second;
    WriteSample<mcsp_wire_SolveResult>(wire + "result_type" + std::to_string(type + 1),
                                       WireKind::kSolveResult, result);
  }
  t::WorkerStatusMessage status;
  status.worker_id = "solver-seed";
  status.host = "seed";
  WriteSample<mcsp_wire_WorkerStatus>(wire + "status", WireKind::kWorkerStatus, status);
  t::PlanProgressMessage progress;
  progress.plan_id = "seed";
  progress.expansions = plan.stats.expansions;
  WriteSample<mcsp_wire_PlanProgress>(wire + "progress", WireKind::kPlanProgress, progress);
  t::PlanMessage plan_message;
  plan_message.plan_id = "seed";
  plan_message.plan = plan;
  WriteSample<mcsp_wire_Plan>(wire + "plan", WireKind::kPlan, plan_message);
  return 0;
}

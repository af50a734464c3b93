// libFuzzer target: a DDS sample from a peer, from its bytes to the point where a worker or the
// coordinator would act on it. The bytes go through Cyclone's own checks of received data
// (dds_stream_normalize_data: bounds, byte order) and deserializer, then through FromWire and
// the shape checks against biped_flat; a request that passes is solved (a few iterations), a
// result is checked against a type 3 query, a scenario is loaded as a worker loads it, and a
// plan is validated. Framing: tests/fuzz/wire_frame.h.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "agents/scenario_message_load.h"
#include "coordinator/best_first_stance_planner.h"
#include "core/error.h"
#include "dds/ddsi/ddsi_cdrstream.h"
#include "dds/ddsi/q_protocol.h"
#include "dds/ddsrt/endian.h"
#include "io/scenario_loader.h"
#include "solver/inverse_stance_solver.h"
#include "tests/fuzz/wire_frame.h"
#include "transport/message_checks.h"
#include "transport/wire_conversion.h"

namespace {

using mcsp::fuzz::WireKind;

const mcsp::Scenario& BipedFlat() {
  static const mcsp::Scenario scenario =
      mcsp::LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/biped_flat.pbtxt").scenario;
  return scenario;
}

mcsp::InverseStanceSolver& Solver() {
  static mcsp::InverseStanceSolver solver = [] {
    mcsp::SolverOptions o = mcsp::SolverOptionsFor(BipedFlat().options);
    o.max_iterations = 3;  // the set-up and a few iterations are what a query can reach
    return mcsp::InverseStanceSolver(BipedFlat().system, o);
  }();
  return solver;
}

template <class W>
void Act(const W& w);

template <>
void Act(const mcsp_wire_Scenario& w) {
  mcsp::LoadScenarioMessage(mcsp::transport::FromWire(w));
}

template <>
void Act(const mcsp_wire_SolveRequest& w) {
  const mcsp::transport::SolveRequestMessage m = mcsp::transport::FromWire(w);
  if (!mcsp::transport::CheckQueryShape(BipedFlat().system, m.query).fits()) return;
  Solver().Solve(m.query);
}

template <>
void Act(const mcsp_wire_SolveResult& w) {
  const mcsp::transport::SolveResultMessage m = mcsp::transport::FromWire(w);
  const mcsp::Scenario& sc = BipedFlat();
  mcsp::InverseStanceQuery q;
  q.type = mcsp::QueryType::kType3;
  q.stance = sc.start_stance;
  q.added = sc.start_stance.contacts().front().pair;
  mcsp::transport::CheckResultShape(sc.system, q, m.result);
}

template <>
void Act(const mcsp_wire_WorkerStatus& w) {
  mcsp::transport::FromWire(w);
}

template <>
void Act(const mcsp_wire_PlanProgress& w) {
  mcsp::transport::FromWire(w);
}

template <>
void Act(const mcsp_wire_Plan& w) {
  const mcsp::transport::PlanMessage m = mcsp::transport::FromWire(w);
  mcsp::ValidatePlanSteps(BipedFlat().system, m.plan, mcsp::SolverOptions().collision_margin);
}

template <class W>
void Receive(const dds_topic_descriptor_t* desc, std::vector<uint64_t>* buffer, uint32_t size,
             bool bswap, uint32_t xcdr) {
  char* bytes = reinterpret_cast<char*>(buffer->data());
  uint32_t end = 0;
  if (dds_stream_normalize_data(bytes, &end, size, bswap, xcdr, desc->m_ops) == nullptr) return;
  mcsp::transport::WireSample<W> sample(desc);
  dds_istream_t is;
  dds_istream_init(&is, end, bytes, xcdr);
  dds_stream_read(&is, reinterpret_cast<char*>(sample.get()), desc->m_ops);
  try {
    Act(*sample);
  } catch (const mcsp::transport::WireError&) {
  } catch (const mcsp::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 5) return 0;
  const auto kind = static_cast<WireKind>(data[0] % static_cast<uint8_t>(WireKind::kCount));
  // Encapsulation header: identifier (2 bytes, big-endian), options (2 bytes, ignored).
  if (data[1] != 0) return 0;
  const uint8_t id = data[2];
  uint32_t xcdr = 0;
  if (id <= 0x01)
    xcdr = CDR_ENC_VERSION_1;
  else if (id >= 0x06 && id <= 0x0b)
    xcdr = CDR_ENC_VERSION_2;
  else
    return 0;
  const bool little = (id & 1) != 0;
  const bool bswap = little != (DDSRT_ENDIAN == DDSRT_LITTLE_ENDIAN);
  const size_t n = size - 5;
  // Cyclone keeps received payloads 8-byte aligned; so does this copy.
  std::vector<uint64_t> buffer((n + 7) / 8 + 1, 0);
  std::memcpy(buffer.data(), data + 5, n);
  const auto len = static_cast<uint32_t>(n);
  const dds_topic_descriptor_t* desc = mcsp::fuzz::DescriptorOf(kind);
  switch (kind) {
    case WireKind::kScenario:
      Receive<mcsp_wire_Scenario>(desc, &buffer, len, bswap, xcdr);
      break;
    case WireKind::kSolveRequest:
      Receive<mcsp_wire_SolveRequest>(desc, &buffer, len, bswap, xcdr);
      break;
    case WireKind::kSolveResult:
      Receive<mcsp_wire_SolveResult>(desc, &buffer, len, bswap, xcdr);
      break;
    case WireKind::kWorkerStatus:
      Receive<mcsp_wire_WorkerStatus>(desc, &buffer, len, bswap, xcdr);
      break;
    case WireKind::kPlanProgress:
      Receive<mcsp_wire_PlanProgress>(desc, &buffer, len, bswap, xcdr);
      break;
    default:
      Receive<mcsp_wire_Plan>(desc, &buffer, len, bswap, xcdr);
  }
  return 0;
}

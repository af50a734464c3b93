// How fuzz_wire's inputs are framed: one byte naming the topic type, then a serialized sample as
// it travels in an RTPS DATA submessage (the 4-byte encapsulation header, then CDR). fuzz_seeds
// writes real samples this way; fuzz_wire reads them the way Cyclone reads a received sample.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "fleet.h"  // generated: mcsp_wire_*_desc

namespace mcsp::fuzz {

enum class WireKind : uint8_t {
  kScenario,
  kSolveRequest,
  kSolveResult,
  kWorkerStatus,
  kPlanProgress,
  kPlan,
  kCount
};

inline const dds_topic_descriptor_t* DescriptorOf(WireKind k) {
  switch (k) {
    case WireKind::kScenario:
      return &mcsp_wire_Scenario_desc;
    case WireKind::kSolveRequest:
      return &mcsp_wire_SolveRequest_desc;
    case WireKind::kSolveResult:
      return &mcsp_wire_SolveResult_desc;
    case WireKind::kWorkerStatus:
      return &mcsp_wire_WorkerStatus_desc;
    case WireKind::kPlanProgress:
      return &mcsp_wire_PlanProgress_desc;
    default:
      return &mcsp_wire_Plan_desc;
  }
}

// The encapsulation identifiers of DDS-XTypes 7.6.3.1.2: CDR (XCDR1, what the fleet's @final
// types are sent as) and D_CDR2 (XCDR2 of appendable types), big- or little-endian by the low
// bit.
inline constexpr uint8_t kCdrLe = 0x01;
inline constexpr uint8_t kDCdr2Le = 0x09;

}  // namespace mcsp::fuzz

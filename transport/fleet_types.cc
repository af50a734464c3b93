#include "transport/fleet_types.h"

#include "fleet.h"  // generated: mcsp_wire_*_desc

namespace mcsp::transport {

const std::vector<FleetTopic>& FleetTopics() {
  // Must agree with the topics fleet_participant.cc creates.
  static const std::vector<FleetTopic> topics = {
      {"mcsp/scenario", "mcsp::wire::Scenario", &mcsp_wire_Scenario_desc, true, false},
      {"mcsp/solve_request", "mcsp::wire::SolveRequest", &mcsp_wire_SolveRequest_desc, false, true},
      {"mcsp/solve_result", "mcsp::wire::SolveResult", &mcsp_wire_SolveResult_desc, false, true},
      {"mcsp/worker_status", "mcsp::wire::WorkerStatus", &mcsp_wire_WorkerStatus_desc, true, false},
      {"mcsp/plan_progress", "mcsp::wire::PlanProgress", &mcsp_wire_PlanProgress_desc, false,
       false},
      {"mcsp/plan", "mcsp::wire::Plan", &mcsp_wire_Plan_desc, true, false},
  };
  return topics;
}

const dds_topic_descriptor_t* FleetDescriptor(const std::string& type_name) {
  for (const FleetTopic& t : FleetTopics())
    if (type_name == t.type_name) return t.descriptor;
  return nullptr;
}

}  // namespace mcsp::transport

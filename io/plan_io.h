// Plan files: the protobuf Plan (idl/plan.proto) as text (.pbtxt) or binary (.pb), and the JSON
// plan the viewer and scripts read. Surfaces, robots and joints are written by name so that a
// plan file stands on its own next to its scenario.
#pragma once

#include <string>

#include "core/plan.h"
#include "core/scenario.h"

namespace mcsp {

// Writes PLAN.pb or PLAN.pbtxt (chosen by the extension); throws InputError on another
// extension or an unwritable path.
void WritePlanFile(const std::string& path, const Scenario& scenario, const Plan& plan);
// Reads a plan file written for this scenario; throws InputError naming the file and the field
// on anything that does not match the scenario.
Plan ReadPlanFile(const std::string& path, const Scenario& scenario);
// The same for a plan's bytes: text format when `source` ends in .pbtxt, else binary.
Plan ParsePlan(const std::string& bytes, const std::string& source, const Scenario& scenario);

// A run's status and statistics (a Plan message without steps, text format), written whether
// or not a plan was found, for benchmarks and scripts; Read throws InputError naming the file.
void WriteRunStatistics(const std::string& path, const Scenario& scenario, const Plan& plan);
Plan ReadRunStatistics(const std::string& path);

std::string PlanToJson(const Scenario& scenario, const Plan& plan);
void WriteTextFile(const std::string& path, const std::string& text);

}  // namespace mcsp

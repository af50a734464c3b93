// libFuzzer target: plan bytes (binary, or text when the first byte is '#' or a letter) read
// against biped_flat and, when they parse, validated step by step as mcsp-validate does:
// kinematics, the validator's checks and FCL's distances on whatever finite numbers get in.
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <string>

#include "coordinator/best_first_stance_planner.h"
#include "core/error.h"
#include "io/plan_io.h"
#include "io/scenario_loader.h"
#include "solver/solver_options.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const mcsp::Scenario scenario =
      mcsp::LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/biped_flat.pbtxt").scenario;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const bool text = size > 0 && (data[0] == '#' || std::isalpha(data[0]));
  try {
    const mcsp::Plan plan = mcsp::ParsePlan(bytes, text ? "fuzz.pbtxt" : "fuzz.pb", scenario);
    mcsp::ValidatePlanSteps(scenario.system, plan, mcsp::SolverOptions().collision_margin);
  } catch (const mcsp::InputError&) {
  }
  return 0;
}

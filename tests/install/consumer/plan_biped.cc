// Plans the installed biped_flat in one process with mcsp's installed libraries and checks the
// plan with the validator: what another project's code looks like when it uses mcsp.
#include <cstdio>
#include <string>

#include "coordinator/best_first_stance_planner.h"
#include "coordinator/in_process_evaluator.h"
#include "core/error.h"
#include "io/scenario_loader.h"

int main() {
  try {
    const mcsp::Scenario sc =
        mcsp::LoadScenarioFile(std::string(MCSP_SCENARIOS) + "/biped_flat.pbtxt").scenario;
    const mcsp::SolverOptions options = mcsp::SolverOptionsFor(sc.options);
    mcsp::InProcessEvaluator evaluator(sc.system, options);
    mcsp::BestFirstStancePlanner planner(sc, &evaluator, options);
    const mcsp::Plan plan = planner.Run(mcsp::PlannerRunOptions{});
    const mcsp::ValidationReport report =
        mcsp::ValidatePlanSteps(sc.system, plan, options.collision_margin);
    std::printf("%s: %s, %d steps, %d solves, %s\n", sc.name.c_str(), mcsp::ToString(plan.status),
                plan.stats.steps, plan.stats.solves(), report.ok ? "valid" : "INVALID");
    for (const std::string& f : report.failures) std::printf("  %s\n", f.c_str());
    return plan.status == mcsp::PlanStatus::kSolved && report.ok ? 0 : 1;
  } catch (const mcsp::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}

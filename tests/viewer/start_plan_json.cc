// start_plan_json SCENARIO OUT.json: writes the plan JSON of a scenario's start alone (the
// planners' own start solve, a type 1 query), so that the viewer can be tested on scenarios the
// planner does not solve yet. mcsp-plan writes solved plans only, and rightly so for users.
// Exit 0: written; 1: the start stance has no feasible posture; 2: bad input.
#include <cstdio>
#include <iostream>

#include "coordinator/in_process_evaluator.h"
#include "coordinator/stance_tree.h"
#include "core/error.h"
#include "io/plan_io.h"
#include "io/scenario_loader.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: start_plan_json SCENARIO OUT.json\n";
    return 2;
  }
  try {
    const mcsp::Scenario sc = mcsp::LoadScenarioFile(argv[1]).scenario;
    const mcsp::SolverOptions options = mcsp::SolverOptionsFor(sc.options);
    mcsp::InProcessEvaluator evaluator(sc.system, options);
    mcsp::Plan plan;
    mcsp::PlanStep start;
    if (!mcsp::SolveStart(sc, &evaluator, std::chrono::steady_clock::time_point::max(), &plan.stats,
                          &start, &plan)) {
      std::cerr << sc.name << ": no start posture: " << plan.message << "\n";
      return 1;
    }
    // Not solved: this is the start of a plan, nothing more.
    plan.status = mcsp::PlanStatus::kExpansionLimit;
    plan.planner = "continuous";
    plan.message = "the start step alone: the search was not run (tests/viewer/start_plan_json)";
    plan.steps.push_back(start);
    mcsp::WriteTextFile(argv[2], mcsp::PlanToJson(sc, plan));
    std::printf("%s: start step written to %s\n", sc.name.c_str(), argv[2]);
    return 0;
  } catch (const mcsp::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}

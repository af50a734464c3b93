// mcsp-validate SCENARIO PLAN: re-checks a plan file with the independent validator alone and
// prints the worst residual of each kind. Exit 0 when valid, 1 when not, 2 on bad input.
#include <cstdio>
#include <iostream>
#include <limits>
#include <optional>
#include <string>

#include "cli/command.h"
#include "coordinator/best_first_stance_planner.h"
#include "coordinator/plan_motion.h"
#include "core/error.h"
#include "io/plan_io.h"
#include "io/scenario_loader.h"
#include "solver/solver_options.h"

int main(int argc, char** argv) {
  std::string scenario_path, plan_path;
  mcsp::cli::Command cmd(
      "mcsp-validate", "mcsp-validate SCENARIO PLAN.pb|PLAN.pbtxt",
      "  Checks every step of the plan: contact residuals, polygon inclusion, static\n"
      "  equilibrium, friction, joint limits, torques, collisions, adjacency; and, when\n"
      "  the plan holds its motion (mcsp-motion), every motion sample alike, the clearance\n"
      "  of lift-off and approach, and the step bounds between samples.");
  cmd.app().add_option("SCENARIO", scenario_path, "the scenario file")->required()->type_name("");
  cmd.app()
      .add_option("PLAN", plan_path, "the plan file, binary (.pb) or text (.pbtxt)")
      ->required()
      ->type_name("");
  cmd.app().footer("  Exit 0 valid, 1 invalid, 2 bad input.");
  if (const std::optional<int> exit = cmd.Parse(argc, argv)) return *exit;
  try {
    const mcsp::Scenario sc = mcsp::LoadScenarioFile(scenario_path).scenario;
    const mcsp::Plan plan = mcsp::ReadPlanFile(plan_path, sc);
    const mcsp::ValidationReport r =
        mcsp::ValidatePlanSteps(sc.system, plan, mcsp::SolverOptions().collision_margin);
    const mcsp::ValidationTolerances tol;
    std::printf("%zu steps\n", plan.steps.size());
    std::printf("contact residual      %.3e (tolerance %.1e)\n", r.max_contact_residual,
                tol.contact);
    std::printf("polygon inclusion     %.3e (tolerance %.1e)\n", r.max_inclusion_violation,
                tol.inclusion);
    std::printf("equilibrium residual  %.3e (tolerance %.1e)\n", r.max_equilibrium_residual,
                tol.equilibrium);
    std::printf("friction violation    %.3e (tolerance %.1e)\n", r.max_friction_violation,
                tol.friction);
    std::printf("joint limit violation %.3e (tolerance %.1e)\n", r.max_joint_limit_violation,
                tol.joint_limit);
    std::printf("torque violation      %.3e (tolerance %.1e)\n", r.max_torque_violation,
                tol.torque);
    if (r.min_distance == -std::numeric_limits<double>::infinity()) {
      std::printf("minimum distance      shapes intersect (margin %.3f)\n",
                  mcsp::SolverOptions().collision_margin);
    } else {
      std::printf("minimum distance      %.4f m (margin %.3f)\n", r.min_distance,
                  mcsp::SolverOptions().collision_margin);
    }
    std::printf("collision pairs       %d checked at each step, at least\n",
                plan.steps.empty() ? 0 : r.collision_pairs);
    for (const std::string& f : r.failures) std::printf("FAIL %s\n", f.c_str());
    bool ok = r.ok;
    if (!plan.motion.empty()) {
      // The motion between the steps (mcsp-motion), held to the bounds it was sampled with.
      const mcsp::MotionValidationReport m = mcsp::ValidatePlanMotion(
          sc.system, plan, plan.motion_options, mcsp::SolverOptions().collision_margin);
      std::printf("motion                %zu transitions, %d samples\n", plan.motion.size(),
                  m.samples);
      std::printf("motion contacts       %.3e, equilibrium %.3e, friction %.3e, torque %.3e\n",
                  m.worst.max_contact_residual, m.worst.max_equilibrium_residual,
                  m.worst.max_friction_violation, m.worst.max_torque_violation);
      std::printf("motion clearance      %.3e (tolerance %.1e)\n", m.max_clearance_residual,
                  tol.contact);
      std::printf("motion largest step   %.4f rad (bound %.4f), %.4f m (bound %.4f)\n",
                  m.largest_step.joint, plan.motion_options.max_joint_step, m.largest_step.body,
                  plan.motion_options.max_body_step);
      std::printf("motion min distance   %.4f m (margin %.3f)\n", m.worst.min_distance,
                  mcsp::SolverOptions().collision_margin);
      for (const std::string& f : m.failures) std::printf("FAIL motion %s\n", f.c_str());
      ok = ok && m.ok;
    }
    std::printf("%s\n", ok ? "valid" : "INVALID");
    return ok ? 0 : 1;
  } catch (const mcsp::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}

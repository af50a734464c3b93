# mcsp::planner — the stance search (Algorithm 2), the Evaluator seam and its in-process
# implementation. mcsp::fleet_coordinator — the DDS evaluator and the local fleet launcher.
# Programs: mcsp-plan, mcsp-coordinator, mcsp-check, mcsp-validate.
add_library(mcsp_planner STATIC
  best_first_stance_planner.cc
  discrete_stance_planner.cc
  in_process_evaluator.cc
  plan_motion.cc
  planning_goal.cc
  stance_tree.cc
  stance_distance.cc
  stance_planner.cc
)
add_library(mcsp::planner ALIAS mcsp_planner)
mcsp_layer(mcsp_planner coordinator)
target_link_libraries(mcsp_planner PUBLIC mcsp::core mcsp::solver)
target_compile_options(mcsp_planner PRIVATE ${MCSP_WARNINGS})

add_library(mcsp_plan_command STATIC plan_command.cc child_process.cc dds_evaluator.cc local_fleet.cc
            local_fleet_command.cc
            simulated_fleet.cc
            query_fingerprint.cc fleet_roster.cc)
target_link_libraries(mcsp_plan_command PUBLIC mcsp::planner mcsp::io mcsp::transport
                      PRIVATE mcsp::cli)  # the command line of mcsp-plan and mcsp-coordinator
target_compile_options(mcsp_plan_command PRIVATE ${MCSP_WARNINGS})

add_executable(mcsp-plan mcsp_plan.cc)
target_link_libraries(mcsp-plan PRIVATE mcsp_plan_command)
target_compile_options(mcsp-plan PRIVATE ${MCSP_WARNINGS})

add_executable(mcsp-motion mcsp_motion.cc)
target_link_libraries(mcsp-motion PRIVATE mcsp_plan_command)
target_compile_options(mcsp-motion PRIVATE ${MCSP_WARNINGS})

add_executable(mcsp-coordinator mcsp_coordinator.cc)
target_link_libraries(mcsp-coordinator PRIVATE mcsp_plan_command)
target_compile_options(mcsp-coordinator PRIVATE ${MCSP_WARNINGS})

# mcsp-check lives here, not in io/: it reports what the planner will see (the goal's stance,
# the collision pairs), which needs the layers above io.
add_executable(mcsp-check mcsp_check.cc)
target_link_libraries(mcsp-check PRIVATE mcsp::io mcsp::planner mcsp::cli)
target_compile_options(mcsp-check PRIVATE ${MCSP_WARNINGS})

add_executable(mcsp-validate mcsp_validate.cc)
target_link_libraries(mcsp-validate PRIVATE mcsp::planner mcsp::io mcsp::cli)
target_compile_options(mcsp-validate PRIVATE ${MCSP_WARNINGS})

# mcsp-surfaces proposes contact surfaces from a URDF's collision geometry (core's flat faces).
add_executable(mcsp-surfaces mcsp_surfaces.cc)
target_link_libraries(mcsp-surfaces PRIVATE mcsp::io mcsp::cli)
target_compile_options(mcsp-surfaces PRIVATE ${MCSP_WARNINGS})

# mcsp-fleet lists the workers of a domain and tag (and the plans running there).
add_executable(mcsp-fleet mcsp_fleet.cc)
target_link_libraries(mcsp-fleet PRIVATE mcsp_plan_command mcsp::cli)
target_compile_options(mcsp-fleet PRIVATE ${MCSP_WARNINGS})

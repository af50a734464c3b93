# mcsp::planner — the stance search (Algorithm 2), the Evaluator seam and its in-process
# implementation; mcsp-plan.
add_library(mcsp_planner STATIC
  best_first_stance_planner.cc
  discrete_stance_planner.cc
  in_process_evaluator.cc
  planning_goal.cc
  stance_tree.cc
  stance_distance.cc
)
add_library(mcsp::planner ALIAS mcsp_planner)
target_link_libraries(mcsp_planner PUBLIC mcsp::core mcsp::solver)
target_compile_options(mcsp_planner PRIVATE ${MCSP_WARNINGS})

add_executable(mcsp-plan mcsp_plan.cc)
target_link_libraries(mcsp-plan PRIVATE mcsp::planner mcsp::io)
target_compile_options(mcsp-plan PRIVATE ${MCSP_WARNINGS})

add_executable(mcsp-validate mcsp_validate.cc)
target_link_libraries(mcsp-validate PRIVATE mcsp::planner mcsp::io)
target_compile_options(mcsp-validate PRIVATE ${MCSP_WARNINGS})

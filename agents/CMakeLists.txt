# The solving processes: mcsp-agent (one per robot) and mcsp-solver (joint solver workers).
add_library(mcsp_agents STATIC scenario_message_load.cc work_admission.cc worker_loop.cc worker_main.cc)
mcsp_layer(mcsp_agents agents)
target_link_libraries(mcsp_agents PUBLIC mcsp::transport mcsp::solver mcsp::io
                  PRIVATE mcsp::cli)  # worker_main.cc: the workers' command line
target_compile_options(mcsp_agents PRIVATE ${MCSP_WARNINGS})

add_executable(mcsp-agent mcsp_agent.cc)
target_link_libraries(mcsp-agent PRIVATE mcsp_agents)
add_executable(mcsp-solver mcsp_solver.cc)
target_link_libraries(mcsp-solver PRIVATE mcsp_agents)

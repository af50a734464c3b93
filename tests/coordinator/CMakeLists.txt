mcsp_add_test(planner_test SOURCES planner_test.cc DEPS mcsp::planner mcsp::io)

add_test(NAME mcsp_plan_cli
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plan_cli_test.sh $<TARGET_FILE:mcsp-plan>
                 ${PROJECT_SOURCE_DIR}/scenarios/biped_flat.pbtxt)

add_test(NAME mcsp_validate_cli
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validate_cli_test.sh $<TARGET_FILE:mcsp-plan>
                 $<TARGET_FILE:mcsp-validate> ${PROJECT_SOURCE_DIR})

mcsp_add_test(query_fingerprint_test SOURCES query_fingerprint_test.cc DEPS mcsp_plan_command)
# The fleet scheduler on an in-memory channel and clock: no DDS, no processes.
mcsp_add_test(fleet_scheduler_test SOURCES fleet_scheduler_test.cc DEPS mcsp_plan_command mcsp::io)
target_include_directories(fleet_scheduler_test PRIVATE ${PROJECT_SOURCE_DIR})

mcsp_add_test(planning_goal_test SOURCES planning_goal_test.cc DEPS mcsp::planner mcsp::io)

# What mcsp-fleet lists, from statuses given in memory.
mcsp_add_test(fleet_roster_test SOURCES fleet_roster_test.cc DEPS mcsp_plan_command)

# The fleet on a virtual clock (mcsp-bench-plans --simulate-workers).
mcsp_add_test(simulated_fleet_test SOURCES simulated_fleet_test.cc DEPS mcsp_plan_command mcsp::io)

mcsp_add_test(plan_motion_test SOURCES plan_motion_test.cc DEPS mcsp::planner mcsp::io)

add_test(NAME mcsp_motion_cli
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/motion_cli_test.sh $<TARGET_FILE:mcsp-plan>
                 $<TARGET_FILE:mcsp-motion> $<TARGET_FILE:mcsp-validate> ${PROJECT_SOURCE_DIR})
set_tests_properties(mcsp_motion_cli PROPERTIES TIMEOUT 300)

# biped_terrain's motion through the fleet and in-process (every transition of the hill walk).
add_test(NAME mcsp_motion_biped_terrain
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/motion_fleet_test.sh $<TARGET_FILE:mcsp-plan>
                 $<TARGET_FILE:mcsp-motion> $<TARGET_FILE:mcsp-validate>
                 ${PROJECT_SOURCE_DIR}/scenarios/biped_terrain.pbtxt)
set_tests_properties(mcsp_motion_biped_terrain PROPERTIES TIMEOUT 900)

mcsp_add_test(wire_conversion_test SOURCES wire_conversion_test.cc
              DEPS mcsp::transport mcsp::io CycloneDDS::ddsc)
target_include_directories(wire_conversion_test PRIVATE ${PROJECT_BINARY_DIR}/transport)

# Multi-process tests: they start the fleet's programs, so those must be built first.
mcsp_add_test(fleet_test SOURCES fleet_test.cc fleet_harness.cc
              DEPS mcsp_plan_command)
target_include_directories(fleet_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(fleet_test mcsp-plan mcsp-coordinator mcsp-agent mcsp-solver mcsp-fleet)

# The fleet without DDS Security against a participant that knows its types (issue 17).
mcsp_add_test(fleet_attack_test SOURCES fleet_attack_test.cc fleet_harness.cc
              DEPS mcsp_plan_command mcsp_agents)
target_include_directories(fleet_attack_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(fleet_attack_test mcsp-coordinator mcsp-agent mcsp-solver)

# Two hosts in network namespaces (root only; skipped elsewhere with exit code 77).
add_test(NAME fleet_netns
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/netns_fleet_test.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(fleet_netns PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# A coupled scenario (table_carry, shortened) through the fleet, its plan validated.
add_test(NAME fleet_coupled_table_carry
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/coupled_fleet_test.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(fleet_coupled_table_carry PROPERTIES TIMEOUT 900)

# The fleet under DDS Security (identities from deploy/security/make-security.sh): a secured
# plan equals the in-process one, strangers and foreign-CA identities are never matched, a
# worker identity may not coordinate; and the secured fleet across two network namespaces
# (root only; skipped elsewhere with exit code 77).
add_test(NAME fleet_secure
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/secure_fleet_test.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(fleet_secure PROPERTIES TIMEOUT 300)
add_test(NAME fleet_secure_netns
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/secure_fleet_test.sh --netns ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(fleet_secure_netns PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

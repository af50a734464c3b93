mcsp_add_test(models_test SOURCES models_test.cc DEPS mcsp::io)

add_test(NAME models_reproducible_and_check_urdf
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/models_reproducible_test.sh ${PROJECT_SOURCE_DIR})

mcsp_add_test(scenario_starts_test SOURCES scenario_starts_test.cc DEPS mcsp::planner mcsp::io)

mcsp_add_test(scenario_variants_test SOURCES scenario_variants_test.cc DEPS mcsp::planner mcsp::io
              TIMEOUT 900)

# A third-party humanoid with meshes (DRC-Hubo from Debian's dart-doc, which scripts/setup.sh
# installs) walks and steps up through the fleet; validated, and drawn when the viewer is built.
set(third_party_view "")
if(MCSP_VIEWER_ENABLED)
  set(third_party_view ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/mcsp-view)
endif()
add_test(NAME third_party_drchubo_step
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/third_party_robot_test.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR} ${third_party_view})
set_tests_properties(third_party_drchubo_step PROPERTIES TIMEOUT 700)

add_test(NAME surfaces_from_geometry
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/surfaces_from_geometry_test.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(surfaces_from_geometry PROPERTIES TIMEOUT 400)

add_test(NAME third_party_wam_table
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/third_party_arm_test.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR} ${third_party_view})
set_tests_properties(third_party_wam_table PROPERTIES TIMEOUT 400)

mcsp_add_test(models_test SOURCES models_test.cc DEPS mcsp::io)

add_test(NAME models_reproducible_and_check_urdf
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/models_reproducible_test.sh ${PROJECT_SOURCE_DIR})

mcsp_add_test(scenario_starts_test SOURCES scenario_starts_test.cc DEPS mcsp::planner mcsp::io)

mcsp_add_test(scenario_variants_test SOURCES scenario_variants_test.cc DEPS mcsp::planner mcsp::io
              TIMEOUT 900)

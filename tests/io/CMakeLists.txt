mcsp_add_test(io_test
  SOURCES urdf_loader_test.cc scenario_loader_test.cc plan_json_test.cc mesh_test.cc
  DEPS mcsp::io mcsp::proto nlohmann_json::nlohmann_json)

add_test(NAME mcsp_check_cli
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_cli_test.sh $<TARGET_FILE:mcsp-check>
                 ${PROJECT_SOURCE_DIR}/scenarios/biped_flat.pbtxt)

# Hostile input at every command's boundary: bad numbers, files that are not regular, flags.
add_test(NAME hostile_input_cli
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hostile_input_test.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(hostile_input_cli PROPERTIES TIMEOUT 300)

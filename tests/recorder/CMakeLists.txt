# The MCAP format on its own: writer, reader, recovery, truncation and corruption at many offsets.
mcsp_add_test(mcap_test SOURCES mcap_test.cc DEPS mcsp::mcap TIMEOUT 120)

# mcsp-record and mcsp-replay with the fleet, ddsperf and the npm validator (js/validate.mjs,
# packages installed by scripts/setup.sh). Tests needing node are skipped without it. Serial:
# replayed timing is compared within 100 ms, which a loaded 2-core machine (ctest -j2) broke.
mcsp_add_test(recorder_test SOURCES recorder_test.cc ../fleet/fleet_harness.cc
              DEPS mcsp_plan_command mcsp::mcap nlohmann_json::nlohmann_json TIMEOUT 300
                   RUN_SERIAL)
target_include_directories(recorder_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(recorder_test PRIVATE
  MCSP_RECORDER_JS="${CMAKE_CURRENT_SOURCE_DIR}/js")
if(MCSP_NODE)
  target_compile_definitions(recorder_test PRIVATE MCSP_NODE="${MCSP_NODE}")
endif()
add_dependencies(recorder_test mcsp-record mcsp-replay mcsp-plan mcsp-coordinator mcsp-agent
                 mcsp-solver)

# DDS applications with types mcsp does not know (probe_types.idl), for type discovery
# (probe_publisher) and for samples a recorder cannot keep (rival_writers).
idlc_generate(TARGET mcsp_probe_types_idl FILES ${CMAKE_CURRENT_SOURCE_DIR}/probe_types.idl
              WARNINGS no-implicit-extensibility)
foreach(probe probe_publisher rival_writers)
  add_executable(${probe} ${probe}.cc)
  target_link_libraries(${probe} PRIVATE mcsp_probe_types_idl CycloneDDS::ddsc)
  target_include_directories(${probe} PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  target_compile_options(${probe} PRIVATE ${MCSP_WARNINGS})
  set_target_properties(${probe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_dependencies(recorder_test ${probe})
endforeach()

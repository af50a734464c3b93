# libFuzzer targets (MCSP_FUZZ=ON, clang only): every input kind a user or a peer hands mcsp.
# scripts/fuzz.sh builds them with the sanitizers, seeds them and runs each for a set time.
foreach(target fuzz_scenario fuzz_urdf fuzz_plan fuzz_mcap fuzz_wire)
  add_executable(${target} ${target}.cc)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${target} PRIVATE MCSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(${target} PRIVATE ${MCSP_WARNINGS})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
target_link_libraries(fuzz_scenario PRIVATE mcsp::io)
target_link_libraries(fuzz_urdf PRIVATE mcsp::io)
target_link_libraries(fuzz_plan PRIVATE mcsp::planner mcsp::io)
target_link_libraries(fuzz_mcap PRIVATE mcsp::mcap)
# The wire types' header and descriptors come from idlc, in transport's binary folder.
target_link_libraries(fuzz_wire PRIVATE mcsp_agents mcsp::planner CycloneDDS::ddsc)
target_include_directories(fuzz_wire PRIVATE ${CMAKE_BINARY_DIR}/transport)

add_executable(fuzz_seeds fuzz_seeds.cc)
target_link_libraries(fuzz_seeds PRIVATE mcsp::planner mcsp::io mcsp::mcap mcsp::transport
                                         CycloneDDS::ddsc)
target_include_directories(fuzz_seeds PRIVATE ${CMAKE_BINARY_DIR}/transport ${PROJECT_SOURCE_DIR})
target_compile_definitions(fuzz_seeds PRIVATE MCSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(fuzz_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)

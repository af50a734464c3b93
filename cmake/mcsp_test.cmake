# mcsp_add_test(NAME SOURCES a.cc b.cc DEPS mcsp::core ... [TIMEOUT SECONDS] [RUN_SERIAL])
# One gtest executable per test file group, discovered into ctest case by case; TIMEOUT bounds
# each case (otherwise ctest's default applies).
function(mcsp_add_test name)
  cmake_parse_arguments(ARG "RUN_SERIAL" "TIMEOUT" "SOURCES;DEPS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${MCSP_WARNINGS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})  # tests see everything
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    MCSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MCSP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # Only properties with a value: an empty one would swallow the name of the next.
  set(properties)
  if(ARG_ENVIRONMENT)
    list(APPEND properties ENVIRONMENT "${ARG_ENVIRONMENT}")
  endif()
  if(ARG_TIMEOUT)
    list(APPEND properties TIMEOUT ${ARG_TIMEOUT})
  endif()
  # Tests that measure timing must not share the machine with other tests (ctest -j).
  if(ARG_RUN_SERIAL)
    list(APPEND properties RUN_SERIAL TRUE)
  endif()
  if(properties)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

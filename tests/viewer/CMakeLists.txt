# Viewer tests: node test scripts in viewer/test, the browser ones in Debian's headless Chromium
# (playwright-core). Plans come from the planner in fixtures: biped_flat plans in seconds, whole,
# and with its motion (mcsp-plan --motion) in some twenty;
# table_carry and dexterous_ball do not plan yet, and biped_terrain takes half a minute, so their
# start step alone is viewed (one humanoid on the hill, two with a table, four fingers and a ball).
if(NOT MCSP_VIEWER_ENABLED)
  return()
endif()

add_executable(start_plan_json start_plan_json.cc)
target_link_libraries(start_plan_json PRIVATE mcsp::planner mcsp::io)
target_compile_options(start_plan_json PRIVATE ${MCSP_WARNINGS})
target_include_directories(start_plan_json PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(start_plan_json PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

set(viewer_dir ${PROJECT_SOURCE_DIR}/viewer)
set(plans ${CMAKE_CURRENT_BINARY_DIR})
set(mcsp_view ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/mcsp-view)

# --in-process: the viewer tests need a plan, not the DDS fleet.
add_test(NAME viewer_plan_biped_flat
         COMMAND $<TARGET_FILE:mcsp-plan> ${PROJECT_SOURCE_DIR}/scenarios/biped_flat.pbtxt
                 --in-process --quiet --json ${plans}/biped_flat.json)
set_tests_properties(viewer_plan_biped_flat PROPERTIES
  FIXTURES_SETUP viewer_biped_flat LABELS viewer TIMEOUT 300)
# The same plan with the quasi-static motion between its steps, for the playback and videos.
add_test(NAME viewer_plan_biped_flat_motion
         COMMAND $<TARGET_FILE:mcsp-plan> ${PROJECT_SOURCE_DIR}/scenarios/biped_flat.pbtxt
                 --in-process --motion --quiet --json ${plans}/biped_flat_motion.json)
set_tests_properties(viewer_plan_biped_flat_motion PROPERTIES
  FIXTURES_SETUP viewer_biped_flat_motion LABELS viewer TIMEOUT 300)
set(viewed_plans biped_flat biped_flat_motion)
foreach(scenario biped_terrain table_carry dexterous_ball)
  add_test(NAME viewer_plan_${scenario}_start
           COMMAND $<TARGET_FILE:start_plan_json> ${PROJECT_SOURCE_DIR}/scenarios/${scenario}.pbtxt
                   ${plans}/${scenario}_start.json)
  set_tests_properties(viewer_plan_${scenario}_start PROPERTIES
    FIXTURES_SETUP viewer_${scenario}_start LABELS viewer TIMEOUT 300)
  list(APPEND viewed_plans ${scenario}_start)
endforeach()

# Plan checks, hull and step lists: no browser.
add_test(NAME viewer_unit COMMAND ${MCSP_NODE} --test ${viewer_dir}/test/plan_test.mjs)
set_tests_properties(viewer_unit PROPERTIES LABELS viewer TIMEOUT 60)
add_test(NAME viewer_motion_unit COMMAND ${MCSP_NODE} --test ${viewer_dir}/test/motion_test.mjs)
set_tests_properties(viewer_motion_unit PROPERTIES LABELS viewer TIMEOUT 60)

# Browser tests take the one Chromium lock: two at once on two cores only slow each other.
foreach(plan ${viewed_plans})
  add_test(NAME viewer_page_${plan} COMMAND ${MCSP_NODE} ${viewer_dir}/test/page_test.mjs)
  set_tests_properties(viewer_page_${plan} PROPERTIES
    ENVIRONMENT "MCSP_PLAN=${plans}/${plan}.json"
    FIXTURES_REQUIRED viewer_${plan} RESOURCE_LOCK chromium LABELS "viewer;browser" TIMEOUT 240)
endforeach()

add_test(NAME viewer_broken_plans COMMAND ${MCSP_NODE} ${viewer_dir}/test/broken_test.mjs)
set_tests_properties(viewer_broken_plans PROPERTIES
  ENVIRONMENT "MCSP_PLAN=${plans}/biped_flat.json"
  FIXTURES_REQUIRED viewer_biped_flat RESOURCE_LOCK chromium LABELS "viewer;browser" TIMEOUT 180)

add_test(NAME viewer_mcsp_view_cli COMMAND ${MCSP_NODE} ${viewer_dir}/test/mcsp_view_test.mjs)
set_tests_properties(viewer_mcsp_view_cli PROPERTIES
  ENVIRONMENT "MCSP_PLAN=${plans}/biped_flat.json;MCSP_VIEW=${mcsp_view}"
  FIXTURES_REQUIRED viewer_biped_flat RESOURCE_LOCK chromium LABELS "viewer;browser" TIMEOUT 300)

# The motion: playback on the page, and mcsp-view --gif/--mp4 (their video checks skip, saying
# so, where ffmpeg is not installed).
add_test(NAME viewer_motion_page COMMAND ${MCSP_NODE} ${viewer_dir}/test/motion_page_test.mjs)
set_tests_properties(viewer_motion_page PROPERTIES
  ENVIRONMENT "MCSP_PLAN=${plans}/biped_flat_motion.json"
  FIXTURES_REQUIRED viewer_biped_flat_motion RESOURCE_LOCK chromium LABELS "viewer;browser" TIMEOUT 240)

add_test(NAME viewer_mcsp_view_video COMMAND ${MCSP_NODE} ${viewer_dir}/test/mcsp_view_motion_test.mjs)
set_tests_properties(viewer_mcsp_view_video PROPERTIES
  ENVIRONMENT "MCSP_PLAN=${plans}/biped_flat_motion.json;MCSP_VIEW=${mcsp_view}"
  FIXTURES_REQUIRED viewer_biped_flat_motion RESOURCE_LOCK chromium LABELS "viewer;browser" TIMEOUT 300)

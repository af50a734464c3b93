# The web viewer (viewer/): mcsp-view in build/bin, and the page rebuilt into viewer/dist when its
# sources change. The set-up script installs the npm packages (npm ci) and builds the page once;
# without node_modules there is nothing to build it with, so the rule is left out.
find_program(MCSP_NODE node)
if(NOT MCSP_NODE)
  message(STATUS "node not found: no mcsp-view and no viewer tests (run scripts/setup.sh)")
  set(MCSP_VIEWER_ENABLED OFF PARENT_SCOPE)
  return()
endif()
set(MCSP_VIEWER_ENABLED ON PARENT_SCOPE)
set(MCSP_NODE ${MCSP_NODE} PARENT_SCOPE)

# mcsp-view --version reads the viewer package's version: it must be the project's.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/package.json MCSP_VIEWER_PACKAGE)
string(JSON MCSP_VIEWER_VERSION GET "${MCSP_VIEWER_PACKAGE}" version)
if(NOT MCSP_VIEWER_VERSION STREQUAL PROJECT_VERSION)
  message(FATAL_ERROR "viewer/package.json has version ${MCSP_VIEWER_VERSION}, the project "
                      "${PROJECT_VERSION}: make them equal (mcsp-view --version prints it)")
endif()

# build/bin/mcsp-view runs the script in the source tree, next to its node_modules and dist.
set(MCSP_VIEW_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/bin/mcsp-view.mjs)
configure_file(mcsp-view.in ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/mcsp-view
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                WORLD_READ WORLD_EXECUTE
               @ONLY)

find_program(MCSP_NPM npm)
if(MCSP_NPM AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules)
  file(GLOB MCSP_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*)
  add_custom_command(
    OUTPUT ${CMAKE_CURRENT_SOURCE_DIR}/dist/viewer.js
    COMMAND ${MCSP_NPM} run --silent build
    DEPENDS ${MCSP_VIEWER_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs
            ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "Building the viewer page into viewer/dist"
    VERBATIM)
  add_custom_target(mcsp_viewer_page ALL DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dist/viewer.js)
else()
  message(STATUS "viewer/node_modules missing: the viewer page is not rebuilt (run scripts/setup.sh)")
endif()

# What `cmake --install` lays out (DESIGN: bin/, lib/, include/mcsp/, share/mcsp/) and the CMake
# package another project finds with find_package(mcsp): the libraries a planner is built from
# (mcsp::core, mcsp::io, mcsp::solver, mcsp::planner; mcsp::proto, the file schemas, only as
# what io links), their headers, the programs, the scenarios and models, the DDS profiles, the
# DDS Security kit script, the worker units and the built viewer page.
#
# Programs find their data relative to their own folder (bin/../share/mcsp/...), in the build
# tree as installed: the build tree's share/mcsp holds links into the source tree.
include(CMakePackageConfigHelpers)

set(MCSP_DATA_DIR ${CMAKE_INSTALL_DATADIR}/mcsp)
set(MCSP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/mcsp)

# mcsp_install_library(TARGET NAME FOLDER [EXCLUDE file.h ...]): the static library as mcsp::NAME
# and the headers of FOLDER (not of its subfolders) under include/mcsp/FOLDER, less EXCLUDE: the
# headers of targets in the same folder that are not installed.
function(mcsp_install_library target name folder)
  cmake_parse_arguments(ARG "" "" "EXCLUDE" ${ARGN})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS ${target} EXPORT mcspTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
  file(GLOB headers ${PROJECT_SOURCE_DIR}/${folder}/*.h)
  foreach(excluded IN LISTS ARG_EXCLUDE)
    list(REMOVE_ITEM headers ${PROJECT_SOURCE_DIR}/${folder}/${excluded})
  endforeach()
  install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mcsp/${folder}
          COMPONENT development)
endfunction()

mcsp_install_library(mcsp_core core core)
mcsp_install_library(mcsp_io io io)
mcsp_install_library(mcsp_solver solver solver)
# The coordinator folder's other headers belong to the fleet's launcher and DDS evaluator,
# which only the programs link.
mcsp_install_library(mcsp_planner planner coordinator
                     EXCLUDE child_process.h dds_evaluator.h fleet_channel.h fleet_roster.h local_fleet.h
                             local_fleet_command.h plan_command.h query_fingerprint.h simulated_fleet.h)
set_target_properties(mcsp_proto PROPERTIES EXPORT_NAME proto)
install(TARGETS mcsp_proto EXPORT mcspTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)

install(TARGETS mcsp-plan mcsp-motion mcsp-coordinator mcsp-agent mcsp-solver mcsp-check mcsp-validate
                mcsp-surfaces mcsp-record mcsp-replay mcsp-fleet
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${MCSP_DATA_DIR}/scenarios
        COMPONENT runtime
        FILES_MATCHING PATTERN "*.pbtxt" PATTERN "*.urdf" PATTERN "*.srdf" PATTERN "README.md")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/deploy/cyclonedds/ DESTINATION ${MCSP_DATA_DIR}/cyclonedds
        COMPONENT runtime)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/deploy/security/make-security.sh
        DESTINATION ${MCSP_DATA_DIR}/security COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/deploy/security/README.md DESTINATION ${MCSP_DATA_DIR}/security
        COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/deploy/README.md ${PROJECT_SOURCE_DIR}/deploy/systemd/worker.env.example
        DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)
# Debian wants each package's copyright and compressed changelog in its own doc folder
# (cmake/mcsp_package.cmake); gzip -n: no name or time stamp, the same bytes every build.
execute_process(COMMAND gzip -n -9 -c ${PROJECT_SOURCE_DIR}/deploy/debian/changelog
                OUTPUT_FILE ${CMAKE_BINARY_DIR}/changelog.gz)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/deploy/debian/changelog)
foreach(component_doc runtime:${CMAKE_INSTALL_DOCDIR}
                      development:${CMAKE_INSTALL_DATADIR}/doc/mcsp-dev)
  string(REPLACE ":" ";" parts ${component_doc})
  list(GET parts 0 component)
  list(GET parts 1 doc)
  install(FILES ${PROJECT_SOURCE_DIR}/deploy/debian/copyright ${CMAKE_BINARY_DIR}/changelog.gz
          DESTINATION ${doc} COMPONENT ${component})
endforeach()
# systemd looks in lib/systemd/system of the prefix /usr (Debian 12's /lib is /usr/lib).
install(FILES ${PROJECT_SOURCE_DIR}/deploy/systemd/mcsp-solver@.service
              ${PROJECT_SOURCE_DIR}/deploy/systemd/mcsp-agent@.service
        DESTINATION lib/systemd/system COMPONENT runtime)
if(EXISTS ${PROJECT_SOURCE_DIR}/viewer/dist/viewer.js)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/viewer/dist/ DESTINATION ${MCSP_DATA_DIR}/viewer
          COMPONENT runtime PATTERN "*.map" EXCLUDE)
endif()

# The build tree's share/mcsp, so that build/bin/mcsp-plan finds what an installed one finds.
foreach(link cyclonedds:deploy/cyclonedds scenarios:scenarios)
  string(REPLACE ":" ";" parts ${link})
  list(GET parts 0 name)
  list(GET parts 1 source)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/${MCSP_DATA_DIR})
  if(NOT IS_SYMLINK ${CMAKE_BINARY_DIR}/${MCSP_DATA_DIR}/${name})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${source} ${CMAKE_BINARY_DIR}/${MCSP_DATA_DIR}/${name}
         SYMBOLIC)
  endif()
endforeach()

install(EXPORT mcspTargets NAMESPACE mcsp:: DESTINATION ${MCSP_CMAKE_DIR} COMPONENT development)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/mcspConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/mcspConfig.cmake
                              INSTALL_DESTINATION ${MCSP_CMAKE_DIR}
                              PATH_VARS MCSP_DATA_DIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/mcspConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/mcspConfig.cmake ${CMAKE_BINARY_DIR}/mcspConfigVersion.cmake
        DESTINATION ${MCSP_CMAKE_DIR} COMPONENT development)

# A stripped install (cmake --install --strip, and CPack) strips programs only; the static
# libraries drop their debug information too (mcsp-dev: 49 MB with it).
install(CODE [[
  if(CMAKE_INSTALL_DO_STRIP)
    file(GLOB_RECURSE archives "$ENV{DESTDIR}${CMAKE_INSTALL_PREFIX}/*/libmcsp_*.a")
    foreach(archive IN LISTS archives)
      execute_process(COMMAND strip --strip-debug "${archive}")
    endforeach()
  endif()]] COMPONENT development)

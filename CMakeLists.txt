cmake_minimum_required(VERSION 3.19)  # string(JSON) (viewer/CMakeLists.txt)
# C is required: idlc (Cyclone DDS) emits .c files for the wire types.
project(mcsp VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Every executable lands in build/bin and is named mcsp-*.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(MCSP_BUILD_TESTS "Build the unit and integration tests" ON)
# Sanitizers for every target, e.g. -DMCSP_SANITIZE=address,undefined (scripts/fuzz.sh).
set(MCSP_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list for every target")
# libFuzzer targets in build/fuzz (clang only); every library gets fuzzer coverage.
option(MCSP_FUZZ "Build the libFuzzer targets (tests/fuzz)" OFF)
if(MCSP_SANITIZE)
  add_compile_options(-fsanitize=${MCSP_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${MCSP_SANITIZE})
  if(MCSP_SANITIZE MATCHES "undefined")
    # Eigen 3.4 takes a block of an empty matrix (an environment's zero-column Jacobian) by
    # adding the offset to its null data pointer; UBSan's pointer-overflow check reports that
    # in Eigen's headers on every such call, which would hide everything else.
    add_compile_options(-fno-sanitize=pointer-overflow)
  endif()
endif()
if(MCSP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MCSP_FUZZ needs clang (CXX=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(Protobuf REQUIRED)  # CMake's FindProtobuf: CONFIG mode fails on Debian 12
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(LAPACK REQUIRED)  # dsytrf/dsytrs for the KKT factorization (solver/internal/kkt_ldlt)
find_package(fcl 0.7 REQUIRED)
find_package(CycloneDDS 0.10 REQUIRED)
find_package(assimp 5 REQUIRED)  # collision meshes (STL, COLLADA, OBJ)
find_package(Qhull REQUIRED)     # their convex hulls (Qhull::qhull_r, the reentrant C library)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)  # SRDF files (urdfdom's own parser)
find_package(ZLIB REQUIRED)                  # CRC-32 of MCAP recordings
find_package(CLI11 2.1 REQUIRED CONFIG)      # every program's command line
find_package(nlohmann_json 3.10 REQUIRED)   # plan JSON for the viewer

set(MCSP_WARNINGS -Wall -Wextra -Wpedantic)

include(GNUInstallDirs)

include(cmake/mcsp_layers.cmake)
include(cmake/mcsp_test.cmake)
include(cmake/mcsp_stepping_stones.cmake)

add_subdirectory(idl)
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(solver)
add_subdirectory(transport)
add_subdirectory(cli)
add_subdirectory(coordinator)
add_subdirectory(agents)
add_subdirectory(bench)
add_subdirectory(viewer)

include(cmake/mcsp_install.cmake)
include(cmake/mcsp_package.cmake)

if(MCSP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(MCSP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

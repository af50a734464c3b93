# A project of someone else's: it finds an installed mcsp by find_package and plans with its
# libraries, nothing from mcsp's source or build tree (tests/install/install_test.sh).
cmake_minimum_required(VERSION 3.18)
project(mcsp_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(mcsp 0.1 REQUIRED)

add_executable(plan_biped plan_biped.cc)
target_link_libraries(plan_biped PRIVATE mcsp::planner mcsp::io)
target_compile_definitions(plan_biped PRIVATE MCSP_SCENARIOS="${MCSP_DATA_DIR}/scenarios")

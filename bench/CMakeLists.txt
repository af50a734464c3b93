# Benchmarks: Google Benchmark micro-benchmarks of posture solves and collision distances.
find_package(benchmark REQUIRED)
# Collision distances per call too (distance_bench.cc, with the unit tests' shape cases).
add_executable(mcsp-bench-solver solver_bench.cc distance_bench.cc
               ${PROJECT_SOURCE_DIR}/tests/solver/shape_cases.cc)
target_link_libraries(mcsp-bench-solver PRIVATE mcsp::solver mcsp::io benchmark::benchmark)
target_compile_definitions(mcsp-bench-solver PRIVATE MCSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(mcsp-bench-solver PRIVATE ${MCSP_WARNINGS})
target_include_directories(mcsp-bench-solver PRIVATE ${PROJECT_SOURCE_DIR})

# The scenario table harness (plans whole scenarios; not a Google Benchmark).
add_executable(mcsp-bench-plans plans_bench.cc)
target_link_libraries(mcsp-bench-plans PRIVATE mcsp_plan_command mcsp::cli)
target_compile_definitions(mcsp-bench-plans PRIVATE MCSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(mcsp-bench-plans PRIVATE ${MCSP_WARNINGS})
target_include_directories(mcsp-bench-plans PRIVATE ${PROJECT_SOURCE_DIR})

# What the size of the environment costs the search (the stepping-stones family).
add_executable(mcsp-bench-search search_bench.cc)
target_link_libraries(mcsp-bench-search PRIVATE mcsp::solver mcsp::io benchmark::benchmark)
target_compile_definitions(mcsp-bench-search PRIVATE MCSP_STONES_DIR="${MCSP_STONES_DIR}")
target_compile_options(mcsp-bench-search PRIVATE ${MCSP_WARNINGS})
target_include_directories(mcsp-bench-search PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(mcsp-bench-search mcsp_stepping_stones)

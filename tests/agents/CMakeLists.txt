# Who a worker accepts work from, and how much: pure bookkeeping, no DDS.
mcsp_add_test(work_admission_test SOURCES work_admission_test.cc DEPS mcsp_agents)
# The worker loop on an in-memory channel and clock: real solves, no DDS, no processes.
mcsp_add_test(worker_loop_test SOURCES worker_loop_test.cc DEPS mcsp_agents)
target_include_directories(worker_loop_test PRIVATE ${PROJECT_SOURCE_DIR})

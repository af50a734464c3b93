# Who a worker accepts work from, and how much: pure bookkeeping, no DDS.
mcsp_add_test(work_admission_test SOURCES work_admission_test.cc DEPS mcsp_agents)

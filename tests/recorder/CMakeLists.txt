# The MCAP format on its own: writer, reader, recovery, truncation and corruption at many offsets.
mcsp_add_test(mcap_test SOURCES mcap_test.cc DEPS mcsp::mcap)

mcsp_add_test(io_test
  SOURCES urdf_loader_test.cc scenario_loader_test.cc
  DEPS mcsp::io)

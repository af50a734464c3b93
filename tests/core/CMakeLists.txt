mcsp_add_test(core_test
  SOURCES kinematics_test.cc contact_equations_test.cc stance_test.cc surface_test.cc
          test_robots.cc validator_test.cc collision_geometry_test.cc
          flat_faces_test.cc reach_test.cc input_file_test.cc surface_index_test.cc
  DEPS mcsp::core)

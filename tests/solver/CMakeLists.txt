mcsp_add_test(solver_test
  SOURCES collision_model_test.cc shape_cases.cc inverse_stance_problem_test.cc inverse_stance_solver_test.cc coupled_solve_test.cc independent_collision_checker_test.cc
          ../core/test_robots.cc
          candidate_screen_test.cc contact_exemption_test.cc kkt_ldlt_test.cc
          ipopt_clock_test.cc
  DEPS mcsp::solver mcsp::io PkgConfig::IPOPT)
add_dependencies(solver_test mcsp_stepping_stones)  # EnvironmentPartnersInReach on a field

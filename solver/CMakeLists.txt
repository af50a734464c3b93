# mcsp::solver — inverse stance problems (Ipopt), collision distances (FCL). Never sees DDS.
add_library(mcsp_solver STATIC
  candidate_screen.cc
  collision_constraint.cc
  collision_model.cc
  constraint_term.cc
  contact_constraint.cc
  fcl_collision_checker.cc
  friction_constraint.cc
  heap_reuse.cc
  independent_collision_checker.cc
  support_margin_constraint.cc
  internal/ipopt_adapter.cc
  internal/kkt_ldlt.cc
  internal/ma27_interface.cc
  inverse_stance_problem.cc
  inverse_stance_solver.cc
  nlp_point.cc
  polygon_inclusion_constraint.cc
  posture_cost.cc
  static_equilibrium_constraint.cc
  transition_motion.cc
  unit_quaternion_constraint.cc
)
add_library(mcsp::solver ALIAS mcsp_solver)
mcsp_layer(mcsp_solver solver)
target_link_libraries(mcsp_solver PUBLIC mcsp::core PRIVATE fcl PkgConfig::IPOPT LAPACK::LAPACK)
target_compile_options(mcsp_solver PRIVATE ${MCSP_WARNINGS})

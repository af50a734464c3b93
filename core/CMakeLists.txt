# mcsp::core — robot models and kinematics, surfaces, contacts, stances, adjacency, scenario data.
# Depends on Eigen only.
add_library(mcsp_core STATIC
  adjacency.cc
  collision_geometry.cc
  configuration.cc
  contact.cc
  contact_component.cc
  contact_equations.cc
  contact_patch.cc
  convex_hull.cc
  curved_surface.cc
  flat_faces.cc
  input_file.cc
  inverse_stance_query.cc
  kinematics.cc
  motion_validator.cc
  plan.cc
  quasi_static_motion.cc
  reach.cc
  robot_kind.cc
  robot_model.cc
  robot_system.cc
  stance.cc
  surface.cc
  surface_index.cc
  validator.cc
)
add_library(mcsp::core ALIAS mcsp_core)
mcsp_layer(mcsp_core core)
target_link_libraries(mcsp_core PUBLIC Eigen3::Eigen)
target_compile_options(mcsp_core PRIVATE ${MCSP_WARNINGS})

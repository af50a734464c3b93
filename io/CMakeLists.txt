# mcsp::io — URDF -> RobotModel (urdfdom), SRDF collision pairs (TinyXML), collision meshes ->
# convex hulls (assimp, qhull), and scenario / plan files (protobuf text format).
add_library(mcsp_io STATIC
  convex_hull_builder.cc
  mesh_file.cc
  mesh_hulls.cc
  package_path.cc
  plan_io.cc
  protobuf_input.cc
  scenario_loader.cc
  srdf_file.cc
  urdf_loader.cc
  xml_text.cc
)
add_library(mcsp::io ALIAS mcsp_io)
mcsp_layer(mcsp_io io)
target_link_libraries(mcsp_io PUBLIC mcsp::core
  PRIVATE mcsp::proto urdfdom::urdfdom_model assimp::assimp Qhull::qhull_r
  PkgConfig::TINYXML nlohmann_json::nlohmann_json)
target_compile_options(mcsp_io PRIVATE ${MCSP_WARNINGS})


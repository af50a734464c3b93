# Protobuf schemas of the scenario and plan files. Generated code only; no hand-written sources.
add_library(mcsp_proto STATIC scenario.proto plan.proto)
add_library(mcsp::proto ALIAS mcsp_proto)
target_link_libraries(mcsp_proto PUBLIC protobuf::libprotobuf)
target_include_directories(mcsp_proto PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>)
protobuf_generate(TARGET mcsp_proto LANGUAGE cpp APPEND_PATH)

# fleet.idl (the DDS wire types) is compiled by idlc in transport/CMakeLists.txt: CMake only
# sees generated sources in the folder that generates them.

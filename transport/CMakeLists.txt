# mcsp::transport — the only code that sees Cyclone DDS: the fleet participant (topics, QoS,
# waitset), the conversion between wire and domain types, and the shape checks of samples.
# idlc writes fleet.c/fleet.h into this binary folder; the INTERFACE target carries the .c
# file, so exactly one library (this one) links it.
idlc_generate(TARGET mcsp_fleet_idl FILES ${PROJECT_SOURCE_DIR}/idl/fleet.idl
              WARNINGS no-implicit-extensibility)

add_library(mcsp_transport STATIC
  fleet_participant.cc
  process_lifetime.cc
  message_checks.cc
  wire_conversion.cc
)
add_library(mcsp::transport ALIAS mcsp_transport)
target_link_libraries(mcsp_transport
  PUBLIC mcsp::core mcsp::solver
  PRIVATE mcsp_fleet_idl CycloneDDS::ddsc)
target_include_directories(mcsp_transport PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_compile_options(mcsp_transport PRIVATE ${MCSP_WARNINGS})

# mcsp::mcap — the MCAP file format (transport/mcap/): writer, reader, recovery. Plain C++ with no
# DDS in it, so the format is unit-tested on its own; the recorder and replayer build on it.
add_library(mcsp_mcap STATIC
  mcap/bytes.cc
  mcap/crc32.cc
  mcap/private_records.cc
  mcap/reader.cc
  mcap/recovery.cc
  mcap/writer.cc
)
add_library(mcsp::mcap ALIAS mcsp_mcap)
target_include_directories(mcsp_mcap PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(mcsp_mcap PRIVATE ${MCSP_WARNINGS})

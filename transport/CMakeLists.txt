# mcsp::transport — the only code that sees Cyclone DDS: the fleet participant (topics, QoS,
# waitset), the conversion between wire and domain types, and the shape checks of samples.
# idlc writes fleet.c/fleet.h into this binary folder; the INTERFACE target carries the .c
# file, so exactly one library (this one) links it.
idlc_generate(TARGET mcsp_fleet_idl FILES ${PROJECT_SOURCE_DIR}/idl/fleet.idl
              WARNINGS no-implicit-extensibility)

add_library(mcsp_transport STATIC
  dds_configuration.cc
  dds_domain.cc
  fleet_participant.cc
  fleet_types.cc
  process_lifetime.cc
  message_checks.cc
  wire_conversion.cc
)
add_library(mcsp::transport ALIAS mcsp_transport)
target_link_libraries(mcsp_transport
  PUBLIC mcsp::core
  PRIVATE mcsp_fleet_idl CycloneDDS::ddsc)
target_include_directories(mcsp_transport PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
mcsp_layer(mcsp_transport transport)
target_compile_options(mcsp_transport PRIVATE ${MCSP_WARNINGS})

# mcsp::mcap — the MCAP file format (transport/mcap/): writer, reader, recovery. Plain C++ with no
# DDS in it (only core, for bounded file reads), so the format is unit-tested on its own; the
# recorder and replayer build on it.
add_library(mcsp_mcap STATIC
  mcap/bytes.cc
  mcap/crc32.cc
  mcap/private_records.cc
  mcap/reader.cc
  mcap/recording_file.cc
  mcap/recording_info.cc
  mcap/recovery.cc
  mcap/writer.cc
)
add_library(mcsp::mcap ALIAS mcsp_mcap)
mcsp_layer(mcsp_mcap transport/mcap)
target_link_libraries(mcsp_mcap PRIVATE mcsp::core ZLIB::ZLIB)  # bounded reads; CRC-32
target_compile_options(mcsp_mcap PRIVATE ${MCSP_WARNINGS})

# mcsp::recording — mcsp-record and mcsp-replay (transport/recording/): DDS discovery and
# serialized samples on one side, MCAP on the other. mcsp's own IDL is embedded as the omgidl
# schema text; omgidl readers take no preprocessor directives, so the configuration fails if
# fleet.idl ever gets one.
file(READ ${PROJECT_SOURCE_DIR}/idl/fleet.idl MCSP_FLEET_IDL)
if(MCSP_FLEET_IDL MATCHES "(^|\n)[ \t]*#")
  message(FATAL_ERROR "idl/fleet.idl has a preprocessor directive: MCAP omgidl schemas cannot")
endif()
if(MCSP_FLEET_IDL MATCHES "\\)mcsp_fleet_idl\"")
  message(FATAL_ERROR "idl/fleet.idl contains the raw string delimiter of its embedding")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/idl/fleet.idl)
configure_file(recording/fleet_idl_text.cc.in ${CMAKE_CURRENT_BINARY_DIR}/fleet_idl_text.cc @ONLY)

add_library(mcsp_recording STATIC
  recording/descriptor_codec.cc
  recording/idl_from_types.cc
  recording/raw_serdata.cc
  recording/recorded_qos.cc
  recording/recorder.cc
  recording/replayer.cc
  recording/topic_selection.cc
  ${CMAKE_CURRENT_BINARY_DIR}/fleet_idl_text.cc
)
add_library(mcsp::recording ALIAS mcsp_recording)
target_link_libraries(mcsp_recording PUBLIC mcsp::mcap mcsp::transport CycloneDDS::ddsc)
mcsp_layer(mcsp_recording transport/recording)
target_compile_options(mcsp_recording PRIVATE ${MCSP_WARNINGS})
target_compile_definitions(mcsp_recording PRIVATE MCSP_VERSION="${PROJECT_VERSION}")

add_executable(mcsp-record recording/mcsp_record.cc)
target_link_libraries(mcsp-record PRIVATE mcsp::recording mcsp::cli)
target_compile_options(mcsp-record PRIVATE ${MCSP_WARNINGS})
target_compile_definitions(mcsp-record PRIVATE MCSP_VERSION="${PROJECT_VERSION}")

add_executable(mcsp-replay recording/mcsp_replay.cc)
target_link_libraries(mcsp-replay PRIVATE mcsp::recording mcsp::cli)
target_compile_options(mcsp-replay PRIVATE ${MCSP_WARNINGS})

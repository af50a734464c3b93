// The fleet's topics as data: name, DDS type name, compiled-in descriptor (idlc, from
// idl/fleet.idl) and topic QoS. The recorder reads mcsp's own types from here instead of
// asking the network for them. Internal to transport/: it shows Cyclone types.
#pragma once

#include <string>
#include <vector>

#include "dds/dds.h"

namespace mcsp::transport {

struct FleetTopic {
  const char* topic;
  const char* type_name;  // as Cyclone names it: "mcsp::wire::Scenario"
  const dds_topic_descriptor_t* descriptor;
  bool transient_local;
  bool keep_all;
};

const std::vector<FleetTopic>& FleetTopics();

// The compiled-in descriptor of one of mcsp's wire types, or nullptr.
const dds_topic_descriptor_t* FleetDescriptor(const std::string& type_name);

}  // namespace mcsp::transport

// A DDS topic descriptor (the type's name, size, keys, serialization instructions and XTypes
// type information) as bytes, so that a recording carries everything needed to publish its
// samples again, also for types mcsp was not compiled with (a type learnt by type discovery at
// record time has nobody to ask at replay time). Stored as an MCAP attachment per type.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dds/dds.h"

namespace mcsp::transport {

inline constexpr const char* kDescriptorMediaType = "application/x-cyclonedds-topic-descriptor";

std::string EncodeDescriptor(const dds_topic_descriptor_t& d);

// A descriptor rebuilt from bytes, owning its memory. Throws std::runtime_error naming `what`
// if the bytes are not a descriptor.
class OwnedDescriptor {
 public:
  OwnedDescriptor(std::string_view bytes, const std::string& what);
  const dds_topic_descriptor_t* get() const { return desc_.get(); }
  OwnedDescriptor(const OwnedDescriptor&) = delete;
  OwnedDescriptor& operator=(const OwnedDescriptor&) = delete;

 private:
  std::string type_name_;
  std::vector<std::string> key_names_;
  std::vector<dds_key_descriptor_t> keys_;
  std::vector<uint32_t> ops_;
  std::string type_information_, type_mapping_;
  std::unique_ptr<dds_topic_descriptor_t> desc_;
};

}  // namespace mcsp::transport

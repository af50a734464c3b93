// What mcsp accepts of a Cyclone configuration (CYCLONEDDS_URI, mcsp-plan --profile) before
// Cyclone reads it: bounded in size, and no Discovery/Tag longer than a tag mcsp accepts — Cyclone
// 0.10 crashes while announcing a participant whose tag exceeds 64 KiB. The configuration is the
// operator's, so this bounds what a mistake can cost rather than policing its content; files it
// names (file://PATH, or PATH) are checked the same way, ${VAR} expansions are not followed.
#pragma once

#include <cstddef>
#include <string>

#include "transport/fleet_participant.h"  // DomainOptions

namespace mcsp::transport {

// What is wrong with a tag or a Cyclone configuration, if anything.
enum class ConfigurationStatus {
  kAccepted,
  kTagTooLong,            // a --tag longer than kMaxTagLength
  kTagCharacter,          // a --tag character outside A-Z a-z 0-9 . _ -
  kTooLarge,              // the value over kMaxDdsConfigurationBytes
  kRefusedFile,           // a file it names missing, not a regular file, unreadable or too large
  kConfiguredTagTooLong,  // a Discovery/Tag in the configuration longer than kMaxTagLength
};
const char* ToString(ConfigurationStatus s);

// The status, and for a refused value the reason as the commands print it (the flag or
// variable first: "CYCLONEDDS_URI: ...").
struct ConfigurationCheck {
  ConfigurationStatus status = ConfigurationStatus::kAccepted;
  std::string message;
  bool accepted() const { return status == ConfigurationStatus::kAccepted; }
};

// Tags go into Cyclone's XML configuration, so they are held to a character set that cannot
// change its meaning ('<' or '&' would inject configuration) and a length Cyclone copes with
// (65,540 characters crashed it): at most kMaxTagLength of A-Z a-z 0-9 . _ -; empty is accepted.
inline constexpr size_t kMaxTagLength = 128;
ConfigurationCheck CheckTag(const std::string& tag);

// The inline text of the value, and each file it names.
inline constexpr size_t kMaxDdsConfigurationBytes = 1 << 20;

// Whether the value is one mcsp hands to Cyclone: bounded in size, the files it names readable
// and bounded, no Discovery/Tag too long.
ConfigurationCheck CheckDdsConfiguration(const std::string& uri);

// CheckDdsConfiguration of CYCLONEDDS_URI; accepted when it is unset. Every command checks it
// with its flags, so that a bad value exits 2 with the reason before any DDS call.
ConfigurationCheck CheckEnvironmentConfiguration();

// The tag (its message prefixed "--tag: ") and the environment's Cyclone configuration.
ConfigurationCheck CheckDomain(const DomainOptions& domain);

}  // namespace mcsp::transport

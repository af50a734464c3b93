// What mcsp accepts of a Cyclone configuration (CYCLONEDDS_URI, mcsp-plan --profile) before
// Cyclone reads it: bounded in size, and no Discovery/Tag longer than a tag mcsp accepts — Cyclone
// 0.10 crashes while announcing a participant whose tag exceeds 64 KiB. The configuration is the
// operator's, so this bounds what a mistake can cost rather than policing its content; files it
// names (file://PATH, or PATH) are checked the same way, ${VAR} expansions are not followed.
#pragma once

#include <cstddef>
#include <string>

#include "transport/fleet_participant.h"  // DomainOptions, TagProblem

namespace mcsp::transport {

// The inline text of the value, and each file it names.
inline constexpr size_t kMaxDdsConfigurationBytes = 1 << 20;

// Empty when the value is one mcsp hands to Cyclone, else the reason it is not (a file it names
// missing, not a regular file or too large; a tag too long).
std::string DdsConfigurationProblem(const std::string& uri);

// DdsConfigurationProblem of CYCLONEDDS_URI; empty when it is unset. Every command checks it
// with its flags, so that a bad value exits 2 with the reason before any DDS call.
std::string EnvironmentConfigurationProblem();

// Empty when the tag and the environment's Cyclone configuration are ones mcsp accepts, else
// what is wrong, as the commands report it.
std::string DomainProblem(const DomainOptions& domain);

}  // namespace mcsp::transport

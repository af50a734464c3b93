// Joining a DDS domain the way every mcsp process does: the user's CYCLONEDDS_URI profile,
// with the run's Discovery/Tag appended as one more fragment (later fragments win), in an
// explicitly created domain so that the tag applies to this process's participants.
// Internal to transport/: it shows Cyclone types.
#pragma once

#include <string>

#include "dds/dds.h"
#include "transport/fleet_participant.h"  // DomainOptions, TransportError

namespace mcsp::transport {

// The participant and, if a tag was given, the domain entity it lives in (0 otherwise), shared
// by this process's participants of that domain id. DeleteDomainParticipant ends both.
struct DomainParticipant {
  dds_entity_t domain = 0;
  dds_entity_t participant = 0;
  uint32_t domain_id = 0;
};

// Throws TransportError naming the DDS call and CYCLONEDDS_URI if it fails.
DomainParticipant CreateDomainParticipant(const DomainOptions& options);

// Deletes the participant, and the domain entity with its last participant; safe on a
// zero-initialised value.
void DeleteDomainParticipant(const DomainParticipant& dp);

}  // namespace mcsp::transport

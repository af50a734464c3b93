// Joining a DDS domain the way every mcsp process does: the user's CYCLONEDDS_URI profile,
// with the run's Discovery/Tag appended as one more fragment (later fragments win), in an
// explicitly created domain so that the tag applies to this process's participants.
// Internal to transport/: it shows Cyclone types.
#pragma once

#include <string>

#include "dds/dds.h"
#include "transport/fleet_participant.h"  // DomainOptions, TransportError

namespace mcsp::transport {

// The participant and, if a tag was given, the domain entity created for it (0 otherwise),
// which the caller deletes after the participant.
struct DomainParticipant {
  dds_entity_t domain = 0;
  dds_entity_t participant = 0;
};

// Throws TransportError naming the DDS call and CYCLONEDDS_URI if it fails.
DomainParticipant CreateDomainParticipant(const DomainOptions& options);

// Deletes both entities (participant first); safe on a zero-initialised value.
void DeleteDomainParticipant(const DomainParticipant& dp);

}  // namespace mcsp::transport

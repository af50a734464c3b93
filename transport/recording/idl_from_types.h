// OMG IDL text for a type learnt through DDS type discovery, written from its XTypes complete
// type objects, so that a recording of a foreign type carries a schema Foxglove can decode with
// (MCAP schema encoding "omgidl"). Only what the omgidl readers understand is written: structs
// (final, appendable, mutable; keys, optional members; inheritance flattened into the derived
// struct), enums, unions, typedefs, strings, sequences and arrays of those. Anything else
// (maps, bitsets, bitmasks, wide strings) is reported as the reason no text could be made.
#pragma once

#include <optional>
#include <string>

#include "dds/dds.h"

namespace mcsp::transport {

// `type_info` as returned by dds_builtintopic_get_endpoint_type_info; the type objects are
// looked up through `participant` (waiting up to `timeout`). Returns nullopt and says why in
// `why` when no text can be made.
std::optional<std::string> IdlFromTypeInformation(dds_entity_t participant,
                                                  const dds_typeinfo_t* type_info,
                                                  dds_duration_t timeout, std::string* why);

}  // namespace mcsp::transport

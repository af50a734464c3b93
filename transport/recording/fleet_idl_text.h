// The text of idl/fleet.idl, embedded at build time: the omgidl schema of mcsp's own wire types
// in recordings (the omgidl readers take no preprocessor directives; CMake checks it has none).
#pragma once

namespace mcsp::transport {

const char* FleetIdlText();

}  // namespace mcsp::transport

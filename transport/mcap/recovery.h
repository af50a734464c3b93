// Rebuilds a recording that was not closed (the recorder was killed, the machine lost power):
// every complete, intact chunk and every attachment and metadata record before the first
// damaged byte is copied, record for record and byte for byte, into a new file, which is then
// closed properly (Data End, summary, footer). Schema and channel ids are kept, so the private
// records that name them stay right.
#pragma once

#include <cstdint>
#include <string>

namespace mcsp::mcap {

struct RecoveryReport {
  bool already_complete = false;  // the file had its summary and a sound data section
  uint64_t messages = 0;
  uint32_t chunks_kept = 0;
  uint32_t chunks_skipped = 0;  // complete chunks whose CRC did not match
  uint64_t bytes_dropped = 0;   // from the first damaged byte to the end of the file
  std::string problem;          // what the scan found, in words
};

// Recovers `path` into `out` (which may be `path`: the result replaces it only once it is
// complete). Throws McapError if `path` is not an MCAP file at all.
RecoveryReport RecoverFile(const std::string& path, const std::string& out,
                           const std::string& library);

}  // namespace mcsp::mcap

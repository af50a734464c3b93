#include "transport/mcap/crc32.h"

#include <zlib.h>

#include <algorithm>
#include <limits>

namespace mcsp::mcap {

// zlib's crc32 is this checksum (state kept un-inverted here, as zlib keeps its own inverted
// inside each call). It takes a length of uInt: larger buffers go in pieces.
void Crc32::Update(const void* data, size_t size) {
  const auto* p = static_cast<const Bytef*>(data);
  uLong crc = ~state_;
  while (size > 0) {
    const size_t n = std::min<size_t>(size, std::numeric_limits<uInt>::max());
    crc = crc32(crc, p, static_cast<uInt>(n));
    p += n;
    size -= n;
  }
  state_ = ~static_cast<uint32_t>(crc);
}

}  // namespace mcsp::mcap

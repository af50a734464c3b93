// CRC-32 as MCAP uses it (the IEEE 802.3 polynomial, reflected, initial value and final XOR
// 0xFFFFFFFF: the checksum of zlib and PNG, computed by zlib). Incremental, because the writer
// checksums the data section as it goes and the reader checksums chunks and the summary piece by
// piece.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace mcsp::mcap {

class Crc32 {
 public:
  void Update(const void* data, size_t size);
  void Update(std::string_view bytes) { Update(bytes.data(), bytes.size()); }
  uint32_t value() const { return ~state_; }

  static uint32_t Of(std::string_view bytes) {
    Crc32 c;
    c.Update(bytes);
    return c.value();
  }

 private:
  uint32_t state_ = 0xFFFFFFFFu;
};

}  // namespace mcsp::mcap

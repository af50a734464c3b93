#include "transport/mcap/crc32.h"

#include <array>

namespace mcsp::mcap {
namespace {

// One table of 256 remainders, built once: a byte at a time is fast enough for recordings
// (chunks of a few MiB) and keeps the code obvious.
std::array<uint32_t, 256> MakeTable() {
  std::array<uint32_t, 256> t{};
  for (uint32_t i = 0; i < 256; ++i) {
    uint32_t r = i;
    for (int k = 0; k < 8; ++k) r = (r & 1u) ? (r >> 1) ^ 0xEDB88320u : r >> 1;
    t[i] = r;
  }
  return t;
}

const std::array<uint32_t, 256>& Table() {
  static const std::array<uint32_t, 256> table = MakeTable();
  return table;
}

}  // namespace

void Crc32::Update(const void* data, size_t size) {
  const auto& t = Table();
  const auto* p = static_cast<const uint8_t*>(data);
  uint32_t s = state_;
  for (size_t i = 0; i < size; ++i) s = t[(s ^ p[i]) & 0xFFu] ^ (s >> 8);
  state_ = s;
}

}  // namespace mcsp::mcap

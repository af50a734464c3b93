#include "transport/mcap/bytes.h"

namespace mcsp::mcap {

void ByteWriter::StringMap(const std::map<std::string, std::string>& m) {
  // The map's byte length comes first: encode the entries aside, then prefix them.
  std::string entries;
  ByteWriter e(&entries);
  for (const auto& [k, v] : m) {
    e.String(k);
    e.String(v);
  }
  String(entries);
}

void ByteWriter::U16U64Map(const std::map<uint16_t, uint64_t>& m) {
  U32(static_cast<uint32_t>(m.size() * 10));
  for (const auto& [k, v] : m) {
    U16(k);
    U64(v);
  }
}

std::map<std::string, std::string> ByteReader::StringMap() {
  const uint64_t at = offset();
  ByteReader r(StringView(), at + 4, what_ + " map");
  std::map<std::string, std::string> m;
  while (r.remaining() > 0) {
    std::string k = r.String();
    m[std::move(k)] = r.String();
  }
  return m;
}

std::map<uint16_t, uint64_t> ByteReader::U16U64Map() {
  const uint64_t at = offset();
  const uint32_t n = U32();
  if (n % 10 != 0) {
    FailAt(at, "map of uint16 to uint64 has " + std::to_string(n) + " bytes, not a multiple of 10");
  }
  std::map<uint16_t, uint64_t> m;
  ByteReader r(Take(n), at + 4, what_ + " map");
  while (r.remaining() > 0) {
    const uint16_t k = r.U16();
    m[k] = r.U64();
  }
  return m;
}

void ByteReader::Fail(const std::string& why) const { FailAt(offset(), why); }

void ByteReader::FailAt(uint64_t at, const std::string& why) const {
  throw McapError("offset " + std::to_string(at) + ": " + what_ + ": " + why);
}

std::string_view ByteReader::Take(uint64_t n) {
  if (n > remaining()) {
    Fail("needs " + std::to_string(n) + " bytes, only " + std::to_string(remaining()) + " left");
  }
  std::string_view s = b_.substr(pos_, n);
  pos_ += n;
  return s;
}

uint64_t ByteReader::Le(int n) {
  std::string_view s = Take(static_cast<uint64_t>(n));
  uint64_t v = 0;
  for (int i = n - 1; i >= 0; --i) v = (v << 8) | static_cast<uint8_t>(s[i]);
  return v;
}

}  // namespace mcsp::mcap

// Little-endian encoding of MCAP's field types (integers, length-prefixed strings and bytes,
// maps), and a bounds-checked cursor for decoding them. Every decoding failure names the file
// offset where it happened, so a broken recording is reported as "FILE: offset N: ...".
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mcsp::mcap {

class McapError : public std::runtime_error {
 public:
  explicit McapError(const std::string& what) : std::runtime_error(what) {}
};

// Appends fields to a byte string.
class ByteWriter {
 public:
  explicit ByteWriter(std::string* out) : out_(out) {}
  void U8(uint8_t v) { out_->push_back(static_cast<char>(v)); }
  void U16(uint16_t v) { Le(v, 2); }
  void U32(uint32_t v) { Le(v, 4); }
  void U64(uint64_t v) { Le(v, 8); }
  void Raw(std::string_view b) { out_->append(b.data(), b.size()); }
  void String(std::string_view s) {  // also "uint32 length-prefixed Bytes"
    U32(static_cast<uint32_t>(s.size()));
    Raw(s);
  }
  void StringMap(const std::map<std::string, std::string>& m);
  void U16U64Map(const std::map<uint16_t, uint64_t>& m);

 private:
  void Le(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_->push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
  }
  std::string* out_;
};

// Reads fields from a span of a file; `base` is the span's offset in the file, for messages.
class ByteReader {
 public:
  ByteReader(std::string_view bytes, uint64_t base, std::string what)
      : b_(bytes), base_(base), what_(std::move(what)) {}
  uint8_t U8() { return static_cast<uint8_t>(Take(1)[0]); }
  uint16_t U16() { return static_cast<uint16_t>(Le(2)); }
  uint32_t U32() { return static_cast<uint32_t>(Le(4)); }
  uint64_t U64() { return Le(8); }
  std::string_view Bytes(uint64_t n) { return Take(n); }
  std::string_view StringView() { return Take(U32()); }
  std::string String() { return std::string(StringView()); }
  std::map<std::string, std::string> StringMap();
  std::map<uint16_t, uint64_t> U16U64Map();
  std::string_view Rest() { return Take(remaining()); }

  uint64_t remaining() const { return b_.size() - pos_; }
  uint64_t offset() const { return base_ + pos_; }  // in the file
  // An McapError at the current offset.
  [[noreturn]] void Fail(const std::string& why) const;
  [[noreturn]] void FailAt(uint64_t file_offset, const std::string& why) const;

 private:
  std::string_view Take(uint64_t n);
  uint64_t Le(int n);

  std::string_view b_;
  uint64_t pos_ = 0;
  uint64_t base_;
  std::string what_;  // what is being read, e.g. "Channel record"
};

}  // namespace mcsp::mcap

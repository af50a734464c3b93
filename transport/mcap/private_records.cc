#include "transport/mcap/private_records.h"

#include "transport/mcap/bytes.h"

namespace mcsp::mcap {
namespace {

void PutInfo(ByteWriter& w, const SampleInfo& info) {
  w.U16(info.channel_id);
  w.U32(info.sequence);
  w.Raw(std::string_view(reinterpret_cast<const char*>(info.writer_guid.data()), 16));
  w.U8(info.instance_state);
  w.U8(info.dispose_follows ? 1 : 0);
  w.String(info.key);
}

SampleInfo GetInfo(ByteReader& r) {
  SampleInfo info;
  info.channel_id = r.U16();
  info.sequence = r.U32();
  const std::string_view g = r.Bytes(16);
  for (size_t i = 0; i < 16; ++i) info.writer_guid[i] = static_cast<uint8_t>(g[i]);
  info.instance_state = r.U8();
  if (info.instance_state != 16 && info.instance_state != 32 && info.instance_state != 64)
    r.Fail("instance state " + std::to_string(info.instance_state) +
           " is not 16 (alive), 32 (disposed) or 64 (no writers)");
  info.dispose_follows = (r.U8() & 1u) != 0;
  info.key = r.StringView();
  return info;
}

}  // namespace

std::string EncodeSampleInfo(const SampleInfo& info) {
  std::string out;
  ByteWriter w(&out);
  PutInfo(w, info);
  return out;
}

std::string EncodeKeySample(const KeySample& s) {
  std::string out;
  ByteWriter w(&out);
  PutInfo(w, s.info);
  w.U64(s.log_time);
  w.U64(s.publish_time);
  w.String(s.key);
  return out;
}

std::string EncodeLoss(const Loss& l) {
  std::string out;
  ByteWriter w(&out);
  w.U64(l.log_time);
  w.String(l.topic);
  w.U64(l.lost);
  w.U64(l.rejected);
  w.String(l.reason);
  return out;
}

SampleInfo DecodeSampleInfo(std::string_view body, uint64_t file_offset) {
  ByteReader r(body, file_offset, "sample info record (0x80)");
  return GetInfo(r);
}

KeySample DecodeKeySample(std::string_view body, uint64_t file_offset) {
  ByteReader r(body, file_offset, "key sample record (0x81)");
  KeySample s;
  s.info = GetInfo(r);
  s.log_time = r.U64();
  s.publish_time = r.U64();
  s.key = r.StringView();
  return s;
}

Loss DecodeLoss(std::string_view body, uint64_t file_offset) {
  ByteReader r(body, file_offset, "loss record (0x82)");
  Loss l;
  l.log_time = r.U64();
  l.topic = r.String();
  l.lost = r.U64();
  l.rejected = r.U64();
  l.reason = r.String();
  return l;
}

}  // namespace mcsp::mcap

#include "transport/mcap/writer.h"

#include <cerrno>
#include <cstring>

#include "transport/mcap/bytes.h"

namespace mcsp::mcap {
namespace {

std::string Encode(const Schema& s) {
  std::string b;
  ByteWriter w(&b);
  w.U16(s.id);
  w.String(s.name);
  w.String(s.encoding);
  w.String(s.data);
  return b;
}

std::string Encode(const Channel& c) {
  std::string b;
  ByteWriter w(&b);
  w.U16(c.id);
  w.U16(c.schema_id);
  w.String(c.topic);
  w.String(c.message_encoding);
  w.StringMap(c.metadata);
  return b;
}

std::string Encode(const ChunkIndex& c) {
  std::string b;
  ByteWriter w(&b);
  w.U64(c.message_start_time);
  w.U64(c.message_end_time);
  w.U64(c.chunk_start_offset);
  w.U64(c.chunk_length);
  w.U16U64Map(c.message_index_offsets);
  w.U64(c.message_index_length);
  w.String(c.compression);
  w.U64(c.compressed_size);
  w.U64(c.uncompressed_size);
  return b;
}

std::string Encode(const AttachmentIndex& a) {
  std::string b;
  ByteWriter w(&b);
  w.U64(a.offset);
  w.U64(a.length);
  w.U64(a.log_time);
  w.U64(a.create_time);
  w.U64(a.data_size);
  w.String(a.name);
  w.String(a.media_type);
  return b;
}

std::string Encode(const MetadataIndex& m) {
  std::string b;
  ByteWriter w(&b);
  w.U64(m.offset);
  w.U64(m.length);
  w.String(m.name);
  return b;
}

std::string Encode(const Statistics& s) {
  std::string b;
  ByteWriter w(&b);
  w.U64(s.message_count);
  w.U16(s.schema_count);
  w.U32(s.channel_count);
  w.U32(s.attachment_count);
  w.U32(s.metadata_count);
  w.U32(s.chunk_count);
  w.U64(s.message_start_time);
  w.U64(s.message_end_time);
  w.U16U64Map(s.channel_message_counts);
  return b;
}

}  // namespace

std::string Writer::Record(uint8_t op, std::string_view body) {
  std::string r;
  r.reserve(9 + body.size());
  ByteWriter w(&r);
  w.U8(op);
  w.U64(body.size());
  w.Raw(body);
  return r;
}

Writer::Writer(const std::string& path, const WriterOptions& options)
    : path_(path), options_(options) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw McapError(path + ": cannot create: " + std::strerror(errno));
  std::string header;
  ByteWriter w(&header);
  w.String(options.profile);
  w.String(options.library);
  Emit(kMagic);
  Emit(Record(static_cast<uint8_t>(Op::kHeader), header));
}

Writer::~Writer() {
  if (!file_) return;
  try {
    Close();
  } catch (...) {
    // A destructor must not throw; a caller that cares about errors calls Close().
    if (file_) std::fclose(file_);
    file_ = nullptr;
  }
}

void Writer::Emit(std::string_view bytes) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size())
    throw McapError(path_ + ": write failed at offset " + std::to_string(offset_) + ": " +
                    std::strerror(errno));
  data_crc_.Update(bytes);
  offset_ += bytes.size();
}

uint16_t Writer::AddSchema(const std::string& name, const std::string& encoding,
                           const std::string& data) {
  for (const auto& [id, s] : schemas_)
    if (s.name == name && s.encoding == encoding && s.data == data) return id;
  const auto id = static_cast<uint16_t>(schemas_.empty() ? 1 : schemas_.rbegin()->first + 1);
  if (id == 0) throw McapError(path_ + ": too many schemas");
  RestoreSchema({id, name, encoding, data});
  return id;
}

uint16_t Writer::AddChannel(uint16_t schema_id, const std::string& topic,
                            const std::string& message_encoding, const StringMap& metadata) {
  for (const auto& [id, c] : channels_)
    if (c.schema_id == schema_id && c.topic == topic && c.message_encoding == message_encoding &&
        c.metadata == metadata)
      return id;
  const auto id = static_cast<uint16_t>(channels_.empty() ? 1 : channels_.rbegin()->first + 1);
  if (id == 0) throw McapError(path_ + ": too many channels");
  RestoreChannel({id, schema_id, topic, message_encoding, metadata});
  return id;
}

void Writer::RestoreSchema(const Schema& s) {
  if (s.id == 0) throw McapError(path_ + ": schema id 0 is invalid");
  auto [it, fresh] = schemas_.emplace(s.id, s);
  if (!fresh &&
      (it->second.name != s.name || it->second.encoding != s.encoding || it->second.data != s.data))
    throw McapError(path_ + ": schema " + std::to_string(s.id) + " is defined twice");
  stats_.schema_count = static_cast<uint16_t>(schemas_.size());
}

void Writer::RestoreChannel(const Channel& c) {
  if (c.schema_id != 0 && !schemas_.count(c.schema_id))
    throw McapError(path_ + ": channel " + std::to_string(c.id) + " names unknown schema " +
                    std::to_string(c.schema_id));
  auto [it, fresh] = channels_.emplace(c.id, c);
  if (!fresh &&
      (it->second.topic != c.topic || it->second.schema_id != c.schema_id ||
       it->second.message_encoding != c.message_encoding || it->second.metadata != c.metadata))
    throw McapError(path_ + ": channel " + std::to_string(c.id) + " is defined twice");
  stats_.channel_count = static_cast<uint32_t>(channels_.size());
}

void Writer::AppendToChunk(Op op, const std::string& body) {
  chunk_ += Record(static_cast<uint8_t>(op), body);
}

void Writer::FlushIfFull() {
  if (chunk_.size() >= options_.chunk_size) FlushChunk();
}

void Writer::EnsureInChunk(uint16_t channel_id) {
  auto it = channels_.find(channel_id);
  if (it == channels_.end())
    throw McapError(path_ + ": unknown channel " + std::to_string(channel_id));
  if (chunk_channels_.count(channel_id)) return;
  const Channel& c = it->second;
  if (c.schema_id != 0 && !chunk_schemas_.count(c.schema_id)) {
    AppendToChunk(Op::kSchema, Encode(schemas_.at(c.schema_id)));
    chunk_schemas_.insert(c.schema_id);
  }
  AppendToChunk(Op::kChannel, Encode(c));
  chunk_channels_.insert(channel_id);
}

void Writer::WriteMessage(const Message& m) {
  if (!file_) throw McapError(path_ + ": already closed");
  FlushIfFull();
  EnsureInChunk(m.channel_id);
  std::string body;
  body.reserve(22 + m.data.size());
  ByteWriter w(&body);
  w.U16(m.channel_id);
  w.U32(m.sequence);
  w.U64(m.log_time);
  w.U64(m.publish_time);
  w.Raw(m.data);
  chunk_index_[m.channel_id].emplace_back(m.log_time, chunk_.size());
  AppendToChunk(Op::kMessage, body);
  if (!chunk_has_messages_ || m.log_time < chunk_start_) chunk_start_ = m.log_time;
  if (!chunk_has_messages_ || m.log_time > chunk_end_) chunk_end_ = m.log_time;
  chunk_has_messages_ = true;

  if (stats_.message_count == 0 || m.log_time < stats_.message_start_time)
    stats_.message_start_time = m.log_time;
  if (stats_.message_count == 0 || m.log_time > stats_.message_end_time)
    stats_.message_end_time = m.log_time;
  ++stats_.message_count;
  ++stats_.channel_message_counts[m.channel_id];
}

void Writer::WritePrivate(uint8_t opcode, uint16_t channel_id, std::string_view body,
                          bool starts_sample) {
  if (!file_) throw McapError(path_ + ": already closed");
  if (opcode < 0x80) throw McapError(path_ + ": private opcodes start at 0x80");
  if (starts_sample) FlushIfFull();
  if (channel_id != 0) EnsureInChunk(channel_id);
  chunk_ += Record(opcode, body);
}

void Writer::WriteAttachment(const Attachment& a) {
  if (!file_) throw McapError(path_ + ": already closed");
  std::string body;
  ByteWriter w(&body);
  w.U64(a.log_time);
  w.U64(a.create_time);
  w.String(a.name);
  w.String(a.media_type);
  w.U64(a.data.size());
  w.Raw(a.data);
  w.U32(Crc32::Of(body));  // the CRC covers every field before it
  const std::string rec = Record(static_cast<uint8_t>(Op::kAttachment), body);
  attachment_indexes_.push_back(
      {offset_, rec.size(), a.log_time, a.create_time, a.data.size(), a.name, a.media_type});
  Emit(rec);
  ++stats_.attachment_count;
  std::fflush(file_);
}

void Writer::WriteMetadata(const Metadata& m) {
  if (!file_) throw McapError(path_ + ": already closed");
  std::string body;
  ByteWriter w(&body);
  w.String(m.name);
  w.StringMap(m.metadata);
  const std::string rec = Record(static_cast<uint8_t>(Op::kMetadata), body);
  metadata_indexes_.push_back({offset_, rec.size(), m.name});
  Emit(rec);
  ++stats_.metadata_count;
  std::fflush(file_);
}

void Writer::FlushChunk() {
  if (!file_ || chunk_.empty()) return;
  ChunkIndex ci;
  ci.message_start_time = chunk_has_messages_ ? chunk_start_ : 0;
  ci.message_end_time = chunk_has_messages_ ? chunk_end_ : 0;
  ci.compressed_size = ci.uncompressed_size = chunk_.size();

  std::string body;
  body.reserve(chunk_.size() + 48);
  ByteWriter w(&body);
  w.U64(ci.message_start_time);
  w.U64(ci.message_end_time);
  w.U64(chunk_.size());
  w.U32(Crc32::Of(chunk_));
  w.String(ci.compression);
  w.U64(chunk_.size());
  w.Raw(chunk_);
  const std::string rec = Record(static_cast<uint8_t>(Op::kChunk), body);
  ci.chunk_start_offset = offset_;
  ci.chunk_length = rec.size();

  // The chunk and its message indexes go out in one piece, then to the disk.
  std::string out = rec;
  const uint64_t index_start = offset_ + rec.size();
  for (const auto& [channel, entries] : chunk_index_) {
    std::string mi;
    ByteWriter m(&mi);
    m.U16(channel);
    m.U32(static_cast<uint32_t>(entries.size() * 16));
    for (const auto& [t, off] : entries) {
      m.U64(t);
      m.U64(off);
    }
    ci.message_index_offsets[channel] = offset_ + out.size();
    out += Record(static_cast<uint8_t>(Op::kMessageIndex), mi);
  }
  ci.message_index_length = offset_ + out.size() - index_start;
  Emit(out);
  std::fflush(file_);
  chunk_indexes_.push_back(std::move(ci));
  ++stats_.chunk_count;

  chunk_.clear();
  chunk_schemas_.clear();
  chunk_channels_.clear();
  chunk_index_.clear();
  chunk_has_messages_ = false;
}

void Writer::Close() {
  if (!file_) return;
  FlushChunk();
  {
    std::string de;
    ByteWriter w(&de);
    w.U32(data_crc_.value());  // every byte before the Data End record
    Emit(Record(static_cast<uint8_t>(Op::kDataEnd), de));
  }

  // Summary: records grouped by opcode, each group indexed by a Summary Offset record.
  const uint64_t summary_start = offset_;
  std::string summary;
  std::vector<std::tuple<uint8_t, uint64_t, uint64_t>> groups;
  auto group = [&](Op op, const std::vector<std::string>& bodies) {
    if (bodies.empty()) return;
    const uint64_t start = summary_start + summary.size();
    for (const std::string& b : bodies) summary += Record(static_cast<uint8_t>(op), b);
    groups.emplace_back(static_cast<uint8_t>(op), start, summary_start + summary.size() - start);
  };
  std::vector<std::string> b;
  for (const auto& [id, s] : schemas_) b.push_back(Encode(s));
  group(Op::kSchema, b);
  b.clear();
  for (const auto& [id, c] : channels_) b.push_back(Encode(c));
  group(Op::kChannel, b);
  b.clear();
  for (const ChunkIndex& c : chunk_indexes_) b.push_back(Encode(c));
  group(Op::kChunkIndex, b);
  b.clear();
  for (const AttachmentIndex& a : attachment_indexes_) b.push_back(Encode(a));
  group(Op::kAttachmentIndex, b);
  b.clear();
  for (const MetadataIndex& m : metadata_indexes_) b.push_back(Encode(m));
  group(Op::kMetadataIndex, b);
  group(Op::kStatistics, {Encode(stats_)});  // after the channels, as the spec requires

  const uint64_t summary_offset_start = summary_start + summary.size();
  for (const auto& [op, start, length] : groups) {
    std::string so;
    ByteWriter w(&so);
    w.U8(op);
    w.U64(start);
    w.U64(length);
    summary += Record(static_cast<uint8_t>(Op::kSummaryOffset), so);
  }

  // Footer: its CRC covers every byte from the summary's start through the footer's
  // summary_offset_start field, the footer's opcode and length included.
  std::string footer_head;
  ByteWriter fw(&footer_head);
  fw.U8(static_cast<uint8_t>(Op::kFooter));
  fw.U64(20);
  fw.U64(summary_start);
  fw.U64(summary_offset_start);
  Crc32 crc;
  crc.Update(summary);
  crc.Update(footer_head);
  std::string tail = summary + footer_head;
  ByteWriter tw(&tail);
  tw.U32(crc.value());
  tw.Raw(kMagic);
  Emit(tail);

  FILE* f = file_;
  file_ = nullptr;
  const bool flushed = std::fflush(f) == 0;
  if (std::fclose(f) != 0 || !flushed)
    throw McapError(path_ + ": closing failed: " + std::strerror(errno));
}

}  // namespace mcsp::mcap

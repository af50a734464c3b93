// Writes an MCAP file as the specification describes it, for recordings that may end at any
// moment: every Message goes into a Chunk (uncompressed, CRC-checked) followed by its Message
// Index records, and each chunk repeats the Schema and Channel records its messages use, so that
// every complete chunk stands alone. A chunk reaches the disk (fflush) when it is full or when
// FlushChunk() is called, so a recorder killed hard loses at most the chunk it was filling.
// Close() writes Data End (with the data section's CRC), the summary (schemas, channels, chunk
// indexes, attachment and metadata indexes, statistics), the summary offsets and the footer.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "transport/mcap/crc32.h"
#include "transport/mcap/records.h"

namespace mcsp::mcap {

struct WriterOptions {
  std::string profile;             // MCAP profile: "" (no well-known profile applies to DDS)
  std::string library;             // who wrote the file
  uint64_t chunk_size = 1u << 20;  // a chunk is written once its records reach this size
};

class Writer {
 public:
  // Creates or truncates `path` and writes the magic and the Header. Throws McapError.
  Writer(const std::string& path, const WriterOptions& options);
  // Closes the file if Close() was not called; errors are swallowed here (call Close()).
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Registers a schema (ids from 1); an identical one is registered once.
  uint16_t AddSchema(const std::string& name, const std::string& encoding, const std::string& data);
  // Registers a channel (ids from 1); an identical one is registered once.
  uint16_t AddChannel(uint16_t schema_id, const std::string& topic,
                      const std::string& message_encoding, const StringMap& metadata);
  // Registers a schema or channel under the id it already has (recovery keeps the ids that
  // the private records refer to). Throws McapError if the id means something else already.
  void RestoreSchema(const Schema& s);
  void RestoreChannel(const Channel& c);

  // A full chunk is written before the message starts a new one, never between a message and
  // the private records written after it: they stay in one chunk.
  void WriteMessage(const Message& m);
  // A private record (opcode >= 0x80) in the current chunk, after the records written before
  // it. `channel_id` (0: none) is the channel it speaks of: its Channel record is put in the
  // chunk first. `starts_sample`: a record that begins a sample of its own (like a message).
  void WritePrivate(uint8_t opcode, uint16_t channel_id, std::string_view body, bool starts_sample);
  // Attachments and Metadata go straight to the data section (they are not allowed in chunks);
  // the chunk being filled stays open.
  void WriteAttachment(const Attachment& a);
  void WriteMetadata(const Metadata& m);

  void FlushChunk();
  void Close();

  const Statistics& statistics() const { return stats_; }
  const std::string& path() const { return path_; }

 private:
  void Emit(std::string_view bytes);  // to the file, through the data-section CRC
  void EnsureInChunk(uint16_t channel_id);
  void FlushIfFull();
  void AppendToChunk(Op op, const std::string& body);
  static std::string Record(uint8_t op, std::string_view body);

  std::string path_;
  WriterOptions options_;
  FILE* file_ = nullptr;
  uint64_t offset_ = 0;
  Crc32 data_crc_;

  std::map<uint16_t, Schema> schemas_;
  std::map<uint16_t, Channel> channels_;
  std::vector<ChunkIndex> chunk_indexes_;
  std::vector<AttachmentIndex> attachment_indexes_;
  std::vector<MetadataIndex> metadata_indexes_;
  Statistics stats_;

  // The chunk being filled.
  std::string chunk_;
  std::set<uint16_t> chunk_schemas_, chunk_channels_;
  std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> chunk_index_;  // log_time, off
  uint64_t chunk_start_ = 0, chunk_end_ = 0;
  bool chunk_has_messages_ = false;
};

}  // namespace mcsp::mcap

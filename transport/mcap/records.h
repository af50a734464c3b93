// The MCAP records mcsp writes and reads (MCAP specification, major version 0: magic
// "\x89MCAP0\r\n", little-endian, records framed as opcode u8 + length u64 + content), and the
// private records (opcodes >= 0x80, which other readers skip) that carry what a DDS sample has
// beyond its payload. Plain data only: the writer and the reader give these meaning.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace mcsp::mcap {

inline constexpr std::string_view kMagic{"\x89MCAP0\r\n", 8};

enum class Op : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// Private records of mcsp recordings (written inside chunks, in log-time order with the
// messages, so a file cut short keeps them with the samples they describe).
enum class PrivateOp : uint8_t {
  // Follows every Message: the DDS sample info the MCAP Message has no field for.
  kSampleInfo = 0x80,
  // A key-only DDS sample (dispose or unregister). Not a Message: its payload is the key alone,
  // which a reader decoding Messages against the full schema could not decode.
  kKeySample = 0x81,
  // Samples the recorder's reader was told it lost or rejected.
  kLoss = 0x82,
};

using StringMap = std::map<std::string, std::string>;

struct Header {
  std::string profile;
  std::string library;
};

struct Schema {
  uint16_t id = 0;
  std::string name;
  std::string encoding;
  std::string data;
};

struct Channel {
  uint16_t id = 0;
  uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
  StringMap metadata;
};

struct Message {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time = 0;
  uint64_t publish_time = 0;
  std::string_view data;  // points into the writer's caller or the reader's file buffer
};

struct ChunkIndex {
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  uint64_t chunk_start_offset = 0;
  uint64_t chunk_length = 0;
  std::map<uint16_t, uint64_t> message_index_offsets;
  uint64_t message_index_length = 0;
  std::string compression;
  uint64_t compressed_size = 0;
  uint64_t uncompressed_size = 0;
};

struct Attachment {
  uint64_t log_time = 0;
  uint64_t create_time = 0;
  std::string name;
  std::string media_type;
  std::string_view data;
};

struct AttachmentIndex {
  uint64_t offset = 0;
  uint64_t length = 0;
  uint64_t log_time = 0;
  uint64_t create_time = 0;
  uint64_t data_size = 0;
  std::string name;
  std::string media_type;
};

struct Metadata {
  std::string name;
  StringMap metadata;
};

struct MetadataIndex {
  uint64_t offset = 0;
  uint64_t length = 0;
  std::string name;
};

struct Statistics {
  uint64_t message_count = 0;
  uint16_t schema_count = 0;
  uint32_t channel_count = 0;
  uint32_t attachment_count = 0;
  uint32_t metadata_count = 0;
  uint32_t chunk_count = 0;
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  std::map<uint16_t, uint64_t> channel_message_counts;
};

// The DDS side of a sample (kSampleInfo and kKeySample).
struct SampleInfo {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;  // the Message's sequence on its channel
  std::array<uint8_t, 16> writer_guid{};
  // DDS instance state at take time, as Cyclone numbers it (dds_instance_state_t): 16 alive,
  // 32 disposed, 64 no writers.
  uint8_t instance_state = 16;
  // Set on the last sample of an instance in one take when the instance was disposed after it
  // and the reader coalesced the dispose into it (no separate key-only sample).
  bool dispose_follows = false;
  // The serialized key of the sample's instance (as in a key-only sample), for messages; empty
  // in key samples, whose payload is the key.
  std::string_view key;
};

struct KeySample {
  SampleInfo info;
  uint64_t log_time = 0;
  uint64_t publish_time = 0;
  std::string_view key;  // serialized key (with its 4-byte encapsulation header)
};

struct Loss {
  uint64_t log_time = 0;
  std::string topic;
  uint64_t lost = 0;      // new lost samples since the previous report
  uint64_t rejected = 0;  // new rejected samples since the previous report
  std::string reason;     // the last rejection reason, if any
};

}  // namespace mcsp::mcap

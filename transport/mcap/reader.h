// Reads MCAP files: the summary through the footer, and the data section record by record with
// every chunk opened and CRC-checked. Whatever is wrong with a file (cut short, overwritten,
// not MCAP at all) comes out as an McapError naming the file and the byte offset; nothing in a
// file can make the reader read outside it. Built for mcsp's own recordings (uncompressed
// chunks); a compressed chunk is reported as unsupported.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "transport/mcap/bytes.h"
#include "transport/mcap/records.h"

namespace mcsp::mcap {

struct Summary {
  std::vector<Schema> schemas;
  std::vector<Channel> channels;
  std::vector<ChunkIndex> chunk_indexes;
  std::vector<AttachmentIndex> attachment_indexes;
  std::vector<MetadataIndex> metadata_indexes;
  std::optional<Statistics> statistics;
};

// What a scan of the data section delivers, in file order. Views point into the reader.
class RecordVisitor {
 public:
  virtual ~RecordVisitor() = default;
  virtual void OnSchema(const Schema&) {}
  virtual void OnChannel(const Channel&) {}
  virtual void OnMessage(const Message&) {}
  // A record with an opcode of 0x80 or more; `body_offset` is where its body is in the file.
  virtual void OnPrivate(uint8_t /*opcode*/, std::string_view /*body*/, uint64_t /*body_offset*/) {}
  virtual void OnAttachment(const Attachment&) {}
  virtual void OnMetadata(const Metadata&) {}
};

struct ScanResult {
  bool complete = false;  // the data section ended properly (Data End, or a Footer)
  uint64_t good_end = 0;  // file offset after the last record delivered
  std::string problem;    // tolerant scans: why the scan stopped early or what it skipped
  uint32_t chunks = 0;
  uint32_t skipped_chunks = 0;  // tolerant scans: complete chunks whose CRC did not match
};

class Reader {
 public:
  // Reads the whole file and checks the leading magic and the Header. Throws McapError.
  explicit Reader(const std::string& path);
  // The same for bytes already in memory; `name` stands for the file in messages.
  Reader(const std::string& name, std::string bytes);

  const Header& header() const { return header_; }
  const std::string& path() const { return path_; }
  uint64_t size() const { return bytes_.size(); }

  // The summary section, found through the footer. nullopt when the footer says there is no
  // summary. Throws McapError if the file does not end with a footer and the closing magic (a
  // recording that was not closed, or a file cut short) or if footer or summary are damaged.
  std::optional<Summary> ReadSummary() const;

  // Visits the data section. Strict (default): the first problem throws McapError, and a file
  // without Data End or Footer is a problem. Tolerant (for recovery): stops at the first
  // record that is cut short or malformed, skips whole chunks whose CRC does not match, and
  // reports what it did in the result.
  ScanResult Scan(RecordVisitor& visitor, bool tolerant = false) const;

 private:
  std::string path_;
  std::string bytes_;
  Header header_;
  uint64_t data_start_ = 0;  // after the Header record

  void ReadHeader();
};

}  // namespace mcsp::mcap

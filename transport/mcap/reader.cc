#include "transport/mcap/reader.h"

#include <cstring>
#include <map>

#include "core/error.h"
#include "core/input_file.h"
#include "transport/mcap/crc32.h"

namespace mcsp::mcap {
namespace {

constexpr uint64_t kRecordPrefix = 9;  // opcode + content length
constexpr uint64_t kFooterRecord = kRecordPrefix + 20;
// No record mcsp writes comes near this (a chunk is about 1 MiB, a scenario sample a few MiB);
// a length beyond it is damage or a hostile file, said as such rather than followed.
constexpr uint64_t kMaxRecordBytes = uint64_t{1} << 30;

std::string OpName(uint8_t op) {
  switch (static_cast<Op>(op)) {
    case Op::kHeader:
      return "Header";
    case Op::kFooter:
      return "Footer";
    case Op::kSchema:
      return "Schema";
    case Op::kChannel:
      return "Channel";
    case Op::kMessage:
      return "Message";
    case Op::kChunk:
      return "Chunk";
    case Op::kMessageIndex:
      return "Message Index";
    case Op::kChunkIndex:
      return "Chunk Index";
    case Op::kAttachment:
      return "Attachment";
    case Op::kAttachmentIndex:
      return "Attachment Index";
    case Op::kStatistics:
      return "Statistics";
    case Op::kMetadata:
      return "Metadata";
    case Op::kMetadataIndex:
      return "Metadata Index";
    case Op::kSummaryOffset:
      return "Summary Offset";
    case Op::kDataEnd:
      return "Data End";
  }
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%02x", op);
  return std::string("record ") + buf;
}

// One framed record: where it starts, its opcode and its content.
struct Framed {
  uint64_t offset = 0;
  uint8_t op = 0;
  std::string_view body;
  uint64_t body_offset = 0;
  uint64_t end = 0;
};

// Reads the record at `at` of `span` (whose first byte is at file offset `base`).
Framed Frame(std::string_view span, uint64_t base, uint64_t at, const char* where) {
  ByteReader r(span.substr(at), base + at, std::string("record in ") + where);
  Framed f;
  f.offset = base + at;
  f.op = r.U8();
  if (f.op == 0) r.FailAt(f.offset, "opcode 0 is not a valid record");
  const uint64_t len = r.U64();
  if (len > kMaxRecordBytes)
    r.FailAt(f.offset, OpName(f.op) + " record of " + std::to_string(len) +
                           " bytes; records of at most " + std::to_string(kMaxRecordBytes) +
                           " bytes are read");
  if (len > r.remaining())
    r.FailAt(f.offset, OpName(f.op) + " record of " + std::to_string(len) +
                           " bytes is cut short: only " + std::to_string(r.remaining()) +
                           " bytes follow");
  f.body_offset = r.offset();
  f.body = r.Bytes(len);
  f.end = base + at + kRecordPrefix + len;
  return f;
}

Schema DecodeSchema(const Framed& f) {
  ByteReader r(f.body, f.body_offset, "Schema record");
  Schema s;
  s.id = r.U16();
  if (s.id == 0) r.FailAt(f.offset, "schema id 0 is invalid");
  s.name = r.String();
  s.encoding = r.String();
  s.data = r.String();
  return s;
}

Channel DecodeChannel(const Framed& f) {
  ByteReader r(f.body, f.body_offset, "Channel record");
  Channel c;
  c.id = r.U16();
  c.schema_id = r.U16();
  c.topic = r.String();
  c.message_encoding = r.String();
  c.metadata = r.StringMap();
  return c;
}

Message DecodeMessage(const Framed& f) {
  ByteReader r(f.body, f.body_offset, "Message record");
  Message m;
  m.channel_id = r.U16();
  m.sequence = r.U32();
  m.log_time = r.U64();
  m.publish_time = r.U64();
  m.data = r.Rest();
  return m;
}

ChunkIndex DecodeChunkIndex(const Framed& f) {
  ByteReader r(f.body, f.body_offset, "Chunk Index record");
  ChunkIndex c;
  c.message_start_time = r.U64();
  c.message_end_time = r.U64();
  c.chunk_start_offset = r.U64();
  c.chunk_length = r.U64();
  c.message_index_offsets = r.U16U64Map();
  c.message_index_length = r.U64();
  c.compression = r.String();
  c.compressed_size = r.U64();
  c.uncompressed_size = r.U64();
  return c;
}

AttachmentIndex DecodeAttachmentIndex(const Framed& f) {
  ByteReader r(f.body, f.body_offset, "Attachment Index record");
  AttachmentIndex a;
  a.offset = r.U64();
  a.length = r.U64();
  a.log_time = r.U64();
  a.create_time = r.U64();
  a.data_size = r.U64();
  a.name = r.String();
  a.media_type = r.String();
  return a;
}

MetadataIndex DecodeMetadataIndex(const Framed& f) {
  ByteReader r(f.body, f.body_offset, "Metadata Index record");
  MetadataIndex m;
  m.offset = r.U64();
  m.length = r.U64();
  m.name = r.String();
  return m;
}

Statistics DecodeStatistics(const Framed& f) {
  ByteReader r(f.body, f.body_offset, "Statistics record");
  Statistics s;
  s.message_count = r.U64();
  s.schema_count = r.U16();
  s.channel_count = r.U32();
  s.attachment_count = r.U32();
  s.metadata_count = r.U32();
  s.chunk_count = r.U32();
  s.message_start_time = r.U64();
  s.message_end_time = r.U64();
  s.channel_message_counts = r.U16U64Map();
  return s;
}

Attachment DecodeAttachment(const Framed& f) {
  ByteReader r(f.body, f.body_offset, "Attachment record");
  Attachment a;
  a.log_time = r.U64();
  a.create_time = r.U64();
  a.name = r.String();
  a.media_type = r.String();
  a.data = r.Bytes(r.U64());
  const uint64_t crc_at = r.offset();
  const uint32_t crc = r.U32();
  if (crc != 0) {
    const uint32_t actual = Crc32::Of(f.body.substr(0, crc_at - f.body_offset));
    if (actual != crc)
      r.FailAt(crc_at, "CRC " + std::to_string(actual) + " does not match the recorded " +
                           std::to_string(crc));
  }
  return a;
}

Metadata DecodeMetadata(const Framed& f) {
  ByteReader r(f.body, f.body_offset, "Metadata record");
  Metadata m;
  m.name = r.String();
  m.metadata = r.StringMap();
  return m;
}

// Everything a chunk holds, decoded before any of it is delivered, so that a chunk is taken
// whole or not at all.
struct ChunkContents {
  std::vector<Schema> schemas;
  std::vector<Channel> channels;
  struct Item {
    uint8_t op;
    size_t index;  // into schemas, channels or messages, or -1 for private records
    Framed framed;
  };
  std::vector<Message> messages;
  std::vector<Item> items;
};

ChunkContents OpenChunk(const Framed& f) {
  ByteReader r(f.body, f.body_offset, "Chunk record");
  r.U64();  // message_start_time
  r.U64();  // message_end_time
  const uint64_t uncompressed_size = r.U64();
  const uint64_t crc_at = r.offset();
  const uint32_t crc = r.U32();
  const std::string compression = r.String();
  const uint64_t records_at = r.offset() + 8;
  const std::string_view records = r.Bytes(r.U64());
  if (!compression.empty())
    r.FailAt(f.offset, "compression '" + compression +
                           "' is not supported (mcsp writes uncompressed chunks)");
  if (records.size() != uncompressed_size)
    r.FailAt(f.offset, "holds " + std::to_string(records.size()) + " bytes of records but says " +
                           std::to_string(uncompressed_size));
  if (crc != 0 && Crc32::Of(records) != crc)
    r.FailAt(crc_at, "CRC of the records does not match (the chunk is damaged)");

  ChunkContents c;
  for (uint64_t at = 0; at < records.size();) {
    const Framed in = Frame(records, records_at, at, "chunk");
    at = in.end - records_at;
    switch (static_cast<Op>(in.op)) {
      case Op::kSchema:
        c.items.push_back({in.op, c.schemas.size(), in});
        c.schemas.push_back(DecodeSchema(in));
        break;
      case Op::kChannel:
        c.items.push_back({in.op, c.channels.size(), in});
        c.channels.push_back(DecodeChannel(in));
        break;
      case Op::kMessage:
        c.items.push_back({in.op, c.messages.size(), in});
        c.messages.push_back(DecodeMessage(in));
        break;
      default:
        if (in.op < 0x80)
          ByteReader(in.body, in.body_offset, "chunk")
              .FailAt(in.offset, OpName(in.op) + " record is not allowed inside a chunk");
        c.items.push_back({in.op, static_cast<size_t>(-1), in});
    }
  }
  return c;
}

// The schemas and channels seen so far, to check that records only name known ones and that
// an id always means the same thing.
class Registry {
 public:
  void Add(const Schema& s, uint64_t at) {
    auto [it, fresh] = schemas_.emplace(s.id, s);
    if (!fresh && (it->second.name != s.name || it->second.encoding != s.encoding ||
                   it->second.data != s.data))
      Fail(at, "Schema " + std::to_string(s.id) + " is redefined differently");
  }
  void Add(const Channel& c, uint64_t at) {
    if (c.schema_id != 0 && !schemas_.count(c.schema_id))
      Fail(at, "Channel " + std::to_string(c.id) + " names schema " + std::to_string(c.schema_id) +
                   ", which no Schema record before it defines");
    auto [it, fresh] = channels_.emplace(c.id, c);
    if (!fresh &&
        (it->second.topic != c.topic || it->second.schema_id != c.schema_id ||
         it->second.message_encoding != c.message_encoding || it->second.metadata != c.metadata))
      Fail(at, "Channel " + std::to_string(c.id) + " is redefined differently");
  }
  void Check(const Message& m, uint64_t at) const {
    if (!channels_.count(m.channel_id))
      Fail(at, "Message on channel " + std::to_string(m.channel_id) +
                   ", which no Channel record before it defines");
  }

 private:
  [[noreturn]] static void Fail(uint64_t at, const std::string& why) {
    throw McapError("offset " + std::to_string(at) + ": " + why);
  }
  std::map<uint16_t, Schema> schemas_;
  std::map<uint16_t, Channel> channels_;
};

}  // namespace

Reader::Reader(const std::string& path) : path_(path) {
  try {
    bytes_ = ReadInputFile(path, kMaxRecordingBytes, "recording");
  } catch (const InputError& e) {
    throw McapError(e.what());
  }
  ReadHeader();
}

Reader::Reader(const std::string& name, std::string bytes) : path_(name), bytes_(std::move(bytes)) {
  ReadHeader();
}

void Reader::ReadHeader() {
  try {
    if (bytes_.size() < kMagic.size() || std::string_view(bytes_).substr(0, 8) != kMagic)
      throw McapError("offset 0: not an MCAP file (no MCAP magic at the start)");
    const Framed h = Frame(bytes_, 0, kMagic.size(), "file");
    if (h.op != static_cast<uint8_t>(Op::kHeader))
      throw McapError("offset 8: the first record is " + OpName(h.op) + ", not a Header");
    ByteReader r(h.body, h.body_offset, "Header record");
    header_.profile = r.String();
    header_.library = r.String();
    data_start_ = h.end;
  } catch (const McapError& e) {
    throw McapError(path_ + ": " + e.what());
  }
}

std::optional<Summary> Reader::ReadSummary() const {
  const std::string_view all(bytes_);
  try {
    if (all.size() < data_start_ + kFooterRecord + kMagic.size() ||
        all.substr(all.size() - kMagic.size()) != kMagic)
      throw McapError("offset " + std::to_string(all.size()) +
                      ": the file ends without a Footer and the closing magic (cut short, or a "
                      "recording that was not closed: mcsp-record --recover FILE rebuilds it)");
    const uint64_t footer_at = all.size() - kMagic.size() - kFooterRecord;
    const Framed f = Frame(all.substr(0, all.size() - kMagic.size()), 0, footer_at, "file");
    if (f.op != static_cast<uint8_t>(Op::kFooter) || f.body.size() != 20)
      throw McapError("offset " + std::to_string(footer_at) +
                      ": no Footer record before the closing magic");
    ByteReader fr(f.body, f.body_offset, "Footer record");
    const uint64_t summary_start = fr.U64();
    const uint64_t summary_offset_start = fr.U64();
    const uint32_t crc = fr.U32();
    if (summary_start == 0) return std::nullopt;
    if (summary_start < data_start_ || summary_start > footer_at ||
        (summary_offset_start != 0 &&
         (summary_offset_start < summary_start || summary_offset_start > footer_at)))
      fr.FailAt(footer_at, "summary offsets " + std::to_string(summary_start) + ", " +
                               std::to_string(summary_offset_start) + " lie outside the file");
    // Data End ends the data section right before the summary (readers seek to it from there).
    if (summary_start < data_start_ + 13 || all[summary_start - 13] != '\x0F' ||
        all.substr(summary_start - 12, 8) != std::string_view("\x04\0\0\0\0\0\0\0", 8))
      fr.FailAt(footer_at, "no Data End record right before the summary at offset " +
                               std::to_string(summary_start));
    if (crc != 0) {
      Crc32 c;
      c.Update(all.substr(summary_start, footer_at + kRecordPrefix + 16 - summary_start));
      if (c.value() != crc)
        fr.FailAt(footer_at, "summary CRC does not match (the summary is damaged)");
    }
    const uint64_t end = summary_offset_start != 0 ? summary_offset_start : footer_at;
    const std::string_view section = all.substr(summary_start, end - summary_start);
    Summary s;
    for (uint64_t at = 0; at < section.size();) {
      const Framed r = Frame(section, summary_start, at, "summary");
      at = r.end - summary_start;
      switch (static_cast<Op>(r.op)) {
        case Op::kSchema:
          s.schemas.push_back(DecodeSchema(r));
          break;
        case Op::kChannel:
          s.channels.push_back(DecodeChannel(r));
          break;
        case Op::kChunkIndex: {
          ChunkIndex ci = DecodeChunkIndex(r);
          if (ci.chunk_start_offset < data_start_ ||
              ci.chunk_start_offset + ci.chunk_length > summary_start ||
              ci.chunk_start_offset + ci.chunk_length < ci.chunk_start_offset)
            throw McapError("offset " + std::to_string(r.offset) +
                            ": Chunk Index points outside the data section");
          s.chunk_indexes.push_back(std::move(ci));
          break;
        }
        case Op::kAttachmentIndex:
          s.attachment_indexes.push_back(DecodeAttachmentIndex(r));
          break;
        case Op::kMetadataIndex:
          s.metadata_indexes.push_back(DecodeMetadataIndex(r));
          break;
        case Op::kStatistics:
          if (s.statistics)
            throw McapError("offset " + std::to_string(r.offset) + ": a second Statistics record");
          s.statistics = DecodeStatistics(r);
          break;
        default:
          break;  // other summary records (and future ones) are not needed here
      }
    }
    return s;
  } catch (const McapError& e) {
    throw McapError(path_ + ": " + e.what());
  }
}

ScanResult Reader::Scan(RecordVisitor& v, bool tolerant) const {
  const std::string_view all(bytes_);
  ScanResult result;
  result.good_end = data_start_;
  Registry reg;
  uint64_t at = data_start_;
  try {
    for (;;) {
      if (at == all.size())
        throw McapError("offset " + std::to_string(at) +
                        ": the file ends without Data End or Footer (a recording that was not "
                        "closed: mcsp-record --recover FILE rebuilds its summary)");
      const Framed f = Frame(all, 0, at, "data section");
      switch (static_cast<Op>(f.op)) {
        case Op::kSchema: {
          const Schema s = DecodeSchema(f);
          reg.Add(s, f.offset);
          v.OnSchema(s);
          break;
        }
        case Op::kChannel: {
          const Channel c = DecodeChannel(f);
          reg.Add(c, f.offset);
          v.OnChannel(c);
          break;
        }
        case Op::kMessage: {
          const Message m = DecodeMessage(f);
          reg.Check(m, f.offset);
          v.OnMessage(m);
          break;
        }
        case Op::kChunk: {
          ChunkContents c;
          try {
            c = OpenChunk(f);
          } catch (const McapError& e) {
            // A complete chunk that does not check out: recovery keeps going past it.
            if (!tolerant) throw;
            ++result.skipped_chunks;
            result.problem +=
                std::string(result.problem.empty() ? "" : "; ") + "skipped: " + e.what();
            break;
          }
          // Registration first, so a chunk that redefines ids wrongly is rejected whole.
          Registry trial = reg;
          for (const ChunkContents::Item& item : c.items) {
            if (item.op == static_cast<uint8_t>(Op::kSchema))
              trial.Add(c.schemas[item.index], item.framed.offset);
            else if (item.op == static_cast<uint8_t>(Op::kChannel))
              trial.Add(c.channels[item.index], item.framed.offset);
            else if (item.op == static_cast<uint8_t>(Op::kMessage))
              trial.Check(c.messages[item.index], item.framed.offset);
          }
          reg = std::move(trial);
          for (const ChunkContents::Item& item : c.items) {
            switch (static_cast<Op>(item.op)) {
              case Op::kSchema:
                v.OnSchema(c.schemas[item.index]);
                break;
              case Op::kChannel:
                v.OnChannel(c.channels[item.index]);
                break;
              case Op::kMessage:
                v.OnMessage(c.messages[item.index]);
                break;
              default:
                v.OnPrivate(item.op, item.framed.body, item.framed.body_offset);
            }
          }
          ++result.chunks;
          break;
        }
        case Op::kAttachment:
          v.OnAttachment(DecodeAttachment(f));
          break;
        case Op::kMetadata:
          v.OnMetadata(DecodeMetadata(f));
          break;
        case Op::kDataEnd: {
          ByteReader r(f.body, f.body_offset, "Data End record");
          const uint32_t crc = r.U32();
          if (crc != 0 && Crc32::Of(all.substr(0, f.offset)) != crc)
            r.FailAt(f.offset, "data section CRC does not match (the data section is damaged)");
          result.complete = true;
          result.good_end = f.end;
          return result;
        }
        case Op::kFooter:
          // A file without summary may end its data section with the Footer itself.
          result.complete = true;
          result.good_end = f.offset;
          return result;
        case Op::kHeader:
          throw McapError("offset " + std::to_string(f.offset) + ": a second Header record");
        case Op::kChunkIndex:
        case Op::kAttachmentIndex:
        case Op::kStatistics:
        case Op::kMetadataIndex:
        case Op::kSummaryOffset:
          throw McapError("offset " + std::to_string(f.offset) + ": " + OpName(f.op) +
                          " record in the data section (it belongs in the summary)");
        default:
          if (f.op >= 0x80) v.OnPrivate(f.op, f.body, f.body_offset);
          break;  // Message Index records and unknown records need nothing here
      }
      at = f.end;
      result.good_end = at;
    }
  } catch (const McapError& e) {
    if (!tolerant) throw McapError(path_ + ": " + e.what());
    result.problem += std::string(result.problem.empty() ? "" : "; ") + "stopped: " + e.what();
    return result;
  }
}

}  // namespace mcsp::mcap

// The MCAP writer, reader and recovery on their own (no DDS): a file written with several
// chunks reads back record for record; the layout follows the specification (magic, summary
// offsets, CRCs); and a file cut short or damaged at any offset gives an McapError that names
// the file and an offset, never a crash, while recovery keeps every complete chunk.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "transport/mcap/bytes.h"
#include "transport/mcap/crc32.h"
#include "transport/mcap/private_records.h"
#include "transport/mcap/reader.h"
#include "transport/mcap/recording_file.h"
#include "transport/mcap/recording_info.h"
#include "transport/mcap/recovery.h"
#include "transport/mcap/writer.h"

namespace mcsp::mcap {
namespace {

std::string TempPath(const std::string& name) {
  return "/tmp/mcsp-mcap-test-" + std::to_string(getpid()) + "-" + name + ".mcap";
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void Spit(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

uint64_t Le64(const std::string& b, size_t at) {
  uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | static_cast<uint8_t>(b[at + i]);
  return v;
}

// Everything a scan delivers, flattened for comparison.
struct Collected : RecordVisitor {
  std::vector<std::tuple<uint16_t, uint32_t, uint64_t, uint64_t, std::string>> messages;
  std::vector<std::pair<uint8_t, std::string>> privates;
  std::vector<std::string> order;  // "M" message, "P" private
  std::vector<std::string> attachments, metadata;
  void OnMessage(const Message& m) override {
    messages.emplace_back(m.channel_id, m.sequence, m.log_time, m.publish_time,
                          std::string(m.data));
    order.push_back("M");
  }
  void OnPrivate(uint8_t op, std::string_view body, uint64_t) override {
    privates.emplace_back(op, std::string(body));
    order.push_back("P");
  }
  void OnAttachment(const Attachment& a) override {
    attachments.push_back(a.name + "=" + std::string(a.data));
  }
  void OnMetadata(const Metadata& m) override { metadata.push_back(m.name); }
};

constexpr int kMessages = 300;

// A recording-like file: two schemas, three channels, messages with a sample-info record after
// each, key samples, an attachment and metadata, in chunks of about 2 KiB.
void WriteSample(const std::string& path) {
  WriterOptions o;
  o.library = "mcap_test";
  o.chunk_size = 2048;
  Writer w(path, o);
  const uint16_t s1 = w.AddSchema("a::A", "omgidl", "module a { @final struct A { long x; }; };");
  const uint16_t s2 = w.AddSchema("b::B", "omgidl", "module b { @final struct B { string s; }; };");
  EXPECT_EQ(w.AddSchema("a::A", "omgidl", "module a { @final struct A { long x; }; };"), s1);
  const uint16_t c1 = w.AddChannel(s1, "t/a", "cdr", {{"qos.reliability", "reliable"}});
  const uint16_t c2 = w.AddChannel(s2, "t/b", "cdr", {});
  const uint16_t c3 = w.AddChannel(s1, "t/a", "cdr", {{"qos.reliability", "best_effort"}});
  EXPECT_NE(c1, c3);
  w.WriteMetadata({"run", {{"domain", "0"}, {"tag", "x"}}});
  w.WriteAttachment({5, 4, "a::A.descriptor", "application/octet-stream", "\x01\x02\x03"});
  for (int i = 0; i < kMessages; ++i) {
    const uint16_t ch = i % 3 == 0 ? c1 : i % 3 == 1 ? c2 : c3;
    const std::string payload = std::string("\x00\x01\x00\x00", 4) + std::to_string(i * 7919);
    w.WriteMessage({ch, static_cast<uint32_t>(i), 1000u + 10u * i, 900u + 10u * i, payload});
    SampleInfo info;
    info.channel_id = ch;
    info.sequence = static_cast<uint32_t>(i);
    info.writer_guid[0] = static_cast<uint8_t>(i);
    const std::string key = "key" + std::to_string(i % 7);
    info.key = key;
    w.WritePrivate(0x80, ch, EncodeSampleInfo(info), false);
    if (i % 50 == 49) {
      KeySample k;
      k.info = info;
      k.info.instance_state = 32;
      k.log_time = 1005u + 10u * i;
      k.publish_time = k.log_time;
      k.key = std::string_view("\x00\x07\x00\x00\x01\x00\x00\x00", 8);
      w.WritePrivate(0x81, ch, EncodeKeySample(k), true);
    }
    if (i == 150) {
      Loss l;
      l.log_time = 1000u + 10u * i;
      l.topic = "t/b";
      l.lost = 3;
      l.rejected = 1;
      l.reason = "samples limit";
      w.WritePrivate(0x82, 0, EncodeLoss(l), true);
    }
  }
  w.Close();
}

TEST(Crc32Test, KnownValue) {
  EXPECT_EQ(Crc32::Of("123456789"), 0xCBF43926u);
  Crc32 c;
  c.Update("1234");
  c.Update("56789");
  EXPECT_EQ(c.value(), 0xCBF43926u);
  EXPECT_EQ(Crc32::Of(""), 0u);
}

TEST(McapTest, WrittenFileReadsBackRecordForRecord) {
  const std::string path = TempPath("roundtrip");
  WriteSample(path);
  const Reader r(path);
  EXPECT_EQ(r.header().library, "mcap_test");
  EXPECT_EQ(r.header().profile, "");

  const auto summary = r.ReadSummary();
  ASSERT_TRUE(summary.has_value());
  EXPECT_EQ(summary->schemas.size(), 2u);
  EXPECT_EQ(summary->channels.size(), 3u);
  ASSERT_TRUE(summary->statistics.has_value());
  const Statistics& st = *summary->statistics;
  EXPECT_EQ(st.message_count, static_cast<uint64_t>(kMessages));
  EXPECT_EQ(st.schema_count, 2);
  EXPECT_EQ(st.channel_count, 3u);
  EXPECT_EQ(st.attachment_count, 1u);
  EXPECT_EQ(st.metadata_count, 1u);
  EXPECT_GT(st.chunk_count, 5u);
  EXPECT_EQ(st.chunk_count, summary->chunk_indexes.size());
  EXPECT_EQ(st.message_start_time, 1000u);
  EXPECT_EQ(st.message_end_time, 1000u + 10u * (kMessages - 1));
  EXPECT_EQ(st.channel_message_counts.at(1), 100u);
  EXPECT_EQ(summary->attachment_indexes.size(), 1u);
  EXPECT_EQ(summary->metadata_indexes.size(), 1u);
  EXPECT_EQ(summary->metadata_indexes[0].name, "run");

  Collected c;
  const ScanResult scan = r.Scan(c);
  EXPECT_TRUE(scan.complete);
  ASSERT_EQ(c.messages.size(), static_cast<size_t>(kMessages));
  for (int i = 0; i < kMessages; ++i) {
    EXPECT_EQ(std::get<1>(c.messages[i]), static_cast<uint32_t>(i));
    EXPECT_EQ(std::get<2>(c.messages[i]), 1000u + 10u * i);
    EXPECT_EQ(std::get<3>(c.messages[i]), 900u + 10u * i);
    EXPECT_EQ(std::get<4>(c.messages[i]),
              std::string("\x00\x01\x00\x00", 4) + std::to_string(i * 7919));
  }
  // Each message is followed by its sample info, in the same order.
  ASSERT_EQ(c.order.size(), static_cast<size_t>(kMessages * 2 + kMessages / 50 + 1));
  EXPECT_EQ(c.order[0], "M");
  EXPECT_EQ(c.order[1], "P");
  const SampleInfo first = DecodeSampleInfo(c.privates[0].second, 0);
  EXPECT_EQ(first.channel_id, 1);
  EXPECT_EQ(first.instance_state, 16);
  EXPECT_EQ(first.key, "key0");
  int keys = 0;
  for (const auto& [op, body] : c.privates)
    if (op == 0x81) {
      const KeySample k = DecodeKeySample(body, 0);
      EXPECT_EQ(k.info.instance_state, 32);
      EXPECT_EQ(k.key.size(), 8u);
      ++keys;
    }
  EXPECT_EQ(keys, kMessages / 50);
  int losses = 0;
  for (const auto& [op, body] : c.privates)
    if (op == 0x82) {
      const Loss l = DecodeLoss(body, 0);
      EXPECT_EQ(l.topic, "t/b");
      EXPECT_EQ(l.lost, 3u);
      EXPECT_EQ(l.rejected, 1u);
      EXPECT_EQ(l.reason, "samples limit");
      ++losses;
    }
  EXPECT_EQ(losses, 1);
  ASSERT_EQ(c.attachments.size(), 1u);
  EXPECT_EQ(c.attachments[0], "a::A.descriptor=\x01\x02\x03");
  EXPECT_EQ(c.metadata, std::vector<std::string>{"run"});
  std::remove(path.c_str());
}

TEST(McapTest, RecordingReadsAsSamplesAndIsDescribed) {
  const std::string path = TempPath("recording");
  WriteSample(path);
  const Recording r = LoadRecording(path);
  ASSERT_EQ(r.samples.size(), static_cast<size_t>(kMessages + kMessages / 50));
  size_t keys = 0;
  for (size_t i = 0; i < r.samples.size(); ++i) {
    const RecordedSample& s = r.samples[i];
    if (i > 0) {
      EXPECT_LE(r.samples[i - 1].log_time, s.log_time);
    }
    EXPECT_TRUE(s.has_info);
    if (s.key_only) {
      ++keys;
      EXPECT_EQ(s.info.instance_state, 32);
    } else {
      EXPECT_EQ(s.info.sequence, s.sequence);
      EXPECT_EQ(s.info.key, "key" + std::to_string(s.sequence % 7));
    }
  }
  EXPECT_EQ(keys, static_cast<size_t>(kMessages / 50));
  ASSERT_EQ(r.losses.size(), 1u);
  ASSERT_EQ(r.attachments.count("a::A.descriptor"), 1u);
  ASSERT_NE(r.FindMetadata("run"), nullptr);
  EXPECT_EQ(r.FindMetadata("run")->at("tag"), "x");

  std::ostringstream info;
  PrintRecordingInfo(r, info);
  const std::string text = info.str();
  for (const char* s :
       {"300 messages and 6 key-only samples", "3 samples lost, 1 rejected", "t/a", "t/b",
        "omgidl schema",
        "time range: 1970-01-01T00:00:00.000001000Z .. 1970-01-01T00:00:00.000003995Z"})
    EXPECT_NE(text.find(s), std::string::npos) << s << "\n" << text;
  std::ostringstream listing;
  PrintSamples(r, listing);
  EXPECT_NE(listing.str().find("dispose"), std::string::npos);
  std::remove(path.c_str());
}

TEST(McapTest, LayoutFollowsTheSpecification) {
  const std::string path = TempPath("layout");
  WriteSample(path);
  const std::string b = Slurp(path);
  ASSERT_GT(b.size(), 100u);
  EXPECT_EQ(b.substr(0, 8), std::string(kMagic));
  EXPECT_EQ(b.substr(b.size() - 8), std::string(kMagic));
  EXPECT_EQ(static_cast<uint8_t>(b[8]), 0x01);  // Header first
  // Footer: opcode 0x02, 20 bytes, then summary_start, summary_offset_start, CRC.
  const size_t footer = b.size() - 8 - 29;
  EXPECT_EQ(static_cast<uint8_t>(b[footer]), 0x02);
  EXPECT_EQ(Le64(b, footer + 1), 20u);
  const uint64_t summary_start = Le64(b, footer + 9);
  const uint64_t summary_offset_start = Le64(b, footer + 17);
  // Data End (13 bytes) right before the summary, with the data section's CRC.
  ASSERT_GT(summary_start, 13u);
  EXPECT_EQ(static_cast<uint8_t>(b[summary_start - 13]), 0x0F);
  uint32_t data_crc = 0;
  for (int i = 3; i >= 0; --i)
    data_crc = (data_crc << 8) | static_cast<uint8_t>(b[summary_start - 4 + i]);
  EXPECT_EQ(data_crc, Crc32::Of(std::string_view(b).substr(0, summary_start - 13)));
  // Summary CRC: from the summary's start through the footer's summary_offset_start.
  uint32_t summary_crc = 0;
  for (int i = 3; i >= 0; --i)
    summary_crc = (summary_crc << 8) | static_cast<uint8_t>(b[footer + 25 + i]);
  EXPECT_EQ(summary_crc,
            Crc32::Of(std::string_view(b).substr(summary_start, footer + 25 - summary_start)));
  // Summary Offset records: one per group, each pointing at records of its opcode.
  EXPECT_EQ(static_cast<uint8_t>(b[summary_start]), 0x03);  // schemas first
  std::set<int> groups;
  for (size_t at = summary_offset_start; at < footer;) {
    ASSERT_EQ(static_cast<uint8_t>(b[at]), 0x0E);
    const uint8_t op = static_cast<uint8_t>(b[at + 9]);
    const uint64_t start = Le64(b, at + 10);
    EXPECT_EQ(static_cast<uint8_t>(b[start]), op);
    groups.insert(op);
    at += 9 + Le64(b, at + 1);
  }
  EXPECT_EQ(groups, (std::set<int>{0x03, 0x04, 0x08, 0x0A, 0x0B, 0x0D}));
  // Every chunk index points at a chunk followed by its message indexes.
  const Reader r(path);
  const auto summary = r.ReadSummary();
  ASSERT_TRUE(summary);
  for (const ChunkIndex& ci : summary->chunk_indexes) {
    EXPECT_EQ(static_cast<uint8_t>(b[ci.chunk_start_offset]), 0x06);
    for (const auto& [channel, off] : ci.message_index_offsets)
      EXPECT_EQ(static_cast<uint8_t>(b[off]), 0x07) << channel;
    EXPECT_EQ(ci.compression, "");
    EXPECT_EQ(ci.compressed_size, ci.uncompressed_size);
  }
  std::remove(path.c_str());
}

// Reads a file every way the tools do; returns the error, or "" if it read cleanly.
std::string ReadReader(const Reader& r) {
  try {
    r.ReadSummary();
    Collected c;
    r.Scan(c);
    for (const auto& [op, body] : c.privates) {
      if (op == 0x80) DecodeSampleInfo(body, 0);
      if (op == 0x81) DecodeKeySample(body, 0);
    }
    return "";
  } catch (const McapError& e) {
    return e.what();
  }
}

std::string ReadEverything(const std::string& path) {
  try {
    return ReadReader(Reader(path));
  } catch (const McapError& e) {
    return e.what();
  }
}

// The same for bytes in memory (the fuzz loops would otherwise write thousands of files).
std::string ReadBytes(const std::string& name, std::string bytes) {
  try {
    return ReadReader(Reader(name, std::move(bytes)));
  } catch (const McapError& e) {
    return e.what();
  }
}

TEST(McapTest, TruncatedFilesGiveAnErrorWithFileAndOffset) {
  const std::string path = TempPath("full");
  WriteSample(path);
  const std::string full = Slurp(path);
  const std::string cut = "cut.mcap";
  for (size_t n = 0; n < full.size(); n += (n < 200 ? 1 : 7)) {
    const std::string err = ReadBytes(cut, full.substr(0, n));
    ASSERT_FALSE(err.empty()) << "a file cut at " << n << " of " << full.size() << " read cleanly";
    EXPECT_EQ(err.rfind(cut + ": ", 0), 0u) << err;
    EXPECT_NE(err.find("offset"), std::string::npos) << err;
  }
  EXPECT_EQ(ReadEverything(path), "");
  std::remove(path.c_str());
}

TEST(McapTest, ARecordLengthBeyondTheCapIsNamedAsSuch) {
  const std::string path = TempPath("huge");
  WriteSample(path);
  std::string bytes = Slurp(path);
  // The Header record follows the 8-byte magic: opcode, then its length (little-endian u64).
  const uint64_t huge = uint64_t{3} << 30;
  for (int i = 0; i < 8; ++i) bytes[9 + i] = static_cast<char>((huge >> (8 * i)) & 0xff);
  const std::string err = ReadBytes("huge.mcap", bytes);
  EXPECT_NE(err.find("Header record of 3221225472 bytes; records of at most 1073741824"),
            std::string::npos)
      << err;
  std::remove(path.c_str());
}

TEST(McapTest, EveryCorruptedByteIsDetectedAndNothingCrashes) {
  const std::string path = TempPath("orig");
  WriteSample(path);
  const std::string full = Slurp(path);
  const std::string bad = "bad.mcap";
  // Every byte is covered by a CRC (data section, chunks, summary) or by framing (magic,
  // footer), so every flip must be noticed.
  for (size_t at = 0; at < full.size(); at += (at < 64 || at + 256 > full.size() ? 1 : 3)) {
    for (const uint8_t x : {0x01, 0x80, 0xFF}) {
      std::string b = full;
      b[at] = static_cast<char>(static_cast<uint8_t>(b[at]) ^ x);
      const std::string err = ReadBytes(bad, std::move(b));
      ASSERT_FALSE(err.empty()) << "a flip of byte " << at << " went unnoticed";
      EXPECT_EQ(err.rfind(bad + ": ", 0), 0u) << err;
    }
  }
  std::remove(path.c_str());
}

TEST(McapTest, RecoveryKeepsEveryCompleteChunk) {
  const std::string path = TempPath("src");
  WriteSample(path);
  const std::string full = Slurp(path);
  const Reader whole(path);
  const auto summary = whole.ReadSummary();
  ASSERT_TRUE(summary);
  Collected all;
  whole.Scan(all);

  const std::string cut = TempPath("torecover");
  for (size_t n = 9; n < full.size(); n += 97) {
    Spit(cut, full.substr(0, n));
    RecoveryReport rep;
    try {
      rep = RecoverFile(cut, cut, "mcap_test");
    } catch (const McapError& e) {
      // Only a file without a complete Header is not recoverable.
      EXPECT_LT(n, 8u + 9u + 8u + 9u) << e.what();
      continue;
    }
    EXPECT_EQ(ReadEverything(cut), "") << "recovered from a cut at " << n;
    const Reader rec(cut);
    Collected got;
    rec.Scan(got);
    EXPECT_EQ(got.messages.size(), rep.messages);
    // A prefix of the original, byte for byte.
    ASSERT_LE(got.messages.size(), all.messages.size());
    for (size_t i = 0; i < got.messages.size(); ++i) EXPECT_EQ(got.messages[i], all.messages[i]);
    for (size_t i = 0; i < got.privates.size(); ++i) EXPECT_EQ(got.privates[i], all.privates[i]);
    // Everything in chunks that were complete before the cut is kept: count their messages
    // from their Message Index records (opcode, length, channel u16, byte length u32, then 16
    // bytes per message).
    uint64_t complete_messages = 0;
    for (const ChunkIndex& ci : summary->chunk_indexes) {
      if (ci.chunk_start_offset + ci.chunk_length > n) break;
      for (const auto& [ch, off] : ci.message_index_offsets) {
        (void)ch;
        uint32_t bytes = 0;
        for (int k = 3; k >= 0; --k)
          bytes = (bytes << 8) | static_cast<uint8_t>(full[off + 11 + k]);
        complete_messages += bytes / 16;
      }
    }
    EXPECT_EQ(rep.messages, complete_messages) << "cut at " << n;
  }
  // A complete file is left alone.
  EXPECT_TRUE(RecoverFile(path, path, "mcap_test").already_complete);
  EXPECT_EQ(Slurp(path), full);
  std::remove(cut.c_str());
  std::remove(path.c_str());
}

TEST(McapTest, NotMcapAtAll) {
  const std::string path = TempPath("text");
  Spit(path, "hello, this is not a recording\n");
  const std::string err = ReadEverything(path);
  EXPECT_NE(err.find("not an MCAP file"), std::string::npos) << err;
  EXPECT_THROW(RecoverFile(path, path, "x"), McapError);
  std::remove(path.c_str());
  const std::string missing = TempPath("missing");
  EXPECT_NE(ReadEverything(missing).find("cannot open"), std::string::npos);
}

TEST(McapTest, ChunkIncompleteMessageIndexesStillRecover) {
  // Cut right after a chunk record, before its message indexes: the chunk is complete.
  const std::string path = TempPath("mi");
  WriteSample(path);
  const std::string full = Slurp(path);
  const auto summary = Reader(path).ReadSummary();
  const ChunkIndex& ci = summary->chunk_indexes.at(1);
  const std::string cut = TempPath("mi-cut");
  Spit(cut, full.substr(0, ci.chunk_start_offset + ci.chunk_length + 5));
  const RecoveryReport rep = RecoverFile(cut, cut, "x");
  EXPECT_EQ(rep.chunks_kept, 2u);
  EXPECT_GT(rep.bytes_dropped, 0u);
  EXPECT_EQ(ReadEverything(cut), "");
  std::remove(cut.c_str());
  std::remove(path.c_str());
}

TEST(McapTest, DamagedChunkIsSkippedByRecoveryAndNamedByTheReader) {
  const std::string path = TempPath("dmg");
  WriteSample(path);
  std::string b = Slurp(path);
  const auto summary = Reader(path).ReadSummary();
  const ChunkIndex& ci = summary->chunk_indexes.at(2);
  b[ci.chunk_start_offset + ci.chunk_length - 3] ^= 0x55;  // inside the chunk's records
  Spit(path, b);
  const std::string err = ReadEverything(path);
  EXPECT_NE(err.find("offset"), std::string::npos) << err;
  EXPECT_NE(err.find("CRC"), std::string::npos) << err;
  const RecoveryReport rep = RecoverFile(path, path, "x");
  EXPECT_EQ(rep.chunks_skipped, 1u);
  EXPECT_EQ(ReadEverything(path), "");
  std::remove(path.c_str());
}

}  // namespace
}  // namespace mcsp::mcap

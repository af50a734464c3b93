#include "transport/mcap/recovery.h"

#include <cstdio>

#include "transport/mcap/reader.h"
#include "transport/mcap/writer.h"

namespace mcsp::mcap {
namespace {

// Copies what a scan delivers into a writer, keeping ids.
class Copier : public RecordVisitor {
 public:
  explicit Copier(Writer* w) : w_(w) {}
  void OnSchema(const Schema& s) override { w_->RestoreSchema(s); }
  void OnChannel(const Channel& c) override { w_->RestoreChannel(c); }
  void OnMessage(const Message& m) override {
    w_->WriteMessage(m);
    ++messages;
  }
  void OnPrivate(uint8_t op, std::string_view body, uint64_t) override {
    // The channel a private record speaks of, if it is one of ours with a channel id first.
    uint16_t channel = 0;
    const bool with_channel = op == 0x80 || op == 0x81;
    if (with_channel && body.size() >= 2)
      channel = static_cast<uint16_t>(static_cast<uint8_t>(body[0]) |
                                      (static_cast<uint8_t>(body[1]) << 8));
    w_->WritePrivate(op, channel, body, op != 0x80);
  }
  void OnAttachment(const Attachment& a) override { w_->WriteAttachment(a); }
  void OnMetadata(const Metadata& m) override { w_->WriteMetadata(m); }
  uint64_t messages = 0;

 private:
  Writer* w_;
};

}  // namespace

RecoveryReport RecoverFile(const std::string& path, const std::string& out,
                           const std::string& library) {
  const Reader in(path);
  RecoveryReport report;

  // A file that reads through cleanly and has its summary needs nothing.
  try {
    RecordVisitor nothing;
    const ScanResult strict = in.Scan(nothing);
    if (strict.complete && in.ReadSummary()) {
      report.already_complete = true;
      if (out == path) return report;
    }
  } catch (const McapError&) {
    // damaged: recover below
  }

  const std::string tmp = out + ".recovering";
  ScanResult scan;
  {
    WriterOptions options;
    options.profile = in.header().profile;
    options.library = in.header().library.empty() ? library : in.header().library;
    Writer w(tmp, options);
    Copier copier(&w);
    try {
      scan = in.Scan(copier, /*tolerant=*/true);
      w.Close();
    } catch (...) {
      std::remove(tmp.c_str());
      throw;
    }
    report.messages = copier.messages;
  }
  if (std::rename(tmp.c_str(), out.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw McapError(out + ": cannot replace it with the recovered file");
  }
  report.chunks_kept = scan.chunks;
  report.chunks_skipped = scan.skipped_chunks;
  report.bytes_dropped = scan.complete ? 0 : in.size() - scan.good_end;
  report.problem = scan.problem;
  return report;
}

}  // namespace mcsp::mcap

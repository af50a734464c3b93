#include "transport/mcap/recording_file.h"

#include <algorithm>

#include "transport/mcap/private_records.h"

namespace mcsp::mcap {
namespace {

class Loader : public RecordVisitor {
 public:
  explicit Loader(Recording* r) : r_(r) {}
  void OnSchema(const Schema& s) override { r_->schemas[s.id] = s; }
  void OnChannel(const Channel& c) override { r_->channels[c.id] = c; }
  void OnMessage(const Message& m) override {
    RecordedSample s;
    s.channel_id = m.channel_id;
    s.sequence = m.sequence;
    s.log_time = m.log_time;
    s.publish_time = m.publish_time;
    s.data = m.data;
    r_->samples.push_back(s);
    last_message_ = r_->samples.size() - 1;
  }
  void OnPrivate(uint8_t op, std::string_view body, uint64_t at) override {
    switch (static_cast<PrivateOp>(op)) {
      case PrivateOp::kSampleInfo: {
        const SampleInfo info = DecodeSampleInfo(body, at);
        if (last_message_ == kNone || r_->samples[last_message_].channel_id != info.channel_id ||
            r_->samples[last_message_].sequence != info.sequence ||
            r_->samples[last_message_].has_info)
          throw McapError("offset " + std::to_string(at) +
                          ": sample info record does not follow the message it describes");
        r_->samples[last_message_].has_info = true;
        r_->samples[last_message_].info = info;
        break;
      }
      case PrivateOp::kKeySample: {
        const KeySample k = DecodeKeySample(body, at);
        if (!r_->channels.count(k.info.channel_id))
          throw McapError("offset " + std::to_string(at) + ": key sample on unknown channel " +
                          std::to_string(k.info.channel_id));
        RecordedSample s;
        s.channel_id = k.info.channel_id;
        s.sequence = k.info.sequence;
        s.log_time = k.log_time;
        s.publish_time = k.publish_time;
        s.data = k.key;
        s.key_only = true;
        s.has_info = true;
        s.info = k.info;
        r_->samples.push_back(s);
        last_message_ = kNone;
        break;
      }
      case PrivateOp::kLoss:
        r_->losses.push_back(DecodeLoss(body, at));
        break;
      default:
        break;  // someone else's private record
    }
  }
  void OnAttachment(const Attachment& a) override { r_->attachments[a.name] = a.data; }
  void OnMetadata(const Metadata& m) override { r_->metadata.push_back(m); }

 private:
  static constexpr size_t kNone = static_cast<size_t>(-1);
  Recording* r_;
  size_t last_message_ = kNone;
};

}  // namespace

const StringMap* Recording::FindMetadata(const std::string& name) const {
  for (const Metadata& m : metadata)
    if (m.name == name) return &m.metadata;
  return nullptr;
}

Recording LoadRecording(const std::string& path) {
  Recording r;
  r.reader = std::make_unique<Reader>(path);
  auto summary = r.reader->ReadSummary();
  if (!summary)
    throw McapError(path +
                    ": the file has no summary (a recording that was not closed: "
                    "mcsp-record --recover FILE rebuilds it)");
  r.summary = std::move(*summary);
  Loader loader(&r);
  try {
    r.reader->Scan(loader);
  } catch (const McapError& e) {
    const std::string what = e.what();
    // Errors from the reader name the file already; those from decoding private records not.
    throw McapError(what.rfind(path + ": ", 0) == 0 ? what : path + ": " + what);
  }
  std::stable_sort(
      r.samples.begin(), r.samples.end(),
      [](const RecordedSample& a, const RecordedSample& b) { return a.log_time < b.log_time; });
  return r;
}

}  // namespace mcsp::mcap

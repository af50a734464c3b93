// An mcsp recording read whole: its schemas, channels, attachments and metadata, and its DDS
// samples in order, each Message joined with the sample-info record that follows it and each
// key-only sample (dispose, unregister) in its place among them. What mcsp-replay plays and
// mcsp-replay --info describes. Other MCAP files read too, their messages without DDS extras.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "transport/mcap/reader.h"
#include "transport/mcap/records.h"

namespace mcsp::mcap {

struct RecordedSample {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time = 0;
  uint64_t publish_time = 0;
  std::string_view data;  // the serialized sample, or only its key when key_only
  bool key_only = false;
  bool has_info = false;  // whether a sample-info record came with it
  SampleInfo info;
};

struct Recording {
  std::unique_ptr<Reader> reader;  // owns the bytes the views point into
  Summary summary;
  std::map<uint16_t, Schema> schemas;
  std::map<uint16_t, Channel> channels;
  std::vector<RecordedSample> samples;  // ordered by log time (stable: file order breaks ties)
  std::vector<Loss> losses;
  std::vector<Metadata> metadata;
  std::map<std::string, std::string_view> attachments;  // by name

  // The first metadata record called `name`, or nullptr.
  const StringMap* FindMetadata(const std::string& name) const;
};

// Reads and checks the whole file (summary included). Throws McapError naming the file and
// the offset of the first problem; a recording that was not closed is one.
Recording LoadRecording(const std::string& path);

}  // namespace mcsp::mcap

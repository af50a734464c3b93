#include "transport/mcap/recording_info.h"

#include <cstdio>
#include <ctime>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include "transport/mcap/crc32.h"

namespace mcsp::mcap {
namespace {

std::string IsoTime(uint64_t ns) {
  const std::time_t s = static_cast<std::time_t>(ns / 1000000000u);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  std::ostringstream out;
  out << buf << "." << std::setw(9) << std::setfill('0') << ns % 1000000000u << "Z";
  return out.str();
}

std::string Get(const StringMap& m, const std::string& k) {
  auto it = m.find(k);
  return it == m.end() ? "" : it->second;
}

std::string QosSummary(const StringMap& m) {
  std::string s = Get(m, "dds.qos.reliability");
  if (!Get(m, "dds.qos.durability").empty()) s += " " + Get(m, "dds.qos.durability");
  if (Get(m, "dds.qos.history") == "keep_last")
    s += " keep_last " + Get(m, "dds.qos.history.depth");
  else if (!Get(m, "dds.qos.history").empty())
    s += " " + Get(m, "dds.qos.history");
  if (!Get(m, "dds.qos.partition").empty()) s += " partition " + Get(m, "dds.qos.partition");
  return s.empty() ? "(no QoS recorded)" : s;
}

}  // namespace

void PrintRecordingInfo(const Recording& r, std::ostream& out) {
  out << r.reader->path() << ": MCAP from '" << r.reader->header().library << "', profile '"
      << r.reader->header().profile << "', " << r.reader->size() << " bytes\n";
  if (const StringMap* run = r.FindMetadata("mcsp.recording"))
    out << "recorded: domain " << Get(*run, "domain") << ", tag '" << Get(*run, "tag") << "', on "
        << Get(*run, "host") << " by " << Get(*run, "recorder") << " (Cyclone DDS "
        << Get(*run, "cyclonedds_version") << ")\n";

  uint64_t messages = 0, keys = 0, lost = 0, rejected = 0;
  std::map<uint16_t, std::pair<uint64_t, uint64_t>> per_channel;  // messages, key-only
  for (const RecordedSample& s : r.samples) {
    auto& c = per_channel[s.channel_id];
    if (s.key_only) {
      ++keys;
      ++c.second;
    } else {
      ++messages;
      ++c.first;
    }
  }
  for (const Loss& l : r.losses) {
    lost += l.lost;
    rejected += l.rejected;
  }
  if (!r.samples.empty()) {
    const uint64_t a = r.samples.front().log_time, b = r.samples.back().log_time;
    out << "time range: " << IsoTime(a) << " .. " << IsoTime(b) << " (" << std::fixed
        << std::setprecision(3) << static_cast<double>(b - a) * 1e-9 << " s)\n";
    out.unsetf(std::ios::fixed);
  } else {
    out << "time range: (no samples)\n";
  }
  out << messages << " messages and " << keys << " key-only samples (disposes, unregistrations)";
  if (r.summary.statistics) out << " in " << r.summary.statistics->chunk_count << " chunks";
  out << "; " << lost << " samples lost, " << rejected << " rejected while recording\n";

  out << "topics:\n";
  for (const auto& [id, c] : r.channels) {
    const auto counts = per_channel[id];
    std::string type = Get(c.metadata, "dds.type_name");
    std::string schema = "no schema";
    if (auto it = r.schemas.find(c.schema_id); it != r.schemas.end()) {
      if (type.empty()) type = it->second.name;
      schema = it->second.encoding + " schema";
    }
    out << "  " << std::left << std::setw(22) << c.topic << " " << std::setw(26) << type << " "
        << std::right << std::setw(6) << counts.first << " messages " << std::setw(5)
        << counts.second << " key-only  " << QosSummary(c.metadata) << ", " << schema
        << ", channel " << id << "\n";
  }
  std::set<std::string> participants;
  for (const Metadata& m : r.metadata)
    if (m.name == "dds.participant")
      participants.insert(Get(m.metadata, "process") + " pid " + Get(m.metadata, "pid") + " on " +
                          Get(m.metadata, "host"));
  if (!participants.empty()) {
    out << "participants:";
    for (const std::string& p : participants) out << "\n  " << p;
    out << "\n";
  }
  for (const Metadata& m : r.metadata)
    if (m.name == "mcsp.unrecorded_topic" || m.name == "mcsp.schemaless_topic")
      out << (m.name == "mcsp.unrecorded_topic" ? "not recorded: " : "without schema: ")
          << Get(m.metadata, "topic") << " (" << Get(m.metadata, "type")
          << "): " << Get(m.metadata, "reason") << "\n";
}

void PrintSamples(const Recording& r, std::ostream& out) {
  // The payload is shown by its CRC-32, enough to compare two recordings line by line.
  if (r.samples.empty()) return;
  const uint64_t t0 = r.samples.front().log_time;
  static const char* hex = "0123456789abcdef";
  for (const RecordedSample& s : r.samples) {
    const Channel& c = r.channels.at(s.channel_id);
    const char* kind = !s.key_only
                           ? (s.has_info && s.info.dispose_follows ? "data+dispose" : "data")
                       : s.info.instance_state == 32 ? "dispose"
                                                     : "unregister";
    std::string writer;
    if (s.has_info)
      for (int i = 0; i < 16; ++i) {
        if (i == 4 || i == 8 || i == 12) writer += ':';
        writer += hex[s.info.writer_guid[i] >> 4];
        writer += hex[s.info.writer_guid[i] & 15];
      }
    char line[256];
    std::snprintf(
        line, sizeof line, "%12.6f  %-22s #%-5u %-12s state %-3d writer %s  %zu bytes crc %08x",
        static_cast<double>(s.log_time - t0) * 1e-9, c.topic.c_str(), s.sequence, kind,
        s.has_info ? s.info.instance_state : 0, writer.c_str(), s.data.size(), Crc32::Of(s.data));
    out << line << "\n";
  }
}

}  // namespace mcsp::mcap

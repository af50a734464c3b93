#include "transport/recording/recorded_qos.h"

#include <stdexcept>

namespace mcsp::transport {
namespace {

constexpr const char* kPrefix = "dds.qos.";

std::string Duration(dds_duration_t d) {
  return d == DDS_INFINITY ? "infinite" : std::to_string(d) + "ns";
}

dds_duration_t ParseDuration(const std::string& key, const std::string& v) {
  if (v == "infinite") return DDS_INFINITY;
  size_t used = 0;
  long long n = 0;
  try {
    n = std::stoll(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || v.substr(used) != "ns" || n < 0)
    throw std::runtime_error("channel metadata " + key + ": '" + v +
                             "' is not a duration (Nns or infinite)");
  return static_cast<dds_duration_t>(n);
}

int32_t ParseInt(const std::string& key, const std::string& v) {
  size_t used = 0;
  long n = 0;
  try {
    n = std::stol(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != v.size() || n < -1 || n > INT32_MAX)
    throw std::runtime_error("channel metadata " + key + ": '" + v + "' is not an integer");
  return static_cast<int32_t>(n);
}

bool ParseBool(const std::string& key, const std::string& v) {
  if (v == "true") return true;
  if (v == "false") return false;
  throw std::runtime_error("channel metadata " + key + ": '" + v + "' is not true or false");
}

// Partition names as one string: names joined by ',' with ',' and '\' escaped by '\'.
std::string JoinNames(uint32_t n, char** names) {
  std::string out;
  for (uint32_t i = 0; i < n; ++i) {
    if (i) out += ',';
    for (const char* c = names[i]; *c; ++c) {
      if (*c == ',' || *c == '\\') out += '\\';
      out += *c;
    }
  }
  return out;
}

std::vector<std::string> SplitNames(const std::string& s) {
  std::vector<std::string> out(1);
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size()) {
      out.back() += s[++i];
    } else if (s[i] == ',') {
      out.emplace_back();
    } else {
      out.back() += s[i];
    }
  }
  return out;
}

std::string Hex(const void* p, size_t n) {
  static const char* d = "0123456789abcdef";
  std::string out;
  for (size_t i = 0; i < n; ++i) {
    const auto b = static_cast<const unsigned char*>(p)[i];
    out += d[b >> 4];
    out += d[b & 15];
  }
  return out;
}

std::string Unhex(const std::string& key, const std::string& h) {
  auto nibble = [&](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    throw std::runtime_error("channel metadata " + key + ": not hexadecimal");
  };
  if (h.size() % 2) throw std::runtime_error("channel metadata " + key + ": odd hex length");
  std::string out;
  for (size_t i = 0; i < h.size(); i += 2)
    out += static_cast<char>(nibble(h[i]) * 16 + nibble(h[i + 1]));
  return out;
}

const char* HistoryName(dds_history_kind_t k) {
  return k == DDS_HISTORY_KEEP_ALL ? "keep_all" : "keep_last";
}
dds_history_kind_t ParseHistory(const std::string& key, const std::string& v) {
  if (v == "keep_all") return DDS_HISTORY_KEEP_ALL;
  if (v == "keep_last") return DDS_HISTORY_KEEP_LAST;
  throw std::runtime_error("channel metadata " + key + ": '" + v + "' is not a history kind");
}

}  // namespace

mcap::StringMap QosToMetadata(const dds_qos_t* q) {
  mcap::StringMap m;
  auto put = [&](const std::string& k, const std::string& v) { m[kPrefix + k] = v; };
  {
    dds_reliability_kind_t k;
    dds_duration_t t;
    if (dds_qget_reliability(q, &k, &t)) {
      put("reliability", k == DDS_RELIABILITY_RELIABLE ? "reliable" : "best_effort");
      put("reliability.max_blocking_time", Duration(t));
    }
  }
  {
    dds_durability_kind_t k;
    if (dds_qget_durability(q, &k)) {
      static const char* names[] = {"volatile", "transient_local", "transient", "persistent"};
      put("durability", names[k]);
    }
  }
  {
    dds_history_kind_t k;
    int32_t depth;
    if (dds_qget_history(q, &k, &depth)) {
      put("history", HistoryName(k));
      put("history.depth", std::to_string(depth));
    }
  }
  {
    int32_t s, i, spi;
    if (dds_qget_resource_limits(q, &s, &i, &spi)) {
      put("resource_limits.max_samples", std::to_string(s));
      put("resource_limits.max_instances", std::to_string(i));
      put("resource_limits.max_samples_per_instance", std::to_string(spi));
    }
  }
  {
    dds_duration_t delay;
    dds_history_kind_t k;
    int32_t depth, s, i, spi;
    if (dds_qget_durability_service(q, &delay, &k, &depth, &s, &i, &spi)) {
      put("durability_service.cleanup_delay", Duration(delay));
      put("durability_service.history", HistoryName(k));
      put("durability_service.history.depth", std::to_string(depth));
      put("durability_service.max_samples", std::to_string(s));
      put("durability_service.max_instances", std::to_string(i));
      put("durability_service.max_samples_per_instance", std::to_string(spi));
    }
  }
  {
    dds_duration_t t;
    if (dds_qget_deadline(q, &t)) put("deadline", Duration(t));
    if (dds_qget_latency_budget(q, &t)) put("latency_budget", Duration(t));
    if (dds_qget_lifespan(q, &t)) put("lifespan", Duration(t));
  }
  {
    dds_liveliness_kind_t k;
    dds_duration_t lease;
    if (dds_qget_liveliness(q, &k, &lease)) {
      static const char* names[] = {"automatic", "manual_by_participant", "manual_by_topic"};
      put("liveliness", names[k]);
      put("liveliness.lease_duration", Duration(lease));
    }
  }
  {
    dds_ownership_kind_t k;
    int32_t strength;
    if (dds_qget_ownership(q, &k))
      put("ownership", k == DDS_OWNERSHIP_EXCLUSIVE ? "exclusive" : "shared");
    if (dds_qget_ownership_strength(q, &strength))
      put("ownership_strength", std::to_string(strength));
  }
  {
    dds_destination_order_kind_t k;
    if (dds_qget_destination_order(q, &k))
      put("destination_order", k == DDS_DESTINATIONORDER_BY_SOURCE_TIMESTAMP
                                   ? "by_source_timestamp"
                                   : "by_reception_timestamp");
  }
  {
    uint32_t n = 0;
    char** ps = nullptr;
    if (dds_qget_partition(q, &n, &ps)) {
      if (n > 0) put("partition", JoinNames(n, ps));  // none: the default partition
      for (uint32_t i = 0; i < n; ++i) dds_free(ps[i]);
      dds_free(ps);
    }
  }
  {
    dds_presentation_access_scope_kind_t k;
    bool coherent, ordered;
    if (dds_qget_presentation(q, &k, &coherent, &ordered)) {
      static const char* names[] = {"instance", "topic", "group"};
      put("presentation", names[k]);
      put("presentation.coherent_access", coherent ? "true" : "false");
      put("presentation.ordered_access", ordered ? "true" : "false");
    }
  }
  {
    bool autodispose;
    if (dds_qget_writer_data_lifecycle(q, &autodispose))
      put("writer_data_lifecycle.autodispose", autodispose ? "true" : "false");
  }
  {
    int32_t prio;
    if (dds_qget_transport_priority(q, &prio)) put("transport_priority", std::to_string(prio));
  }
  {
    uint32_t n = 0;
    dds_data_representation_id_t* ids = nullptr;
    if (dds_qget_data_representation(q, &n, &ids)) {
      std::string v;
      for (uint32_t i = 0; i < n; ++i) {
        if (i) v += ',';
        v += ids[i] == DDS_DATA_REPRESENTATION_XCDR1   ? "xcdr1"
             : ids[i] == DDS_DATA_REPRESENTATION_XCDR2 ? "xcdr2"
                                                       : std::to_string(ids[i]);
      }
      put("data_representation", v);
      dds_free(ids);
    }
  }
  for (auto [name, get] :
       {std::pair{"user_data", &dds_qget_userdata}, std::pair{"topic_data", &dds_qget_topicdata},
        std::pair{"group_data", &dds_qget_groupdata}}) {
    void* v = nullptr;
    size_t sz = 0;
    if (get(q, &v, &sz) && sz > 0) put(name, Hex(v, sz));
    dds_free(v);
  }
  return m;
}

ReplayQos QosFromMetadata(const mcap::StringMap& meta) {
  auto get = [&](const std::string& k, std::string* v) {
    auto it = meta.find(kPrefix + k);
    if (it == meta.end()) return false;
    *v = it->second;
    return true;
  };
  auto key = [&](const std::string& k) { return std::string(kPrefix) + k; };
  ReplayQos r;
  r.writer = dds_create_qos();
  dds_qos_t* q = r.writer;
  try {
    std::string v, w;
    if (get("reliability", &v)) {
      if (v != "reliable" && v != "best_effort")
        throw std::runtime_error("channel metadata " + key("reliability") + ": '" + v + "'");
      dds_duration_t t = DDS_MSECS(100);
      if (get("reliability.max_blocking_time", &w))
        t = ParseDuration(key("reliability.max_blocking_time"), w);
      dds_qset_reliability(
          q, v == "reliable" ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT, t);
    }
    if (get("durability", &v)) {
      const dds_durability_kind_t k =
          v == "volatile"          ? DDS_DURABILITY_VOLATILE
          : v == "transient_local" ? DDS_DURABILITY_TRANSIENT_LOCAL
          : v == "transient"       ? DDS_DURABILITY_TRANSIENT
          : v == "persistent"
              ? DDS_DURABILITY_PERSISTENT
              : throw std::runtime_error("channel metadata " + key("durability") + ": '" + v + "'");
      dds_qset_durability(q, k);
    }
    if (get("history", &v)) {
      int32_t depth = 1;
      if (get("history.depth", &w)) depth = ParseInt(key("history.depth"), w);
      dds_qset_history(q, ParseHistory(key("history"), v), depth);
    }
    if (get("resource_limits.max_samples", &v)) {
      std::string i = "-1", spi = "-1";
      get("resource_limits.max_instances", &i);
      get("resource_limits.max_samples_per_instance", &spi);
      dds_qset_resource_limits(q, ParseInt(key("resource_limits.max_samples"), v),
                               ParseInt(key("resource_limits.max_instances"), i),
                               ParseInt(key("resource_limits.max_samples_per_instance"), spi));
    }
    if (get("durability_service.history", &v)) {
      std::string delay = "0ns", depth = "1", s = "-1", i = "-1", spi = "-1";
      get("durability_service.cleanup_delay", &delay);
      get("durability_service.history.depth", &depth);
      get("durability_service.max_samples", &s);
      get("durability_service.max_instances", &i);
      get("durability_service.max_samples_per_instance", &spi);
      dds_qset_durability_service(
          q, ParseDuration(key("durability_service.cleanup_delay"), delay),
          ParseHistory(key("durability_service.history"), v),
          ParseInt(key("durability_service.history.depth"), depth),
          ParseInt(key("durability_service.max_samples"), s),
          ParseInt(key("durability_service.max_instances"), i),
          ParseInt(key("durability_service.max_samples_per_instance"), spi));
    }
    if (get("deadline", &v)) dds_qset_deadline(q, ParseDuration(key("deadline"), v));
    if (get("latency_budget", &v))
      dds_qset_latency_budget(q, ParseDuration(key("latency_budget"), v));
    if (get("lifespan", &v)) dds_qset_lifespan(q, ParseDuration(key("lifespan"), v));
    if (get("liveliness", &v)) {
      const dds_liveliness_kind_t k =
          v == "automatic"               ? DDS_LIVELINESS_AUTOMATIC
          : v == "manual_by_participant" ? DDS_LIVELINESS_MANUAL_BY_PARTICIPANT
          : v == "manual_by_topic"
              ? DDS_LIVELINESS_MANUAL_BY_TOPIC
              : throw std::runtime_error("channel metadata " + key("liveliness") + ": '" + v + "'");
      dds_duration_t lease = DDS_INFINITY;
      if (get("liveliness.lease_duration", &w))
        lease = ParseDuration(key("liveliness.lease_duration"), w);
      dds_qset_liveliness(q, k, lease);
    }
    if (get("ownership", &v))
      dds_qset_ownership(q, v == "exclusive" ? DDS_OWNERSHIP_EXCLUSIVE : DDS_OWNERSHIP_SHARED);
    if (get("ownership_strength", &v))
      dds_qset_ownership_strength(q, ParseInt(key("ownership_strength"), v));
    if (get("destination_order", &v))
      dds_qset_destination_order(q, v == "by_source_timestamp"
                                        ? DDS_DESTINATIONORDER_BY_SOURCE_TIMESTAMP
                                        : DDS_DESTINATIONORDER_BY_RECEPTION_TIMESTAMP);
    if (get("partition", &v)) r.partitions = SplitNames(v);
    if (get("writer_data_lifecycle.autodispose", &v))
      dds_qset_writer_data_lifecycle(q, ParseBool(key("writer_data_lifecycle.autodispose"), v));
    if (get("transport_priority", &v))
      dds_qset_transport_priority(q, ParseInt(key("transport_priority"), v));
    if (get("data_representation", &v)) {
      std::vector<dds_data_representation_id_t> ids;
      for (const std::string& s : SplitNames(v)) {
        if (s == "xcdr1")
          ids.push_back(DDS_DATA_REPRESENTATION_XCDR1);
        else if (s == "xcdr2")
          ids.push_back(DDS_DATA_REPRESENTATION_XCDR2);
        else
          throw std::runtime_error("channel metadata " + key("data_representation") + ": '" + s +
                                   "' is not xcdr1 or xcdr2");
      }
      dds_qset_data_representation(q, static_cast<uint32_t>(ids.size()), ids.data());
    }
    if (get("user_data", &v)) {
      const std::string b = Unhex(key("user_data"), v);
      dds_qset_userdata(q, b.data(), b.size());
    }
    if (get("topic_data", &v)) {
      const std::string b = Unhex(key("topic_data"), v);
      dds_qset_topicdata(q, b.data(), b.size());
    }
  } catch (...) {
    dds_delete_qos(q);
    throw;
  }
  return r;
}

std::string ReaderKind::Name() const {
  return std::string(reliability == DDS_RELIABILITY_RELIABLE ? "reliable" : "best-effort") +
         (durable ? " transient-local" : " volatile") +
         (ownership == DDS_OWNERSHIP_EXCLUSIVE ? " exclusive" : "");
}

ReaderKind ReaderKindFor(const dds_qos_t* q) {
  ReaderKind k;
  dds_duration_t t;
  dds_durability_kind_t d;
  // A writer's QoS from discovery states every policy; the defaults stand in if one is absent.
  if (!dds_qget_reliability(q, &k.reliability, &t)) k.reliability = DDS_RELIABILITY_RELIABLE;
  k.durable = dds_qget_durability(q, &d) && d != DDS_DURABILITY_VOLATILE;
  if (!dds_qget_ownership(q, &k.ownership)) k.ownership = DDS_OWNERSHIP_SHARED;
  return k;
}

dds_qos_t* RecorderReaderQos(const ReaderKind& kind) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, kind.reliability, DDS_SECS(1));
  dds_qset_durability(q, kind.durable ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_ownership(q, kind.ownership);
  dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_resource_limits(q, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  dds_qset_deadline(q, DDS_INFINITY);
  dds_qset_latency_budget(q, DDS_INFINITY);
  dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, DDS_INFINITY);
  // Data representation is left to the type: a reader accepts every representation its type
  // allows (asking for XCDR1 on an @appendable type is refused with BAD_PARAMETER).
  return q;
}

}  // namespace mcsp::transport

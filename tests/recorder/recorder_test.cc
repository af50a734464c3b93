// mcsp-record and mcsp-replay as separate processes on loopback, each test on its own
// Discovery/Tag:
// - a planning run of the fleet (mcsp-plan biped_flat) recorded; the file read by @mcap/core
//   (indexed and streamed, CRCs, statistics) and every message decoded against its embedded
//   schema by @foxglove/omgidl-parser + omgidl-serialization (tests/recorder/js/validate.mjs);
// - that recording replayed into another tag while a second recorder runs: payloads byte for
//   byte and source timestamps equal, timing within the tolerance stated below; rate, window
//   and topic selection;
// - traffic of Cyclone's ddsperf (a type mcsp does not know) recorded, read the same way, and
//   replayed to a ddsperf subscriber;
// - recordings cut short, damaged or killed: clear errors and exit codes, --recover.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "tests/fleet/fleet_harness.h"
#include "transport/mcap/reader.h"
#include "transport/mcap/recording_file.h"

namespace mcsp::testing {
namespace {

// Replayed messages keep their recorded offsets from the first message within this much (the
// scheduling and delivery jitter of two loaded processes on a small machine; measured well
// under 5 ms when the machine is idle).
constexpr double kTimingToleranceS = 0.100;

size_t Count(const std::string& text, const std::string& needle) {
  size_t n = 0;
  for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}
bool WaitForOutput(const Child& c, const std::string& needle, double timeout_s) {
  return WaitFor([&] { return c.Output().find(needle) != std::string::npos; }, timeout_s);
}

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void WriteBytes(const std::string& path, const std::string& b) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(b.data(), b.size());
}

// A number of the validator's JSON summary (the line of its output that is a JSON object; its
// complaints are other lines), -1 when there is none or it lacks the key.
long JsonNumber(const std::string& output, const std::string& key) {
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] != '{') continue;
    const nlohmann::json summary = nlohmann::json::parse(line, nullptr, false);
    if (summary.is_discarded() || !summary.is_object()) continue;
    if (!summary.contains(key) || !summary[key].is_number()) return -1;
    return summary[key].get<long>();
  }
  return -1;
}

// One writer's messages on one topic.
struct WriterStream {
  std::vector<std::string> payloads;
  std::vector<uint64_t> log_times, publish_times;
  friend bool operator<(const WriterStream& a, const WriterStream& b) {
    return a.payloads < b.payloads;
  }
};

// What a recording holds per topic, for comparing two of them. Across writers of one topic the
// order a reader sees may differ from the order of sending by a message or two when they send
// within microseconds of each other; each writer's own order is kept.
struct TopicStream {
  std::vector<std::string> payloads;
  std::vector<uint64_t> log_times, publish_times;
  std::map<std::string, WriterStream> by_writer;  // by GUID
  std::vector<WriterStream> Writers() const {
    std::vector<WriterStream> w;
    for (const auto& [guid, ws] : by_writer) w.push_back(ws);
    std::sort(w.begin(), w.end());
    return w;
  }
  // The keys of the instances disposed, by a key-only sample or coalesced into a data sample
  // (how many dispose samples a reader sees of one instance depends on when it takes them).
  std::set<std::string> disposed;
};

std::map<std::string, TopicStream> Streams(const std::string& path) {
  const mcap::Recording r = mcap::LoadRecording(path);
  std::map<std::string, TopicStream> out;
  for (const mcap::RecordedSample& s : r.samples) {
    TopicStream& t = out[r.channels.at(s.channel_id).topic];
    if (s.key_only) {
      if (s.info.instance_state == 32) t.disposed.insert(std::string(s.data));
      continue;
    }
    t.payloads.emplace_back(s.data);
    t.log_times.push_back(s.log_time);
    t.publish_times.push_back(s.publish_time);
    WriterStream& w =
        t.by_writer[std::string(s.info.writer_guid.begin(), s.info.writer_guid.end())];
    w.payloads.emplace_back(s.data);
    w.log_times.push_back(s.log_time);
    w.publish_times.push_back(s.publish_time);
    if (s.info.dispose_follows) t.disposed.insert(std::string(s.info.key));
  }
  return out;
}

// "" if equal, else where the two lists of payloads first differ.
std::string PayloadDifference(const std::vector<std::string>& a,
                              const std::vector<std::string>& b) {
  if (a.size() != b.size())
    return std::to_string(a.size()) + " vs " + std::to_string(b.size()) + " messages";
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i]) return "message " + std::to_string(i) + " differs";
  return "";
}

uint64_t FirstLogTime(const std::map<std::string, TopicStream>& s) {
  uint64_t t = UINT64_MAX;
  for (const auto& [topic, ts] : s)
    if (!ts.log_times.empty()) t = std::min(t, ts.log_times.front());
  return t;
}

class RecorderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    UseLoopbackProfile();
    dir_ = MakeTempDir();
  }
  std::string Tag(const std::string& what) {
    return UniqueTag(std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                     "-" + what);
  }
  Child Run(const std::string& exe, const std::vector<std::string>& args, const std::string& name) {
    return Child(exe.find('/') == std::string::npos ? BinDir() + "/" + exe : exe, args,
                 dir_ + "/" + name + ".log");
  }
  // A recorder that has joined the domain and subscribed to mcsp's topics.
  Child StartRecorder(const std::string& file, const std::string& tag,
                      std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"-o", file, "--tag", tag};
    args.insert(args.end(), extra.begin(), extra.end());
    Child c = Run("mcsp-record", args, "record-" + tag);
    EXPECT_TRUE(WaitForOutput(c, "mcsp-record: recording domain", 30)) << c.Output();
    return c;
  }
  int Stop(Child& c) {
    c.Signal(SIGINT);
    return c.Wait(30);
  }
  // Runs the validator; returns its exit code, its output in *out. -2 if node is missing.
  int Validate(const std::string& file, const std::vector<std::string>& extra, std::string* out) {
#ifdef MCSP_NODE
    struct stat st;
    if (stat(MCSP_RECORDER_JS "/node_modules", &st) != 0) {
      *out = MCSP_RECORDER_JS "/node_modules is missing: run scripts/setup.sh";
      return -2;
    }
    std::vector<std::string> args = {MCSP_RECORDER_JS "/validate.mjs", file};
    args.insert(args.end(), extra.begin(), extra.end());
    Child node(MCSP_NODE, args, dir_ + "/validate.log");
    const int rc = node.Wait(120);
    *out = node.Output();
    return rc;
#else
    (void)file;
    (void)extra;
    *out = "node was not found when mcsp was configured";
    return -2;
#endif
  }
  // `schemaless`: how many messages are expected on channels recorded without a schema.
  void ExpectValid(const std::string& file, const std::vector<std::string>& extra = {},
                   long schemaless = 0) {
    std::string out;
    const int rc = Validate(file, extra, &out);
    if (rc == -2) GTEST_SKIP() << out;
    ASSERT_EQ(rc, 0) << out;
    const long messages = JsonNumber(out, "messages");
    EXPECT_GT(messages, 0) << out;
    EXPECT_EQ(JsonNumber(out, "schemaless"), schemaless) << out;
    EXPECT_EQ(JsonNumber(out, "decoded"), messages - schemaless)
        << "every message with a schema decoded\n"
        << out;
    // The fleet's own topics decode with the library as published: only a foreign topic named
    // --foreign-xcdr2 may need the rule it lacks.
    if (std::find(extra.begin(), extra.end(), "--foreign-xcdr2") == extra.end()) {
      EXPECT_EQ(JsonNumber(out, "foreignXcdr2"), 0) << out;
    }
  }
  // A planning run of the fleet, recorded.
  // A planning run of the fleet, recorded; `kill_hard`: the recorder is killed with SIGKILL
  // once the plan is on disk, instead of stopped.
  void RecordPlanningRun(const std::string& file, std::vector<std::string> recorder_args = {},
                         bool kill_hard = false) {
    const std::string tag = Tag("plan");
    Child rec = StartRecorder(file, tag, recorder_args);
    Child plan =
        Run("mcsp-plan",
            {ScenarioPath("biped_flat.pbtxt"), "--tag", tag, "--quiet", "--out", dir_ + "/plan.pb"},
            "plan");
    ASSERT_EQ(plan.Wait(180), 0) << plan.Output();
    // The coordinator waits for its plan to be acknowledged before it exits; once the
    // recorder has seen the plan's writer, the plan is in its reader.
    ASSERT_TRUE(WaitForOutput(rec, "+ mcsp/plan (", 10)) << rec.Output();
    if (kill_hard) {
      ASSERT_TRUE(WaitFor([&] { return ChunksOnDiskHold(file, "mcsp/plan"); }, 10));
      rec.Signal(SIGKILL);
      ASSERT_EQ(rec.Wait(10), 128 + SIGKILL);
    } else {
      ASSERT_EQ(Stop(rec), 0) << rec.Output();
    }
  }
  // Whether the complete chunks written so far hold a message on `topic`.
  static bool ChunksOnDiskHold(const std::string& file, const std::string& topic) {
    struct Finder : mcap::RecordVisitor {
      std::map<uint16_t, std::string> topics;
      bool found = false;
      const std::string* want = nullptr;
      void OnChannel(const mcap::Channel& c) override { topics[c.id] = c.topic; }
      void OnMessage(const mcap::Message& m) override { found |= topics[m.channel_id] == *want; }
    } finder;
    finder.want = &topic;
    try {
      mcap::Reader(file).Scan(finder, /*tolerant=*/true);
    } catch (const mcap::McapError&) {
      return false;
    }
    return finder.found;
  }
  std::string dir_;
};

TEST_F(RecorderTest, PlanningRunIsReadAndDecodedByTheFoxgloveLibraries) {
  const std::string file = dir_ + "/run.mcap";
  RecordPlanningRun(file);
  if (HasFatalFailure()) return;
  ExpectValid(file, {"--expect-topic", "mcsp/scenario", "--expect-topic", "mcsp/solve_request",
                     "--expect-topic", "mcsp/solve_result", "--expect-topic", "mcsp/worker_status",
                     "--expect-topic", "mcsp/plan_progress", "--expect-topic", "mcsp/plan"});

  // Every request of the plan was answered, and both are in the recording.
  const auto streams = Streams(file);
  EXPECT_GE(streams.at("mcsp/solve_result").payloads.size(),
            streams.at("mcsp/solve_request").payloads.size());
  EXPECT_EQ(streams.at("mcsp/plan").payloads.size(), 1u);

  Child info = Run("mcsp-replay", {"--info", file}, "info");
  ASSERT_EQ(info.Wait(30), 0) << info.Output();
  const std::string text = info.Output();
  for (const char* s : {"mcsp/solve_request", "mcsp::wire::SolveRequest", "time range:",
                        "reliable transient_local keep_last 1", "mcsp-coordinator pid"})
    EXPECT_NE(text.find(s), std::string::npos) << s << "\n" << text;
}

TEST_F(RecorderTest, ReplayIntoAnotherTagIsByteIdenticalWithItsTiming) {
  const std::string original = dir_ + "/run.mcap";
  RecordPlanningRun(original);
  if (HasFatalFailure()) return;

  const std::string again = dir_ + "/again.mcap";
  const std::string tag = Tag("replay");
  Child rec = StartRecorder(again, tag);
  Child replay = Run("mcsp-replay", {original, "--tag", tag, "--wait-for-readers", "20"}, "replay");
  ASSERT_EQ(replay.Wait(120), 0) << replay.Output();
  EXPECT_EQ(replay.Output().find("readers; replaying anyway"), std::string::npos)
      << replay.Output();
  ASSERT_EQ(Stop(rec), 0) << rec.Output();
  ExpectValid(again);

  const auto a = Streams(original), b = Streams(again);
  ASSERT_EQ(a.size(), b.size());
  const uint64_t a0 = FirstLogTime(a), b0 = FirstLogTime(b);
  double worst = 0;
  for (const auto& [topic, x] : a) {
    ASSERT_TRUE(b.count(topic)) << topic;
    const TopicStream& y = b.at(topic);
    // One replay writer per recorded writer, each with the same messages in the same order.
    const std::vector<WriterStream> wx = x.Writers(), wy = y.Writers();
    ASSERT_EQ(wx.size(), wy.size()) << topic << ": writers";
    for (size_t k = 0; k < wx.size(); ++k) {
      ASSERT_EQ(PayloadDifference(wx[k].payloads, wy[k].payloads), "") << topic << " writer " << k;
      for (size_t i = 0; i < wx[k].payloads.size(); ++i) {
        EXPECT_EQ(wx[k].publish_times[i], wy[k].publish_times[i])
            << topic << " writer " << k << " source timestamp " << i;
        const double dx = static_cast<double>(wx[k].log_times[i] - a0) * 1e-9;
        const double dy = static_cast<double>(wy[k].log_times[i] - b0) * 1e-9;
        worst = std::max(worst, std::abs(dx - dy));
      }
    }
    EXPECT_EQ(x.disposed, y.disposed) << topic << ": the same instances disposed";
  }
  EXPECT_LE(worst, kTimingToleranceS) << "worst offset difference " << worst << " s";
  std::cout << "replay timing: worst offset difference " << worst * 1e3 << " ms\n";
}

// A replay into a tag where a fleet is live would make its workers solve the recorded requests
// again: refused, unless asked for with --force.
TEST_F(RecorderTest, ReplayIntoALiveFleetNeedsForce) {
  const std::string original = dir_ + "/run.mcap";
  RecordPlanningRun(original);
  if (HasFatalFailure()) return;
  const std::string tag = Tag("live");
  Child worker = Run("mcsp-solver", {"--id", "live-solver", "--tag", tag}, "live-solver");
  ASSERT_TRUE(WaitForOutput(worker, "ready", 30)) << worker.Output();
  Child refused = Run("mcsp-replay", {original, "--tag", tag}, "replay-refused");
  ASSERT_EQ(refused.Wait(60), 2) << refused.Output();
  EXPECT_NE(refused.Output().find("has a live fleet (another participant writes mcsp/"),
            std::string::npos)
      << refused.Output();
  EXPECT_EQ(worker.Output().find("loaded"), std::string::npos) << worker.Output();
  Child forced = Run("mcsp-replay", {original, "--tag", tag, "--force"}, "replay-forced");
  ASSERT_EQ(forced.Wait(120), 0) << forced.Output();
  worker.Signal(SIGTERM);
  ASSERT_EQ(worker.Wait(10), 0);
  EXPECT_NE(worker.Output().find("loaded"), std::string::npos)
      << "with --force the recorded scenario reached the live worker\n"
      << worker.Output();
}

TEST_F(RecorderTest, ReplayRateWindowAndTopics) {
  const std::string original = dir_ + "/run.mcap";
  RecordPlanningRun(original);
  if (HasFatalFailure()) return;
  const auto a = Streams(original);
  const TopicStream& status = a.at("mcsp/worker_status");
  const uint64_t a0 = FirstLogTime(a);

  // The window opens just before the first worker status of the recording and lasts 1 s, so it
  // holds at least that message: a recording without any would be a recorder's failure.
  double first_status = 1e300;
  for (const WriterStream& w : status.Writers())
    for (uint64_t t : w.log_times)
      first_status = std::min(first_status, static_cast<double>(t - a0) * 1e-9);
  ASSERT_LT(first_status, 1e300) << "the recording has no worker status";
  const double start = std::max(0.0, first_status - 0.01), end = start + 1.0;

  // Twice as fast, worker status only, over that window.
  const std::string again = dir_ + "/window.mcap";
  const std::string tag = Tag("window");
  Child rec = StartRecorder(again, tag);
  Child replay =
      Run("mcsp-replay",
          {original, "--tag", tag, "--rate", "2", "--start", std::to_string(start), "--end",
           std::to_string(end), "--topics", "mcsp/worker_*", "--wait-for-readers", "20"},
          "replay");
  ASSERT_EQ(replay.Wait(120), 0) << replay.Output();
  ASSERT_EQ(Stop(rec), 0) << rec.Output();
  const auto b = Streams(again);
  // Per writer (their relative order is a reader's, see TopicStream): the recorded messages
  // inside the window, with their offsets into the recording. std::to_string rounds to 1 us;
  // the window here is the one the replayer was given.
  const double from = std::stod(std::to_string(start)), to = std::stod(std::to_string(end));
  std::vector<WriterStream> expected;
  double first = 1e300;
  for (const WriterStream& w : status.Writers()) {
    WriterStream in;
    for (size_t i = 0; i < w.payloads.size(); ++i) {
      const double t = static_cast<double>(w.log_times[i] - a0) * 1e-9;
      if (t < from || t > to) continue;
      in.payloads.push_back(w.payloads[i]);
      in.log_times.push_back(w.log_times[i]);
      first = std::min(first, t);
    }
    if (!in.payloads.empty()) expected.push_back(in);
  }
  std::sort(expected.begin(), expected.end());
  ASSERT_FALSE(expected.empty()) << "the window holds the first worker status";
  ASSERT_EQ(b.size(), 1u) << "only mcsp/worker_status";
  const std::vector<WriterStream> got = b.at("mcsp/worker_status").Writers();
  ASSERT_EQ(got.size(), expected.size()) << "writers with messages in the window";
  const uint64_t b0 = FirstLogTime(b);
  for (size_t k = 0; k < expected.size(); ++k) {
    ASSERT_EQ(PayloadDifference(got[k].payloads, expected[k].payloads), "") << "writer " << k;
    for (size_t i = 0; i < expected[k].log_times.size(); ++i) {
      const double t = static_cast<double>(expected[k].log_times[i] - a0) * 1e-9;
      const double want = (t - first) / 2;
      const double at = static_cast<double>(got[k].log_times[i] - b0) * 1e-9;
      EXPECT_NEAR(at, want, kTimingToleranceS) << "writer " << k << " message " << i;
    }
  }
}

TEST_F(RecorderTest, DdsperfTrafficIsRecordedDecodedAndReplayed) {
  const std::string file = dir_ + "/ddsperf.mcap";
  const std::string tag = Tag("perf");
  Child rec = StartRecorder(file, tag);
  // ddsperf takes the tag from the loopback profile's ${MCSP_TAG}.
  setenv("MCSP_TAG", tag.c_str(), 1);
  Child pub = Run("/usr/bin/ddsperf", {"-D", "3", "pub", "100Hz", "size", "100"}, "ddsperf-pub");
  unsetenv("MCSP_TAG");
  ASSERT_EQ(pub.Wait(60), 0) << pub.Output();
  ASSERT_TRUE(WaitForOutput(rec, "+ DDSPerfRDataKS (KeyedSeq)", 10)) << rec.Output();
  ASSERT_EQ(Stop(rec), 0) << rec.Output();
  ExpectValid(file, {"--expect-topic", "DDSPerfRDataKS", "--min-messages", "100"});
  const auto a = Streams(file);
  const size_t recorded = a.at("DDSPerfRDataKS").payloads.size();
  EXPECT_GE(recorded, 100u);

  // Replay to a recorder and to a ddsperf subscriber, with no mcsp type involved.
  const std::string again = dir_ + "/ddsperf-again.mcap";
  const std::string tag2 = Tag("perf-replay");
  Child rec2 = StartRecorder(again, tag2);
  setenv("MCSP_TAG", tag2.c_str(), 1);
  Child sub = Run("/usr/bin/ddsperf",
                  {"-D", "20", "-Qsamples:" + std::to_string(recorded / 2), "sub"}, "ddsperf-sub");
  unsetenv("MCSP_TAG");
  Child replay =
      Run("mcsp-replay",
          {file, "--tag", tag2, "--topics", "DDSPerfRDataKS", "--wait-for-readers", "20",
           // Both readers: ddsperf's is there first, the recorder's only once it has discovered
           // the replay's writer; starting on the first would cost the recording its first samples.
           "--min-readers", "2"},
          "replay");
  ASSERT_EQ(replay.Wait(120), 0) << replay.Output();
  ASSERT_EQ(Stop(rec2), 0) << rec2.Output();
  sub.Signal(SIGINT);
  EXPECT_EQ(sub.Wait(30), 0) << "ddsperf sub got at least half of the samples\n" << sub.Output();
  const auto b = Streams(again);
  ASSERT_TRUE(b.count("DDSPerfRDataKS")) << rec2.Output();
  EXPECT_EQ(PayloadDifference(b.at("DDSPerfRDataKS").payloads, a.at("DDSPerfRDataKS").payloads),
            "");
}

// Types of every kind the omgidl readers take, learnt by type discovery: the IDL the recorder
// writes from their type objects decodes every sample, and the descriptors it attaches replay
// them; a type the omgidl readers cannot take (a bitmask) is recorded and replayed without a
// schema.
TEST_F(RecorderTest, ForeignTypesGetIdlFromTheirTypeObjectsAndReplay) {
  const std::string file = dir_ + "/probe.mcap";
  const std::string tag = Tag("probe");
  Child rec = StartRecorder(file, tag);
  Child pub = Run(std::string(MCSP_BINARY_DIR) + "/tests/probe_publisher", {tag, "30"}, "probe");
  ASSERT_EQ(pub.Wait(60), 0) << pub.Output();
  // The disposes of the writers' deletion arrive before the recorder learns that they left.
  for (const char* topic : {"probe/reading", "probe/settings", "probe/camera", "probe/health"})
    ASSERT_TRUE(WaitForOutput(rec, std::string("- ") + topic + " writer ", 20)) << topic << "\n"
                                                                                << rec.Output();
  ASSERT_EQ(Stop(rec), 0) << rec.Output();
  EXPECT_EQ(rec.Output().find("not recording"), std::string::npos) << rec.Output();
  // The bitmask has no omgidl spelling: recorded all the same, without a schema, and said so.
  EXPECT_NE(rec.Output().find("probe/health (type probe::Health) is recorded without a schema: "
                              "IDL text cannot express it for the omgidl readers: bitmasks"),
            std::string::npos)
      << rec.Output();
  // Reading and Camera are @appendable with sequences of structs and strings: XCDR2, which
  // Foxglove's decoder (1.0.3) cannot read as published; the validator shows they hold what
  // was sent by decoding them with the one rule it lacks. Settings (@mutable, no such
  // sequence) decodes as published.
  ExpectValid(file,
              {"--expect-topic", "probe/reading", "--expect-topic", "probe/settings",
               "--expect-topic", "probe/camera", "--min-messages", "120", "--foreign-xcdr2",
               "probe/reading", "--foreign-xcdr2", "probe/camera"},
              30);
  const mcap::Recording r = mcap::LoadRecording(file);
  std::string idl;
  for (const auto& [id, schema] : r.schemas) idl += schema.data;
  for (const char* s : {"enum Mode { IDLE, RUNNING, FAILED }", "union Payload switch (probe::Mode)",
                        "typedef double Vec3[3];", "@mutable struct Settings",
                        "@appendable struct Reading", "@key string site;", "long matrix[2][3];",
                        "sequence<probe::geometry::Point> route;", "string<16> label;",
                        "@appendable struct Camera { long serial; string model; "
                        "sequence<probe::geometry::Point> frustum; float fps; };"})
    EXPECT_NE(idl.find(s), std::string::npos) << s << "\n" << idl;

  const std::string again = dir_ + "/probe-again.mcap";
  const std::string tag2 = Tag("probe-replay");
  Child rec2 = StartRecorder(again, tag2);
  Child replay = Run("mcsp-replay", {file, "--tag", tag2, "--wait-for-readers", "20"}, "replay");
  ASSERT_EQ(replay.Wait(120), 0) << replay.Output();
  ASSERT_EQ(Stop(rec2), 0) << rec2.Output();
  const auto a = Streams(file), b = Streams(again);
  for (const char* topic : {"probe/reading", "probe/settings", "probe/camera", "probe/health"}) {
    ASSERT_TRUE(b.count(topic)) << topic << "\n" << rec2.Output();
    EXPECT_EQ(PayloadDifference(a.at(topic).payloads, b.at(topic).payloads), "") << topic;
    EXPECT_EQ(a.at(topic).disposed, b.at(topic).disposed) << topic;
  }
  // One instance disposed by the publisher, the other two by its writer's deletion.
  EXPECT_EQ(a.at("probe/reading").disposed.size(), 3u);
  // The camera's dispose key comes under another encapsulation than its data (Cyclone 0.10);
  // the replayer puts it right.
  EXPECT_NE(replay.Output().find("probe/camera: key-only samples re-sent"), std::string::npos)
      << replay.Output();
}

// A reader of exclusive-ownership writers keeps only the owner's samples of an instance, and
// the recorder's reader is one: it records the stronger writer and says how many it lost.
TEST_F(RecorderTest, SamplesThatTheRecorderCannotKeepAreReportedAsLost) {
  const std::string file = dir_ + "/owned.mcap";
  const std::string tag = Tag("owned");
  Child rec = StartRecorder(file, tag);
  Child pub = Run(std::string(MCSP_BINARY_DIR) + "/tests/rival_writers", {tag, "5"}, "rivals");
  ASSERT_EQ(pub.Wait(60), 0) << pub.Output();
  ASSERT_TRUE(WaitFor([&] { return Count(rec.Output(), "- probe/owned writer ") == 2; }, 20))
      << rec.Output();
  ASSERT_EQ(Stop(rec), 0) << rec.Output();
  // Cyclone may report the losses in more than one status change (seen: 1, then 4): the
  // recorder's lines must add up to the 5 samples of the weaker writer.
  int reported = 0;
  {
    const std::string prefix = "probe/owned (reliable volatile exclusive reader): ";
    const std::string out = rec.Output();
    for (size_t pos = out.find(prefix); pos != std::string::npos; pos = out.find(prefix, pos + 1)) {
      reported += std::atoi(out.c_str() + pos + prefix.size());
    }
  }
  EXPECT_EQ(reported, 5) << rec.Output();
  EXPECT_NE(rec.Output().find(", 5 lost, 0 rejected"), std::string::npos) << rec.Output();

  const mcap::Recording r = mcap::LoadRecording(file);
  uint64_t lost = 0;
  for (const mcap::Loss& l : r.losses) {
    EXPECT_EQ(l.topic, "probe/owned");
    lost += l.lost;
  }
  EXPECT_EQ(lost, 5u);
  const mcap::StringMap* end = r.FindMetadata("mcsp.recording_end");
  ASSERT_NE(end, nullptr);
  EXPECT_EQ(end->at("lost"), "5");
  EXPECT_EQ(Streams(file).at("probe/owned").payloads.size(), 1u) << "the owner's sample only";
  Child info = Run("mcsp-replay", {"--info", file}, "info");
  EXPECT_EQ(info.Wait(30), 0) << info.Output();
  EXPECT_NE(info.Output().find("5 samples lost, 0 rejected while recording"), std::string::npos)
      << info.Output();
}

TEST_F(RecorderTest, DamagedRecordingsGiveClearErrorsAndRecover) {
  const std::string file = dir_ + "/run.mcap";
  RecordPlanningRun(file, {"--flush-interval", "0.1"});  // several chunks
  if (HasFatalFailure()) return;
  const std::string bytes = ReadBytes(file);
  ASSERT_GT(bytes.size(), 1000u);

  const std::string cut = dir_ + "/cut.mcap";
  WriteBytes(cut, bytes.substr(0, bytes.size() / 2));
  const std::string bad = dir_ + "/bad.mcap";
  std::string flipped = bytes;
  flipped[bytes.size() / 3] ^= 0x5A;
  WriteBytes(bad, flipped);
  const std::string text = dir_ + "/text.mcap";
  WriteBytes(text, "not a recording\n");

  for (const std::string& f : {cut, bad, text}) {
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"--info", f}, std::vector<std::string>{f, "--tag", Tag("x")}}) {
      Child c = Run("mcsp-replay", args, "broken");
      EXPECT_EQ(c.Wait(30), 2) << c.Output();
      const std::string out = c.Output();
      EXPECT_NE(out.find(f + ": offset "), std::string::npos) << out;
    }
  }
  // The cut file lacks its summary; --recover keeps its complete chunks.
  Child recover = Run("mcsp-record", {"--recover", cut}, "recover");
  ASSERT_EQ(recover.Wait(30), 0) << recover.Output();
  EXPECT_NE(recover.Output().find("recovered"), std::string::npos) << recover.Output();
  Child info = Run("mcsp-replay", {"--info", cut}, "info-recovered");
  EXPECT_EQ(info.Wait(30), 0) << info.Output();
  ExpectValid(cut);
  Child garbage = Run("mcsp-record", {"--recover", text}, "recover-text");
  EXPECT_EQ(garbage.Wait(30), 2) << garbage.Output();
  EXPECT_NE(garbage.Output().find("not an MCAP file"), std::string::npos) << garbage.Output();
}

TEST_F(RecorderTest, HardKilledRecorderLeavesCompleteChunksThatRecover) {
  const std::string file = dir_ + "/killed.mcap";
  RecordPlanningRun(file, {"--flush-interval", "0.2"}, /*kill_hard=*/true);
  if (HasFatalFailure()) return;

  Child info = Run("mcsp-replay", {"--info", file}, "info-killed");
  EXPECT_EQ(info.Wait(30), 2) << info.Output();
  EXPECT_NE(info.Output().find("mcsp-record --recover"), std::string::npos) << info.Output();
  Child recover = Run("mcsp-record", {"--recover", file}, "recover");
  ASSERT_EQ(recover.Wait(30), 0) << recover.Output();
  ExpectValid(file, {"--expect-topic", "mcsp/plan"});
}

}  // namespace
}  // namespace mcsp::testing

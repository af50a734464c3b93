// What the fleet says to itself, as domain types: the DDS samples of idl/fleet.idl after
// conversion (transport/wire_conversion.h). Nothing here knows DDS, so the coordinator's
// evaluator and the worker loop are written against these.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/convex_hull.h"
#include "core/inverse_stance_query.h"
#include "core/plan.h"

namespace mcsp::transport {

struct UrdfText {
  std::string path;  // as written in the scenario
  std::string text;
};

// A collision mesh's hull, named as the scenario and its URDF name the mesh.
struct MeshHullText {
  std::string urdf;      // as written in the scenario
  std::string filename;  // as written in the URDF
  Vector3 scale = Vector3::Ones();
  ConvexHull hull;
};

struct ScenarioMessage {
  std::string plan_id;
  std::string source;  // the scenario file's name
  std::string text;    // the scenario file's protobuf text
  std::vector<UrdfText> urdfs;
  std::vector<MeshHullText> mesh_hulls;
};

struct SolveRequestMessage {
  std::string plan_id;
  uint64_t request_id = 0;
  uint32_t attempt = 0;
  std::string worker_id;
  InverseStanceQuery query;
};

struct SolveResultMessage {
  std::string plan_id;
  uint64_t request_id = 0;
  uint32_t attempt = 0;
  std::string worker_id;
  uint64_t incarnation = 0;
  InverseStanceResult result;
};

enum class WorkerRole { kAgent, kSolver };
const char* ToString(WorkerRole role);

struct WorkerStatusMessage {
  std::string worker_id;
  WorkerRole role = WorkerRole::kSolver;
  std::string robot;  // an agent's robot
  uint32_t capacity = 1;
  uint32_t in_flight = 0;
  uint64_t incarnation = 0;
  std::string host;
  int32_t pid = 0;
  uint64_t solved = 0;
};

struct PlanProgressMessage {
  std::string plan_id;
  int expansions = 0;
  int tree_size = 0;
  int queue_size = 0;
  double best_cost = 0.0;
  int solves = 0;
  double elapsed_s = 0.0;
};

struct PlanMessage {
  std::string plan_id;
  Plan plan;
};

// A DDS participant's identity (its GUID prefix): who really sent a sample, whatever the
// sample says about itself.
struct PeerKey {
  std::array<uint8_t, 16> bytes{};
  friend bool operator==(const PeerKey& a, const PeerKey& b) { return a.bytes == b.bytes; }
  friend bool operator!=(const PeerKey& a, const PeerKey& b) { return !(a == b); }
  friend bool operator<(const PeerKey& a, const PeerKey& b) { return a.bytes < b.bytes; }
};
// Hex of the participant's GUID prefix, for log lines.
std::string PeerName(const PeerKey& peer);

enum class InstanceState {
  kAlive,
  kDisposed,   // its writer disposed it: a clean end
  kNoWriters,  // its writers are gone without disposing: a crash or a lost lease
};

// One taken sample. For a disposed or writerless instance only the key fields are set.
template <class T>
struct Received {
  T value;
  PeerKey publisher;
  InstanceState state = InstanceState::kAlive;
  bool valid_data = true;
};

}  // namespace mcsp::transport

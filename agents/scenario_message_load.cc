#include "agents/scenario_message_load.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"

namespace mcsp {

LoadedScenario LoadScenarioMessage(const transport::ScenarioMessage& message) {
  std::map<std::string, std::string> urdfs;
  for (const auto& u : message.urdfs) urdfs[u.path] = u.text;
  ScenarioReaders readers;
  readers.read_urdf = [&](const std::string& path) {
    auto it = urdfs.find(path);
    if (it == urdfs.end())
      throw InputError(message.source + ": URDF '" + path + "' is not in the message");
    return it->second;
  };
  // The coordinator's hulls, as sent: no mesh file is read here.
  std::vector<MeshHullRecord> hulls;
  for (const auto& h : message.mesh_hulls) {
    MeshHullRecord record;
    record.urdf = h.urdf;
    record.filename = h.filename;
    record.scale = h.scale;
    record.hull = std::make_shared<const ConvexHull>(h.hull);
    hulls.push_back(std::move(record));
  }
  const MeshHullReader recorded = RecordedMeshHulls(std::move(hulls));
  readers.mesh_hulls = [&](const std::string&, const MeshHullOptions&) { return recorded; };
  return LoadScenarioText(message.text, message.source, readers);
}

}  // namespace mcsp

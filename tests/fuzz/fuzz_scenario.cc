// libFuzzer target: scenario text through the loader, with the project's own URDFs as the
// files it may name (read once, from memory afterwards). Refusals are InputError; anything
// else (a crash, a sanitizer report, another exception) is a finding.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

#include "core/error.h"
#include "io/scenario_loader.h"
#include "io/urdf_loader.h"

namespace {

const std::map<std::string, std::string>& Urdfs() {
  static const std::map<std::string, std::string> urdfs = [] {
    std::map<std::string, std::string> m;
    for (const char* name : {"flat_ground", "hill_terrain", "hrp2like", "box", "ball", "finger",
                             "table", "counter", "monkey_bars"}) {
      const std::string path = std::string("models/") + name + ".urdf";
      m[path] = mcsp::ReadTextFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/" + path);
    }
    return m;
  }();
  return urdfs;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  mcsp::ScenarioReaders readers;
  readers.read_urdf = [](const std::string& path) {
    const auto it = Urdfs().find(path);
    if (it == Urdfs().end()) throw mcsp::InputError("fuzz: no URDF '" + path + "'");
    return it->second;
  };
  try {
    mcsp::LoadScenarioText(text, "fuzz.pbtxt", readers);
  } catch (const mcsp::InputError&) {
  }
  return 0;
}

// Scenario files: protobuf text format (schema idl/scenario.proto) -> core Scenario. Syntax
// errors read "file:line:col: message"; errors of meaning (unknown robot or body, non-convex or
// non-planar polygon, negative friction, duplicate surface pair...) name the offending field
// with its position as well. A scenario is returned whole or not at all.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/scenario.h"
#include "io/mesh_hulls.h"

namespace mcsp {

struct LoadedScenario {
  Scenario scenario;
  std::vector<std::string> notes;  // harmless things worth telling (skipped meshes...)
};

// Reads a URDF (or an SRDF) given the path written in the scenario (relative to the scenario's
// folder).
using UrdfReader = std::function<std::string(const std::string& urdf_path)>;

// The collision hulls of one URDF's meshes (the URDF named as the scenario writes it), found
// with the scenario's mesh options (package paths as the scenario writes them).
using MeshHullsFactory =
    std::function<MeshHullReader(const std::string& urdf, const MeshHullOptions& options)>;

// Where a mesh file the URDF names is, for the viewer; "" when it cannot be found.
using MeshFileResolver = std::function<std::string(
    const std::string& urdf, const std::string& filename, const MeshHullOptions& options)>;

struct ScenarioReaders {
  UrdfReader read_urdf;
  MeshHullsFactory mesh_hulls;  // null: a collision mesh is an error
  MeshFileResolver mesh_files;  // null: RobotSource::mesh_files stay empty
};

// What a scenario was built from: the file's text, every URDF and SRDF it read (in urdfs), by
// the path written in the scenario, and the hull of every collision mesh. Enough to build the
// same scenario on another host, which needs no files.
struct ScenarioSources {
  std::string text;
  std::vector<std::pair<std::string, std::string>> urdfs;  // (path as written, text)
  std::vector<MeshHullRecord> mesh_hulls;
};

// Loads a scenario file; URDF paths are resolved relative to its folder. If sources is given,
// the texts read are recorded there.
LoadedScenario LoadScenarioFile(const std::string& path, ScenarioSources* sources = nullptr);

// Loads scenario text. source names it in messages; URDFs come from read_urdf (for instance
// from text carried inside a DDS message, so remote hosts need no files).
LoadedScenario LoadScenarioText(const std::string& text, const std::string& source,
                                const UrdfReader& read_urdf);
// The same, with mesh hulls (e.g. RecordedMeshHulls of the hulls a DDS message carried).
LoadedScenario LoadScenarioText(const std::string& text, const std::string& source,
                                const ScenarioReaders& readers);

}  // namespace mcsp

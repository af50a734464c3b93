// Mesh files (STL binary and ASCII, COLLADA .dae, OBJ, and whatever else assimp reads) as the
// points of their triangles, in the file's own frame and units: node transforms and a COLLADA
// <unit> are applied, a COLLADA up axis is not (URDF meshes are used as their coordinates say,
// the way ROS tools draw them).
#pragma once

#include <string>
#include <vector>

#include "core/spatial.h"

namespace mcsp {

struct MeshPoints {
  std::vector<Vector3> points;
  int triangles = 0;
};

// Throws InputError naming the path for a missing or unreadable file, a format assimp cannot
// read, or a file with no triangles.
MeshPoints ReadMeshPoints(const std::string& path);

}  // namespace mcsp

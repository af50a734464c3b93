// Where the collision hulls of a URDF's meshes come from: read from disk (the mesh file found
// by io/package_path.h, read by io/mesh_file.h, hulled by io/convex_hull_builder.h), or answered
// from hulls recorded earlier, as a worker does with the hulls the coordinator sent it: the
// worker needs no mesh files and uses exactly the coordinator's shapes.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "io/convex_hull_builder.h"
#include "io/package_path.h"
#include "io/urdf_loader.h"

namespace mcsp {

struct MeshHullOptions {
  PackageSearch search;  // besides ROS_PACKAGE_PATH and the URDF's own folders
  HullOptions hull;
};

// One mesh as it was made into a hull.
struct MeshHullRecord {
  std::string urdf;      // MeshRequest::urdf
  std::string filename;  // MeshRequest::filename
  Vector3 scale = Vector3::Ones();
  std::shared_ptr<const ConvexHull> hull;
  // Known only where the file was read:
  std::string path;  // the file read
  int mesh_triangles = 0;
  int full_hull_vertices = 0;
  double max_deviation = 0.0;  // HullResult::max_deviation
  bool flat = false;
};

// Reads meshes of the URDF at urdf_path (the file itself, for relative mesh paths). Each file
// and scale is read once per reader. Every hull made is appended to *record when given.
MeshHullReader DiskMeshHulls(const std::string& urdf_path, const MeshHullOptions& options,
                             std::vector<MeshHullRecord>* record);

// Answers from records by (urdf, filename, scale); a mesh not among them is an InputError.
MeshHullReader RecordedMeshHulls(std::vector<MeshHullRecord> records);

}  // namespace mcsp

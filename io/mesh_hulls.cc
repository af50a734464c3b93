#include "io/mesh_hulls.h"

#include <map>
#include <tuple>

#include "core/error.h"
#include "io/mesh_file.h"

namespace mcsp {
namespace {

using Key = std::tuple<std::string, double, double, double>;

bool Matches(const MeshHullRecord& r, const MeshRequest& q) {
  return r.urdf == q.urdf && r.filename == q.filename && r.scale == q.scale;
}

}  // namespace

MeshHullReader DiskMeshHulls(const std::string& urdf_path, const MeshHullOptions& options,
                             std::vector<MeshHullRecord>* record) {
  auto cache = std::make_shared<std::map<Key, MeshHullRecord>>();
  return [urdf_path, options, record, cache](const MeshRequest& request) {
    const std::string path =
        ResolveMeshPath(request.filename, urdf_path, options.search, request.where);
    const Key key{path, request.scale.x(), request.scale.y(), request.scale.z()};
    auto it = cache->find(key);
    if (it == cache->end()) {
      MeshPoints mesh;
      try {
        mesh = ReadMeshPoints(path);
      } catch (const InputError& e) {
        throw InputError(request.where + ": mesh '" + request.filename + "': " + e.what());
      }
      for (Vector3& p : mesh.points) p = p.cwiseProduct(request.scale);
      HullResult built =
          BuildConvexHull(mesh.points, options.hull, request.where + ": mesh '" + path + "'");
      MeshHullRecord r;
      r.hull = std::make_shared<const ConvexHull>(std::move(built.hull));
      r.path = path;
      r.mesh_triangles = mesh.triangles;
      r.full_hull_vertices = built.full_hull_vertices;
      r.max_deviation = built.max_deviation;
      r.flat = built.flat;
      it = cache->emplace(key, std::move(r)).first;
    }
    MeshHullRecord out = it->second;
    out.urdf = request.urdf;
    out.filename = request.filename;
    out.scale = request.scale;
    if (record) {
      bool known = false;
      for (const MeshHullRecord& r : *record) known = known || Matches(r, request);
      if (!known) record->push_back(out);
    }
    return out.hull;
  };
}

MeshHullReader RecordedMeshHulls(std::vector<MeshHullRecord> records) {
  auto shared = std::make_shared<const std::vector<MeshHullRecord>>(std::move(records));
  return [shared](const MeshRequest& request) {
    for (const MeshHullRecord& r : *shared) {
      if (Matches(r, request)) return r.hull;
    }
    throw InputError(request.where + ": mesh '" + request.filename +
                     "' is not among the hulls sent with the scenario");
  };
}

}  // namespace mcsp

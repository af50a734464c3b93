#include "io/mesh_file.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>

#include "core/error.h"
#include "core/input_file.h"

namespace mcsp {
namespace {

void Collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, MeshPoints* out) {
  const aiMatrix4x4 X = parent * node.mTransformation;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      if (mesh.mFaces[f].mNumIndices == 3) ++out->triangles;
    }
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = X * mesh.mVertices[v];
      out->points.emplace_back(p.x, p.y, p.z);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) Collect(scene, *node.mChildren[c], X, out);
}

}  // namespace

MeshPoints ReadMeshPoints(const std::string& path) {
  CheckInputFile(path, kMaxMeshFileBytes, "mesh");
  Assimp::Importer importer;
  // The file's coordinates as written; assimp would otherwise turn a Z-up COLLADA file Y-up.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // Points and lines carry no volume: drop them.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError(path + ": cannot read mesh: " + importer.GetErrorString());
  }
  MeshPoints out;
  Collect(*scene, *scene->mRootNode, aiMatrix4x4(), &out);
  MCSP_THROW_UNLESS(out.triangles > 0 && !out.points.empty(), path + ": mesh has no triangles");
  return out;
}

}  // namespace mcsp

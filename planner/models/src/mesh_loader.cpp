// Assimp-backed mesh reader (a maintained library, DESIGN.md: prefer one to
// hand-written parsers).
#include "planner/models/mesh_loader.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace planner::models {
namespace {

void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& X_parent,
             TriangleMesh& mesh) {
  const aiMatrix4x4 X_node = X_parent * node.mTransformation;
  for (unsigned int m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& part = *scene.mMeshes[node.mMeshes[m]];
    const auto offset = static_cast<std::uint32_t>(mesh.vertices_m.size());
    for (unsigned int v = 0; v < part.mNumVertices; ++v) {
      const aiVector3D p = X_node * part.mVertices[v];
      mesh.vertices_m.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned int f = 0; f < part.mNumFaces; ++f) {
      const aiFace& face = part.mFaces[f];
      if (face.mNumIndices == 3) {
        mesh.triangles.push_back(
            {offset + face.mIndices[0], offset + face.mIndices[1], offset + face.mIndices[2]});
      }
    }
  }
  for (unsigned int c = 0; c < node.mNumChildren; ++c) {
    collect(scene, *node.mChildren[c], X_node, mesh);
  }
}

// Assimp keeps per-face vertices when normals differ (STL always); merge
// equal positions so shared edges are shared and the topology check works.
TriangleMesh weld(const TriangleMesh& raw) {
  TriangleMesh welded;
  std::map<std::array<double, 3>, std::uint32_t> seen;
  std::vector<std::uint32_t> remap(raw.vertices_m.size());
  for (std::size_t i = 0; i < raw.vertices_m.size(); ++i) {
    const Vector3& v = raw.vertices_m[i];
    const auto [entry, added] = seen.try_emplace(
        {v.x(), v.y(), v.z()}, static_cast<std::uint32_t>(welded.vertices_m.size()));
    if (added) {
      welded.vertices_m.push_back(v);
    }
    remap[i] = entry->second;
  }
  for (const auto& t : raw.triangles) {
    const std::array<std::uint32_t, 3> mapped = {remap[t[0]], remap[t[1]], remap[t[2]]};
    if (mapped[0] != mapped[1] && mapped[1] != mapped[2] && mapped[0] != mapped[2]) {
      welded.triangles.push_back(mapped);
    }
  }
  return welded;
}

}  // namespace

TriangleMesh load_mesh(const std::string& path, double scale) {
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error(path + ": mesh file not found");
  }
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    throw std::runtime_error(path + ": mesh scale must be positive and finite");
  }
  Assimp::Importer importer;
  // Assimp's Collada reader would otherwise rotate Z-up files to Y-up.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw std::runtime_error(path + ": cannot read mesh: " + importer.GetErrorString());
  }
  TriangleMesh mesh;
  collect(*scene, *scene->mRootNode, aiMatrix4x4(), mesh);
  validate_mesh(mesh, path);
  mesh = weld(mesh);
  validate_mesh(mesh, path);  // welding may leave no triangle of a degenerate mesh
  scale_mesh(mesh, scale);
  return mesh;
}

}  // namespace planner::models

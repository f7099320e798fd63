// Assimp-backed mesh reader (a maintained library, DESIGN.md: prefer one to
// hand-written parsers).
#include "planner/models/mesh_loader.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include "planner/models/read_in_child.hpp"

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

std::string lower_case(std::string text) {
  for (char& c : text) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return text;
}

// Assimp 5.2's PLY reader never returns on some headers that do not end
// (mesh_file_fuzz found a 41-byte file, "ply / format ascii 1.0 / 0 0 / ...",
// that hung grasp-tool plan). So a file that is PLY, by its extension or by
// its first bytes (Assimp also picks a reader by content), must have a whole
// header in the format's own keywords before Assimp sees it.
void check_ply_header(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::string line;
  const auto next_line = [&]() -> bool {
    if (!std::getline(file, line)) {
      return false;
    }
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    return true;
  };
  const bool named_ply = lower_case(std::filesystem::path(path).extension().string()) == ".ply";
  if (!next_line() || line != "ply") {
    if (named_ply) {
      throw std::runtime_error(path + ": not a PLY file (its first line is not 'ply')");
    }
    return;  // not PLY
  }
  if (!next_line() || (line != "format ascii 1.0" && line != "format binary_little_endian 1.0" &&
                       line != "format binary_big_endian 1.0")) {
    throw std::runtime_error(path +
                             ": PLY header: the second line must be 'format ascii 1.0' "
                             "or a binary format 1.0");
  }
  constexpr int kMaxHeaderLines = 1000;
  bool has_vertices = false;
  for (int number = 3; number <= kMaxHeaderLines; ++number) {
    if (!next_line()) {
      throw std::runtime_error(path + ": PLY header has no 'end_header' line");
    }
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "end_header") {
      if (!has_vertices) {
        throw std::runtime_error(path + ": PLY header declares no 'element vertex'");
      }
      return;
    }
    if (keyword == "element") {
      std::string name;
      long long count = -1;
      if (!(words >> name >> count) || count < 0) {
        throw std::runtime_error(path + ": PLY header line " + std::to_string(number) +
                                 ": 'element' needs a name and a count");
      }
      has_vertices = has_vertices || name == "vertex";
    } else if (keyword != "property" && keyword != "comment" && keyword != "obj_info") {
      throw std::runtime_error(path + ": PLY header line " + std::to_string(number) +
                               ": unknown keyword '" + keyword + "'");
    }
  }
  throw std::runtime_error(path + ": PLY header longer than " + std::to_string(kMaxHeaderLines) +
                           " lines");
}

// The one way this project asks Assimp for a scene (the child's check and
// the read proper must see the same file the same way).
const aiScene* import_scene(Assimp::Importer& importer, const std::string& path) {
  // Assimp's Collada reader would otherwise rotate Z-up files to Y-up.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  return importer.ReadFile(path, aiProcess_Triangulate | aiProcess_SortByPType);
}

}  // namespace

TriangleMesh load_mesh(const std::string& path, double scale) {
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error(path + ": mesh file not found");
  }
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    throw std::runtime_error(path + ": mesh scale must be positive and finite");
  }
  check_ply_header(path);
  read_in_child_first(path, "mesh", "Assimp", [&path] {
    Assimp::Importer importer;
    return import_scene(importer, path) != nullptr;
  });
  Assimp::Importer importer;
  const aiScene* scene = import_scene(importer, path);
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

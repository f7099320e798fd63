// Fuzzes the mesh loader (object and link meshes from users) through the
// real Assimp path: the first byte picks the format (OBJ, STL, OFF, PLY),
// the rest is the file. Checks that a refused file throws the loader's one
// error type (std::runtime_error) naming the file, never anything else, and
// that an accepted mesh has triangles, finite vertices and every index
// inside the vertex list, as mesh_loader.hpp promises.
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "fuzz_entry_points.hpp"
#include "fuzz_support.hpp"
#include "planner/models/mesh_loader.hpp"

namespace hand_fuzz {
int mesh_file_one_input(const std::uint8_t* data, std::size_t size) {
  if (size < 1) {
    return 0;
  }
  constexpr std::array<const char*, 4> kExtensions = {".obj", ".stl", ".off", ".ply"};
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("mesh_file_fuzz_" + std::to_string(::getpid()) + kExtensions[data[0] % 4]);
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    const planner::models::TriangleMesh mesh = planner::models::load_mesh(path.string());
    check(!mesh.triangles.empty());
    for (const planner::Vector3& vertex : mesh.vertices_m) {
      check(vertex.allFinite());
    }
    for (const auto& triangle : mesh.triangles) {
      for (const auto index : triangle) {
        check(static_cast<std::size_t>(index) < mesh.vertices_m.size());
      }
    }
  } catch (const std::runtime_error& error) {
    check(std::string(error.what()).find(path.filename().string()) != std::string::npos);
  }
  std::filesystem::remove(path);
  return 0;
}

}  // namespace hand_fuzz

#ifndef HAND_FUZZ_NO_ENTRY_POINT
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hand_fuzz::mesh_file_one_input(data, size);
}
#endif

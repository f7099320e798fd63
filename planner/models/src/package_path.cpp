// package:// resolution.
#include "planner/models/package_path.hpp"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "planner/models/models_directory.hpp"

namespace planner::models {

PackagePath PackagePath::default_path(std::string_view explicit_models_dir) {
  PackagePath path;
  const ModelsDirectorySearch models = find_models_directory(explicit_models_dir);
  if (models.found) {
    path.add_root(*models.found + "/hands");
  } else {
    path.models_problem_ = models.error_message();
  }
  // Configuration time (hand loading), and nothing in the process calls
  // setenv: getenv cannot race.
  if (const char* extra = std::getenv("HAND_PACKAGE_PATH");  // NOLINT(concurrency-mt-unsafe)
      extra != nullptr) {
    std::stringstream entries(extra);
    std::string entry;
    while (std::getline(entries, entry, ':')) {
      if (!entry.empty()) {
        path.add_root(entry);
      }
    }
  }
  return path;
}

std::optional<std::string> PackagePath::resolve(const std::string& uri,
                                                const std::string& base_directory) const {
  namespace fs = std::filesystem;
  constexpr std::string_view package_scheme = "package://";
  constexpr std::string_view file_scheme = "file://";
  if (uri.starts_with(package_scheme)) {
    const std::string rest = uri.substr(package_scheme.size());
    for (const auto& root : roots_) {
      const fs::path candidate = fs::path(root) / rest;
      if (fs::exists(candidate)) {
        return candidate.string();
      }
    }
    return std::nullopt;
  }
  if (uri.starts_with(file_scheme)) {
    return uri.substr(file_scheme.size());
  }
  const fs::path path(uri);
  return path.is_absolute() ? path.string() : (fs::path(base_directory) / path).string();
}

}  // namespace planner::models

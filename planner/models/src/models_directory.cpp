// Run-time lookup of the models folder.
#include "planner/models/models_directory.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace planner::models {
namespace {

namespace fs = std::filesystem;

bool is_models_folder(const std::string& path) {
  std::error_code error;
  return fs::is_directory(fs::path(path) / "hands", error);
}

std::string executable_path() {
  std::error_code error;
  // qemu-user answers /proc/self/exe with the emulated binary, so this also
  // holds for the cross-built tests.
  const fs::path path = fs::read_symlink("/proc/self/exe", error);
  return error ? std::string() : path.string();
}

}  // namespace

std::string ModelsDirectorySearch::error_message() const {
  std::string message = "no models folder (a folder with hands/) found; tried:";
  for (std::size_t index = 0; index < tried.size(); ++index) {
    const ModelsDirectoryCandidate& candidate = tried[index];
    message += index == 0 ? " " : ", ";
    message += candidate.origin;
    message += candidate.path.empty() ? std::string(" (not set)") : " " + candidate.path;
  }
  return message;
}

std::vector<ModelsDirectoryCandidate> models_directory_candidates(std::string_view explicit_dir,
                                                                  std::string_view environment_dir,
                                                                  std::string_view executable_path,
                                                                  std::string_view build_tree_dir) {
  std::string installed;
  if (!executable_path.empty()) {
    installed = (fs::path(executable_path).parent_path() / ".." / "share" / "handctl" / "models")
                    .lexically_normal()
                    .string();
  }
  return {{"models_dir", std::string(explicit_dir), true},
          {"$" + std::string(kModelsDirEnvironmentVariable), std::string(environment_dir), false},
          {"installed", installed, false},
          {"build tree", std::string(build_tree_dir), false}};
}

ModelsDirectorySearch search_models_directory(
    const std::vector<ModelsDirectoryCandidate>& candidates) {
  ModelsDirectorySearch search;
  for (const ModelsDirectoryCandidate& candidate : candidates) {
    search.tried.push_back(candidate);
    if (candidate.path.empty()) {
      continue;
    }
    if (is_models_folder(candidate.path)) {
      search.found = candidate.path;
      return search;
    }
    if (candidate.explicit_choice) {
      return search;  // never silently replaced by a fallback
    }
  }
  return search;
}

ModelsDirectorySearch find_models_directory(std::string_view explicit_dir) {
  // Configuration time, before any thread of ours starts or anyone calls
  // setenv: getenv cannot race here.
  const char* environment = std::getenv(  // NOLINT(concurrency-mt-unsafe)
      std::string(kModelsDirEnvironmentVariable).c_str());
  return search_models_directory(models_directory_candidates(
      explicit_dir, environment != nullptr ? environment : "", executable_path(), HAND_MODELS_DIR));
}

}  // namespace planner::models
